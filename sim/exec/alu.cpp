// ADD/SUB family, logic, INC/DEC/NEG/NOT, CMP/TEST.
#include "exec/arith_flags.h"

namespace p5 {
namespace {

using eflags::kArith;

void add_family(Context& c, uint32_t carry, bool store) {
  auto r = add_with_flags(c.read(0), c.read(1), carry, c.in.op_size);
  if (store) c.write(0, r.value);
  c.set_flags(kArith, r.flags);
}

void sub_family(Context& c, uint32_t borrow, bool store) {
  auto r = sub_with_flags(c.read(0), c.read(1), borrow, c.in.op_size);
  if (store) c.write(0, r.value);
  c.set_flags(kArith, r.flags);
}

template <typename F>
void logic(Context& c, F f, bool store) {
  uint32_t r = f(c.read(0), c.read(1)) & size_mask(c.in.op_size);
  if (store) c.write(0, r);
  c.set_flags(kArith, logic_flags(r, c.in.op_size));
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
  auto r = add_with_flags(c.read(0), 1, 0, c.in.op_size);
  c.write(0, r.value);
  c.set_flags(kArith & ~eflags::CF, r.flags);
}

void exec_Dec(Context& c) {
  auto r = sub_with_flags(c.read(0), 1, 0, c.in.op_size);
  c.write(0, r.value);
  c.set_flags(kArith & ~eflags::CF, r.flags);
}

void exec_Neg(Context& c) {
  auto r = sub_with_flags(0, c.read(0), 0, c.in.op_size);
  c.write(0, r.value);
  c.set_flags(kArith, r.flags);
}

void exec_Not(Context& c) { c.write(0, ~c.read(0)); }

}  // namespace p5
