#pragma once
#include <cstdint>

#include "core/reg.h"
#include "core/types.h"
#include "decode/insn.h"
#include "exec/cpu_state.h"
#include "exec/effects.h"
#include "exec/memory.h"

namespace p5 {

class Executor;

// Everything a semantics body needs for one step. Faults are recorded, not thrown: after a
// fault, writes are dropped so that the state stays as it was before the faulting access.
struct Context {
  CpuState& cpu;
  Memory& mem;
  const Insn& in;
  Effects& fx;
  const Executor& machine;  // for what few instructions read: CPUID's config, RDTSC's counter
  StopReason stop = StopReason::None;
  Addr fault_addr = 0;

  bool ok() const { return stop == StopReason::None; }

  Addr effective_address(const MemRef& m) const {
    Addr a = static_cast<Addr>(m.disp);
    if (m.base != kNoGpr) a += cpu.gpr[m.base];
    if (m.index != kNoGpr) a += cpu.gpr[m.index] * m.scale;
    return a;
  }

  // Adds the access to the step's effects, for the timing model.
  void note_access(Addr a, unsigned size, bool write) {
    if (fx.access_count < Effects::kMaxAccesses)
      fx.accesses[fx.access_count++] = {a, static_cast<uint8_t>(size), write};
  }
  uint64_t load(Addr a, unsigned size) {
    uint64_t v = 0;
    if (!ok()) return 0;
    note_access(a, size, false);
    if (!mem.read(a, size, v)) fault(a);
    return v;
  }
  void store(Addr a, unsigned size, uint64_t v) {
    if (!ok()) return;
    note_access(a, size, true);
    if (!mem.write(a, size, v)) fault(a);
  }
  void fault(Addr a) {
    stop = StopReason::MemoryFault;
    fault_addr = a;
  }

  // Operand i, zero-extended; immediates come masked to the operand size. Defined with the
  // operand accessors (operand_access.h), which they dispatch to.
  uint32_t read(int i);
  // Dropped after a fault.
  void write(int i, uint32_t v);

  // Sets the flags in mask to values (other bits of values are ignored).
  void set_flags(uint32_t mask, uint32_t values) {
    if (!ok()) return;
    cpu.eflags = (cpu.eflags & ~mask) | (values & mask);
  }
  void set_reg(RegRef r, uint32_t v) {
    if (ok()) cpu.set(r, v);
  }
  void set_gpr(Gpr g, uint32_t v) {
    if (ok()) cpu.reg(g) = v;
  }

  // Stack, with the operand-size attribute deciding 2 or 4 bytes.
  void push(uint32_t v, unsigned size) {
    Addr sp = cpu.reg(Gpr::Esp) - size;
    store(sp, size, v);
    set_gpr(Gpr::Esp, sp);
  }
  uint32_t pop(unsigned size) {
    Addr sp = cpu.reg(Gpr::Esp);
    uint32_t v = static_cast<uint32_t>(load(sp, size));
    set_gpr(Gpr::Esp, sp + size);
    return v;
  }

  void jump(Addr target) {
    fx.branch_taken = true;
    fx.next_eip = target;
  }
};

}  // namespace p5
