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
// flags in mask. f(a, b, size) gets the shape's operand size, a constant once inlined.
template <typename S, typename F>
void binary(Context& c, uint32_t mask, bool store, F f) {
  with_operand_kinds<S>([&](auto dst, auto src) {
    using Dst = decltype(dst);
    using Src = decltype(src);
    const uint32_t a = Dst::read(c, 0), b = Src::read(c, 1);
    if (!reads_ok<Dst, Src>(c)) return;
    const ArithResult r = f(a, b, S::size);
    if (store) Dst::write(c, 0, r.value);
    c.set_flags(mask, r.flags);
  });
}

template <typename S, typename F>
void unary(Context& c, uint32_t mask, F f) {
  with_operand_kinds<S>([&](auto target) {
    using Target = decltype(target);
    const uint32_t a = Target::read(c, 0);
    if (!reads_ok<Target>(c)) return;
    const ArithResult r = f(a, S::size);
    Target::write(c, 0, r.value);
    c.set_flags(mask, r.flags);
  });
}

uint32_t carry_in(const Context& c) { return c.cpu.flag(eflags::CF) ? 1 : 0; }

// The adder with a carry (or borrow) of In: none, or CF.
enum class CarryIn : uint8_t { None, Cf };
template <CarryIn In>
uint32_t carry_of(const Context& c) {
  return In == CarryIn::Cf ? carry_in(c) : 0;
}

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
    unary<S>(c, kArith & ~eflags::CF,
             [](uint32_t a, unsigned size) { return add_with_flags(a, 1, 0, size); });
  }
};
struct DecOp {
  template <typename S>
  [[gnu::flatten]] static void run(Context& c) {
    unary<S>(c, kArith & ~eflags::CF,
             [](uint32_t a, unsigned size) { return sub_with_flags(a, 1, 0, size); });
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

// Each shaped op's handler (shaped_ops.def): its body compiled for the instruction's form
// and operand size.
Handler shaped_Add(const Insn& in) { return shaped_handler<AddBody>(in, BinaryForms{}); }
Handler shaped_Adc(const Insn& in) { return shaped_handler<AdcBody>(in, BinaryForms{}); }
Handler shaped_Sub(const Insn& in) { return shaped_handler<SubBody>(in, BinaryForms{}); }
Handler shaped_Sbb(const Insn& in) { return shaped_handler<SbbBody>(in, BinaryForms{}); }
Handler shaped_Cmp(const Insn& in) { return shaped_handler<CmpBody>(in, BinaryForms{}); }
Handler shaped_And(const Insn& in) { return shaped_handler<AndBody>(in, BinaryForms{}); }
Handler shaped_Or(const Insn& in) { return shaped_handler<OrBody>(in, BinaryForms{}); }
Handler shaped_Xor(const Insn& in) { return shaped_handler<XorBody>(in, BinaryForms{}); }
Handler shaped_Test(const Insn& in) { return shaped_handler<TestBody>(in, BinaryForms{}); }
Handler shaped_Inc(const Insn& in) { return shaped_handler<IncOp>(in, UnaryForms{}); }
Handler shaped_Dec(const Insn& in) { return shaped_handler<DecOp>(in, UnaryForms{}); }
Handler shaped_Neg(const Insn& in) { return shaped_handler<NegOp>(in, UnaryForms{}); }
Handler shaped_Not(const Insn& in) { return shaped_handler<NotOp>(in, UnaryForms{}); }

}  // namespace p5
