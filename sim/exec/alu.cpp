// ADD/SUB family, logic, INC/DEC/NEG/NOT, CMP/TEST.
#include "exec/arith_flags.h"

namespace p5 {
namespace {

using eflags::kArith;

// Reads both operands, then, unless a read faulted, writes f's result (when store) and the
// flags in mask.
template <typename F>
[[gnu::always_inline]] inline void binary(Context& c, uint32_t mask, bool store, F f) {
  with_operand_kinds(c, [&](auto dst, auto src) {
    using Dst = decltype(dst);
    using Src = decltype(src);
    const uint32_t a = Dst::read(c, 0), b = Src::read(c, 1);
    if (!reads_ok<Dst, Src>(c)) return;
    const ArithResult r = f(a, b);
    if (store) Dst::write(c, 0, r.value);
    c.set_flags(mask, r.flags);
  });
}

template <typename F>
[[gnu::always_inline]] inline void unary(Context& c, uint32_t mask, F f) {
  with_operand_kind(c, [&](auto target) {
    using Target = decltype(target);
    const uint32_t a = Target::read(c, 0);
    if (!reads_ok<Target>(c)) return;
    const ArithResult r = f(a);
    Target::write(c, 0, r.value);
    c.set_flags(mask, r.flags);
  });
}

[[gnu::always_inline]] inline void add_family(Context& c, uint32_t carry, bool store) {
  binary(c, kArith, store, [&](uint32_t a, uint32_t b) {
    return add_with_flags(a, b, carry, c.in.op_size);
  });
}

[[gnu::always_inline]] inline void sub_family(Context& c, uint32_t borrow, bool store) {
  binary(c, kArith, store, [&](uint32_t a, uint32_t b) {
    return sub_with_flags(a, b, borrow, c.in.op_size);
  });
}

template <typename F>
[[gnu::always_inline]] inline void logic(Context& c, F f, bool store) {
  binary(c, kArith, store, [&](uint32_t a, uint32_t b) {
    const uint32_t r = f(a, b) & size_mask(c.in.op_size);
    return ArithResult{r, logic_flags(r, c.in.op_size)};
  });
}

uint32_t carry_in(const Context& c) { return c.cpu.flag(eflags::CF) ? 1 : 0; }

}  // namespace

void exec_Add(Context& c) { add_family(c, 0, true); }
void exec_Adc(Context& c) { add_family(c, carry_in(c), true); }
void exec_Sub(Context& c) { sub_family(c, 0, true); }
void exec_Sbb(Context& c) { sub_family(c, carry_in(c), true); }
void exec_Cmp(Context& c) { sub_family(c, 0, false); }
void exec_And(Context& c) { logic(c, [](uint32_t a, uint32_t b) { return a & b; }, true); }
void exec_Or(Context& c) { logic(c, [](uint32_t a, uint32_t b) { return a | b; }, true); }
void exec_Xor(Context& c) { logic(c, [](uint32_t a, uint32_t b) { return a ^ b; }, true); }
void exec_Test(Context& c) { logic(c, [](uint32_t a, uint32_t b) { return a & b; }, false); }

void exec_Inc(Context& c) {
  unary(c, kArith & ~eflags::CF, [&](uint32_t a) { return add_with_flags(a, 1, 0, c.in.op_size); });
}

void exec_Dec(Context& c) {
  unary(c, kArith & ~eflags::CF, [&](uint32_t a) { return sub_with_flags(a, 1, 0, c.in.op_size); });
}

void exec_Neg(Context& c) {
  unary(c, kArith, [&](uint32_t a) { return sub_with_flags(0, a, 0, c.in.op_size); });
}

// NOT changes no flags.
void exec_Not(Context& c) {
  unary(c, 0, [](uint32_t a) { return ArithResult{~a, 0}; });
}

}  // namespace p5
