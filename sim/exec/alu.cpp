// ADD/SUB family, logic, INC/DEC/NEG/NOT, CMP/TEST.
#include <functional>

#include "exec/arith_flags.h"
#include "exec/context.h"
#include "exec/handlers.h"
#include "exec/operand_access.h"
#include "exec/shapes.h"

namespace p5 {
namespace {

using eflags::kArith;

// Reads both operands, then, unless a read faulted, writes f's result (when store) and the
// flags in mask. f(a, b, size) gets the operand size as a constant.
template <typename S, typename F>
void binary(Context& c, uint32_t mask, bool store, F f) {
  with_operand_size<S>(c, [&](auto size) {
    with_operand_kinds<S>(c, [&](auto dst, auto src) {
      using Dst = decltype(dst);
      using Src = decltype(src);
      const uint32_t a = Dst::read(c, 0), b = Src::read(c, 1);
      if (!reads_ok<Dst, Src>(c)) return;
      const ArithResult r = f(a, b, size);
      if (store) Dst::write(c, 0, r.value);
      c.set_flags(mask, r.flags);
    });
  });
}

template <typename S, typename F>
void unary(Context& c, uint32_t mask, F f) {
  with_operand_size<S>(c, [&](auto size) {
    with_operand_kind<S>(c, [&](auto target) {
      using Target = decltype(target);
      const uint32_t a = Target::read(c, 0);
      if (!reads_ok<Target>(c)) return;
      const ArithResult r = f(a, size);
      Target::write(c, 0, r.value);
      c.set_flags(mask, r.flags);
    });
  });
}

uint32_t carry_in(const Context& c) { return c.cpu.flag(eflags::CF) ? 1 : 0; }

// The adder with a carry (or borrow) of In: none, or CF.
enum class CarryIn : uint8_t { None, Cf };
template <CarryIn In>
uint32_t carry_of(const Context& c) { return In == CarryIn::Cf ? carry_in(c) : 0; }

// Flattened, so that each instantiation's path is inlined into it: one indirect call per
// step does the work.
// The adder: ADD/ADC, or SUB/SBB/CMP when Subtract, with a carry (borrow) of In.
template <bool Subtract, CarryIn In, bool Store>
struct AdderOp {
  template <typename S>
  [[gnu::flatten]] static void run(Context& c) {
    const uint32_t carry = carry_of<In>(c);
    binary<S>(c, kArith, Store, [&](uint32_t a, uint32_t b, unsigned size) {
      return Subtract ? sub_with_flags(a, b, carry, size) : add_with_flags(a, b, carry, size);
    });
  }
};
template <typename F, bool Store>
struct LogicOp {
  template <typename S>
  [[gnu::flatten]] static void run(Context& c) {
    binary<S>(c, kArith, Store, [](uint32_t a, uint32_t b, unsigned size) {
      const uint32_t r = F{}(a, b) & size_mask(size);
      return ArithResult{r, logic_flags(r, size)};
    });
  }
};
struct IncOp {
  template <typename S>
  [[gnu::flatten]] static void run(Context& c) {
    unary<S>(c, kArith & ~eflags::CF, [](uint32_t a, unsigned size) { return add_with_flags(a, 1, 0, size); });
  }
};
struct DecOp {
  template <typename S>
  [[gnu::flatten]] static void run(Context& c) {
    unary<S>(c, kArith & ~eflags::CF, [](uint32_t a, unsigned size) { return sub_with_flags(a, 1, 0, size); });
  }
};
struct NegOp {
  template <typename S>
  [[gnu::flatten]] static void run(Context& c) {
    unary<S>(c, kArith, [](uint32_t a, unsigned size) { return sub_with_flags(0, a, 0, size); });
  }
};
// NOT changes no flags.
struct NotOp {
  template <typename S>
  [[gnu::flatten]] static void run(Context& c) {
    unary<S>(c, 0, [](uint32_t a, unsigned) { return ArithResult{~a, 0}; });
  }
};

using AddBody = AdderOp<false, CarryIn::None, true>;
using AdcBody = AdderOp<false, CarryIn::Cf, true>;
using SubBody = AdderOp<true, CarryIn::None, true>;
using SbbBody = AdderOp<true, CarryIn::Cf, true>;
using CmpBody = AdderOp<true, CarryIn::None, false>;
using AndBody = LogicOp<std::bit_and<uint32_t>, true>;
using OrBody = LogicOp<std::bit_or<uint32_t>, true>;
using XorBody = LogicOp<std::bit_xor<uint32_t>, true>;
using TestBody = LogicOp<std::bit_and<uint32_t>, false>;

}  // namespace

P5_SHAPED_OP(Add, AddBody, BinaryForms)
P5_SHAPED_OP(Adc, AdcBody, BinaryForms)
P5_SHAPED_OP(Sub, SubBody, BinaryForms)
P5_SHAPED_OP(Sbb, SbbBody, BinaryForms)
P5_SHAPED_OP(Cmp, CmpBody, BinaryForms)
P5_SHAPED_OP(And, AndBody, BinaryForms)
P5_SHAPED_OP(Or, OrBody, BinaryForms)
P5_SHAPED_OP(Xor, XorBody, BinaryForms)
P5_SHAPED_OP(Test, TestBody, BinaryForms)
P5_SHAPED_OP(Inc, IncOp, UnaryForms)
P5_SHAPED_OP(Dec, DecOp, UnaryForms)
P5_SHAPED_OP(Neg, NegOp, UnaryForms)
P5_SHAPED_OP(Not, NotOp, UnaryForms)

}  // namespace p5
