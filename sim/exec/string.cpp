// String instructions. With a REP prefix each step runs one iteration and leaves EIP on
// the instruction until the count (or the REPE/REPNE condition) ends it, so that every
// iteration's memory accesses reach the timing model. The executor runs every iteration
// from the instruction decoded for the first (Executor::step), as the P5's microcode does.
#include "exec/arith_flags.h"
#include "exec/context.h"
#include "exec/handlers.h"

namespace p5 {
namespace {

RegRef accumulator(unsigned size) { return {0, lane_for_size(size)}; }

int32_t stride(const Context& c) {
  return c.cpu.flag(eflags::DF) ? -static_cast<int32_t>(c.in.op_size) : c.in.op_size;
}

void advance(Context& c, Gpr g) { c.set_gpr(g, c.cpu.reg(g) + static_cast<uint32_t>(stride(c))); }

// Returns false when a REP prefix with ECX = 0 means the instruction does nothing.
bool begin(Context& c) {
  c.fx.string_down = c.cpu.flag(eflags::DF);
  return c.in.rep == Rep::None || c.cpu.reg(Gpr::Ecx) != 0;
}

// Counts the iteration down and decides whether EIP stays on the instruction.
void end(Context& c) {
  if (c.in.rep == Rep::None || !c.ok()) return;
  const uint32_t ecx = c.cpu.reg(Gpr::Ecx) - 1;
  c.set_gpr(Gpr::Ecx, ecx);
  bool more = ecx != 0;
  if (c.in.rep == Rep::Repe) more = more && c.cpu.flag(eflags::ZF);
  if (c.in.rep == Rep::Repne) more = more && !c.cpu.flag(eflags::ZF);
  if (more) {
    c.fx.rep_continues = true;
    c.fx.next_eip = c.in.addr;
  }
}

uint32_t load_at(Context& c, Gpr g) {
  return static_cast<uint32_t>(c.load(c.cpu.reg(g), c.in.op_size));
}

void compare(Context& c, uint32_t a, uint32_t b) {
  c.set_flags(eflags::kArith, sub_with_flags(a, b, 0, c.in.op_size).flags);
}

}  // namespace

void exec_Movs(Context& c) {
  if (!begin(c)) return;
  c.store(c.cpu.reg(Gpr::Edi), c.in.op_size, load_at(c, Gpr::Esi));
  advance(c, Gpr::Esi);
  advance(c, Gpr::Edi);
  end(c);
}

void exec_Stos(Context& c) {
  if (!begin(c)) return;
  c.store(c.cpu.reg(Gpr::Edi), c.in.op_size, c.cpu.get(accumulator(c.in.op_size)));
  advance(c, Gpr::Edi);
  end(c);
}

void exec_Lods(Context& c) {
  if (!begin(c)) return;
  c.set_reg(accumulator(c.in.op_size), load_at(c, Gpr::Esi));
  advance(c, Gpr::Esi);
  end(c);
}

void exec_Scas(Context& c) {
  if (!begin(c)) return;
  compare(c, c.cpu.get(accumulator(c.in.op_size)), load_at(c, Gpr::Edi));
  advance(c, Gpr::Edi);
  end(c);
}

void exec_Cmps(Context& c) {
  if (!begin(c)) return;
  const uint32_t a = load_at(c, Gpr::Esi), b = load_at(c, Gpr::Edi);
  compare(c, a, b);
  advance(c, Gpr::Esi);
  advance(c, Gpr::Edi);
  end(c);
}

}  // namespace p5
