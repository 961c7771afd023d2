#include "timing/agi.h"

namespace p5 {
namespace {

constexpr RegSet kEsp = RegSet::of(reg32(Gpr::Esp));

bool implicit_stack_op(const Insn& in) {
  switch (in.op) {
    case Op::Push: case Op::Pop: case Op::Call: case Op::Ret: case Op::Pushad:
    case Op::Popad: case Op::Pushfd: case Op::Popfd:
      return true;
    default:
      return false;
  }
}

}  // namespace

RegSet agi_producer_writes(const Insn& in) {
  RegSet w = in.regs_written.whole();
  const bool ret_n = in.op == Op::Ret && in.operand_count > 0;
  if (implicit_stack_op(in) && !ret_n) w = w.without(kEsp);
  return w;
}

RegSet agi_consumer_uses(const Insn& in) {
  RegSet r = in.addr_regs.whole();
  if (implicit_stack_op(in)) r |= kEsp;
  if (in.op == Op::Leave) r |= RegSet::of(reg32(Gpr::Ebp));  // ESP comes from EBP
  return r;
}

}  // namespace p5
