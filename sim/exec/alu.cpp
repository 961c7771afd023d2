// ADD/SUB family, logic, INC/DEC/NEG/NOT, CMP/TEST.
#include <functional>

#include "exec/arith_flags.h"

namespace p5 {
namespace {

using eflags::kArith;

// Reads both operands, then, unless a read faulted, writes f's result (when store) and the
// flags in mask. f(a, b, size) gets the operand size as a constant.
template <typename F>
void binary(Context& c, uint32_t mask, bool store, F f) {
  with_operand_size(c, [&](auto size) {
    with_operand_kinds(c, [&](auto dst, auto src) {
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

template <typename F>
void unary(Context& c, uint32_t mask, F f) {
  with_operand_size(c, [&](auto size) {
    with_operand_kind(c, [&](auto target) {
      using Target = decltype(target);
      const uint32_t a = Target::read(c, 0);
      if (!reads_ok<Target>(c)) return;
      const ArithResult r = f(a, size);
      Target::write(c, 0, r.value);
      c.set_flags(mask, r.flags);
    });
  });
}

void add_family(Context& c, uint32_t carry, bool store) {
  binary(c, kArith, store, [&](uint32_t a, uint32_t b, unsigned size) {
    return add_with_flags(a, b, carry, size);
  });
}

void sub_family(Context& c, uint32_t borrow, bool store) {
  binary(c, kArith, store, [&](uint32_t a, uint32_t b, unsigned size) {
    return sub_with_flags(a, b, borrow, size);
  });
}

template <typename F>
void logic(Context& c, F f, bool store) {
  binary(c, kArith, store, [&](uint32_t a, uint32_t b, unsigned size) {
    const uint32_t r = f(a, b) & size_mask(size);
    return ArithResult{r, logic_flags(r, size)};
  });
}

uint32_t carry_in(const Context& c) { return c.cpu.flag(eflags::CF) ? 1 : 0; }

}  // namespace

// Flattened, so that each body's paths per operand form and size are inlined into it:
// one indirect call per step does the work.
[[gnu::flatten]] void exec_Add(Context& c) { add_family(c, 0, true); }
[[gnu::flatten]] void exec_Adc(Context& c) { add_family(c, carry_in(c), true); }
[[gnu::flatten]] void exec_Sub(Context& c) { sub_family(c, 0, true); }
[[gnu::flatten]] void exec_Sbb(Context& c) { sub_family(c, carry_in(c), true); }
[[gnu::flatten]] void exec_Cmp(Context& c) { sub_family(c, 0, false); }
[[gnu::flatten]] void exec_And(Context& c) { logic(c, std::bit_and<uint32_t>{}, true); }
[[gnu::flatten]] void exec_Or(Context& c) { logic(c, std::bit_or<uint32_t>{}, true); }
[[gnu::flatten]] void exec_Xor(Context& c) { logic(c, std::bit_xor<uint32_t>{}, true); }
[[gnu::flatten]] void exec_Test(Context& c) { logic(c, std::bit_and<uint32_t>{}, false); }

[[gnu::flatten]] void exec_Inc(Context& c) {
  unary(c, kArith & ~eflags::CF, [](uint32_t a, unsigned size) {
    return add_with_flags(a, 1, 0, size);
  });
}

[[gnu::flatten]] void exec_Dec(Context& c) {
  unary(c, kArith & ~eflags::CF, [](uint32_t a, unsigned size) {
    return sub_with_flags(a, 1, 0, size);
  });
}

[[gnu::flatten]] void exec_Neg(Context& c) {
  unary(c, kArith, [](uint32_t a, unsigned size) { return sub_with_flags(0, a, 0, size); });
}

// NOT changes no flags.
[[gnu::flatten]] void exec_Not(Context& c) {
  unary(c, 0, [](uint32_t a, unsigned) { return ArithResult{~a, 0}; });
}

}  // namespace p5
