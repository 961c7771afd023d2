#pragma once
#include "decode/insn.h"
#include "exec/cpu_state.h"
#include "exec/effects.h"
#include "exec/memory.h"

namespace p5 {

class Executor;

constexpr uint32_t size_mask(unsigned size) {
  return size >= 4 ? 0xFFFFFFFFu : (1u << (8 * size)) - 1;
}
constexpr uint32_t sign_bit(unsigned size) { return 1u << (8 * size - 1); }
constexpr int32_t sign_extend(uint32_t v, unsigned size) {
  return size >= 4 ? static_cast<int32_t>(v)
                   : static_cast<int32_t>(v << (32 - 8 * size)) >> (32 - 8 * size);
}

// ZF, SF and PF of a result.
inline uint32_t zsp_flags(uint32_t result, unsigned size) {
  result &= size_mask(size);
  uint32_t f = 0;
  if (result == 0) f |= eflags::ZF;
  if (result & sign_bit(size)) f |= eflags::SF;
  if (!__builtin_parity(result & 0xFF)) f |= eflags::PF;
  return f;
}

// Everything a semantics body needs for one step. Faults are recorded, not thrown: after a
// fault, writes are dropped so that the state stays as it was before the faulting access.
struct Context {
  CpuState& cpu;
  Memory& mem;
  const Insn& in;
  Effects& fx;
  const Executor& machine;  // for what few instructions read: CPUID's config, RDTSC's clock
  StopReason stop = StopReason::None;
  Addr fault_addr = 0;

  bool ok() const { return stop == StopReason::None; }

  Addr effective_address(const MemRef& m) const {
    Addr a = static_cast<Addr>(m.disp);
    if (m.base != kNoGpr) a += cpu.gpr[m.base];
    if (m.index != kNoGpr) a += cpu.gpr[m.index] * m.scale;
    return a;
  }

  void record(Addr a, unsigned size, bool write) {
    if (fx.access_count < Effects::kMaxAccesses)
      fx.accesses[fx.access_count++] = {a, static_cast<uint8_t>(size), write};
  }
  uint64_t load(Addr a, unsigned size) {
    uint64_t v = 0;
    if (!ok()) return 0;
    record(a, size, false);
    if (!mem.read(a, size, v)) fault(a);
    return v;
  }
  void store(Addr a, unsigned size, uint64_t v) {
    if (!ok()) return;
    record(a, size, true);
    if (!mem.write(a, size, v)) fault(a);
  }
  void fault(Addr a) {
    stop = StopReason::MemoryFault;
    fault_addr = a;
  }

  // Operand i, zero-extended; immediates come masked to the operand size.
  uint32_t read(int i) {
    const Operand& o = in.operand(i);
    if (o.kind == OperandKind::Reg) [[likely]] return cpu.get(o.reg);
    if (o.kind == OperandKind::Mem) return static_cast<uint32_t>(load(effective_address(o.mem), o.size));
    return o.imm & size_mask(in.op_size);
  }
  void write(int i, uint32_t v) {
    if (!ok()) return;
    const Operand& o = in.operand(i);
    if (o.kind == OperandKind::Reg) cpu.set(o.reg, v);
    else if (o.kind == OperandKind::Mem) store(effective_address(o.mem), o.size, v & size_mask(o.size));
  }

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

// One body per Op, in the family files (alu.cpp, shift.cpp, ...).
#define P5_OP(name, ...) void exec_##name(Context& c);
#include "decode/op_table.def"
#undef P5_OP

}  // namespace p5
