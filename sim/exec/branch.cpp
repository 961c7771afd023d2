// Control transfer: JMP/Jcc/CALL/RET, LOOP/LOOPcc, JECXZ. Effects::next_eip starts as the
// fall-through address; a taken branch replaces it.
#include <array>
#include <utility>

#include "exec/arith_flags.h"
#include "exec/context.h"
#include "exec/handlers.h"
#include "exec/operand_access.h"

namespace p5 {
namespace {

Addr target_of(Context& c) { return c.in.is_indirect ? c.read(0) : c.in.branch_target; }

Addr fall_through(const Context& c) { return c.in.addr + c.in.length; }

void loop_if(Context& c, bool extra_condition) {
  const uint32_t ecx = c.cpu.reg(Gpr::Ecx) - 1;
  c.set_gpr(Gpr::Ecx, ecx);
  if (ecx != 0 && extra_condition) c.jump(c.in.branch_target);
}

// A loop ends in a Jcc: a body per condition tests its flags without a dispatch.
template <Cond C>
void jcc(Context& c) {
  if (cond_holds(C, c.cpu.eflags)) c.jump(c.in.branch_target);
}
template <size_t... C>
constexpr std::array<Handler, sizeof...(C)> jcc_bodies(std::index_sequence<C...>) {
  return {&jcc<static_cast<Cond>(C)>...};
}
constexpr auto kJccBodies = jcc_bodies(std::make_index_sequence<static_cast<size_t>(Cond::None)>());

}  // namespace

// Jcc's handler (shaped_ops.def): the body of its condition, or null (an instruction p5sim
// cannot run) for a Jcc without one, which the decoder never makes.
Handler shaped_Jcc(const Insn& in) {
  return in.cond < Cond::None ? kJccBodies[static_cast<size_t>(in.cond)] : nullptr;
}

void exec_Jmp(Context& c) {
  const Addr t = target_of(c);
  if (c.ok()) c.jump(t);
}

void exec_Call(Context& c) {
  const Addr t = target_of(c);
  c.push(fall_through(c), 4);
  if (c.ok()) c.jump(t);
}

void exec_Ret(Context& c) {
  const Addr t = c.pop(4);
  if (c.in.operand_count > 0) c.set_gpr(Gpr::Esp, c.cpu.reg(Gpr::Esp) + (c.read(0) & 0xFFFF));
  if (c.ok()) c.jump(t);
}

void exec_Loop(Context& c) { loop_if(c, true); }
void exec_Loope(Context& c) { loop_if(c, c.cpu.flag(eflags::ZF)); }
void exec_Loopne(Context& c) { loop_if(c, !c.cpu.flag(eflags::ZF)); }

void exec_Jecxz(Context& c) {
  if (c.cpu.reg(Gpr::Ecx) == 0) c.jump(c.in.branch_target);
}

}  // namespace p5
