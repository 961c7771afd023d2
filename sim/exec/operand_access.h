#pragma once
#include <cstdint>

#include "decode/insn.h"
#include "exec/arith_flags.h"
#include "exec/context.h"

namespace p5 {

// Operand access with the kind fixed at compile time, so that a body compiled once per
// operand form (with_operand_kinds, shapes.h) tests no kinds: a register form has no
// branches.
// A register of Size bytes: a dword register is its whole GPR, so it needs no lane; 0 when
// the size is not known.
template <unsigned Size = 0>
struct RegOperand {
  static constexpr bool kCanFault = false;
  static uint32_t read(const Context& c, int i) {
    const RegRef r = c.in.operand(i).reg;
    if constexpr (Size == 4)
      return c.cpu.gpr[r.gpr];
    else
      return c.cpu.get(r);
  }
  static void write(Context& c, int i, uint32_t v) {
    const RegRef r = c.in.operand(i).reg;
    if constexpr (Size == 4)
      c.cpu.gpr[r.gpr] = v;
    else
      c.cpu.set(r, v);
  }
};
// A memory operand of Size bytes (0: not known), so that the access is of a fixed size.
template <unsigned Size = 0>
struct MemOperand {
  static constexpr bool kCanFault = true;
  static unsigned size(const Operand& o) { return Size ? Size : o.size; }
  static uint32_t read(Context& c, int i) {
    const Operand& o = c.in.operand(i);
    return static_cast<uint32_t>(c.load(c.effective_address(o.mem), size(o)));
  }
  static void write(Context& c, int i, uint32_t v) {
    const Operand& o = c.in.operand(i);
    c.store(c.effective_address(o.mem), size(o), v & size_mask(size(o)));
  }
};
struct ImmOperand {
  static constexpr bool kCanFault = false;
  static uint32_t read(const Context& c, int i) {
    return c.in.operand(i).imm & size_mask(c.in.op_size);
  }
};

// The kind looked up at run time.
inline uint32_t Context::read(int i) {
  switch (in.operand(i).kind) {
    case OperandKind::Reg: [[likely]] return RegOperand<>::read(*this, i);
    case OperandKind::Mem: return MemOperand<>::read(*this, i);
    default: return ImmOperand::read(*this, i);
  }
}
inline void Context::write(int i, uint32_t v) {
  if (!ok()) return;
  switch (in.operand(i).kind) {
    case OperandKind::Reg: RegOperand<>::write(*this, i, v); break;
    case OperandKind::Mem: MemOperand<>::write(*this, i, v); break;
    default: break;
  }
}

// After the operands' reads: false when one faulted (then nothing may be written).
template <typename... Operands>
bool reads_ok(const Context& c) {
  return !(Operands::kCanFault || ...) || c.ok();
}

}  // namespace p5
