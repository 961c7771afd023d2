#pragma once
#include <array>
#include <type_traits>

#include "decode/insn.h"
#include "exec/cpu_state.h"
#include "exec/effects.h"
#include "exec/handler.h"
#include "exec/memory.h"

namespace p5 {

class Executor;

// Sizes are 1, 2 or 4 bytes; 64-bit arithmetic makes the dword mask need no branch.
constexpr uint32_t size_mask(unsigned size) {
  return static_cast<uint32_t>((uint64_t{1} << (8 * size)) - 1);
}
constexpr uint32_t sign_bit(unsigned size) { return 1u << (8 * size - 1); }
constexpr int32_t sign_extend(uint32_t v, unsigned size) {
  return size >= 4 ? static_cast<int32_t>(v)
                   : static_cast<int32_t>(v << (32 - 8 * size)) >> (32 - 8 * size);
}

// PF of each low byte: set when the byte has an even number of one bits.
inline constexpr std::array<uint8_t, 256> kParityFlag = [] {
  std::array<uint8_t, 256> t{};
  for (unsigned i = 0; i < 256; ++i)
    t[i] = __builtin_parity(i) ? 0 : static_cast<uint8_t>(eflags::PF);
  return t;
}();

// ZF, SF and PF of a result, without branches: SF is the sign bit moved to bit 7.
inline uint32_t zsp_flags(uint32_t result, unsigned size) {
  static_assert(eflags::SF == 0x80);
  result &= size_mask(size);
  return (result == 0 ? eflags::ZF : 0) | ((result >> (8 * size - 8)) & eflags::SF) |
         kParityFlag[result & 0xFF];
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

// Operand access with the kind fixed at compile time, so that a body compiled once per
// operand form (with_operand_kinds) tests no kinds: a register form has no branches.
// A register of Size bytes: a dword register is its whole GPR, so it needs no lane; 0 when
// the size is not known.
template <unsigned Size = 0>
struct RegOperand {
  static constexpr bool kCanFault = false;
  static uint32_t read(const Context& c, int i) {
    const RegRef r = c.in.operand(i).reg;
    if constexpr (Size == 4) return c.cpu.gpr[r.gpr];
    else return c.cpu.get(r);
  }
  static void write(Context& c, int i, uint32_t v) {
    const RegRef r = c.in.operand(i).reg;
    if constexpr (Size == 4) c.cpu.gpr[r.gpr] = v;
    else c.cpu.set(r, v);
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
// The kind looked up at run time, for forms with_operand_kinds does not list.
struct AnyOperand {
  static constexpr bool kCanFault = true;
  static uint32_t read(Context& c, int i) { return c.read(i); }
  static void write(Context& c, int i, uint32_t v) { c.write(i, v); }
};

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

// What a body was compiled for: Shape<form, size> fixes the operand form and size, so that
// its with_operand_* calls are resolved at compile time and a step runs no dispatch;
// AnyShape reads them from the instruction. The decoder fixed both (Insn::form, op_size).
struct AnyShape {};
template <Form F, unsigned Size>
struct Shape {
  static constexpr Form form = F;
  static constexpr unsigned size = Size;
};

// Calls body with the accessors of form F: (dst, src) for two operands, (target) for one;
// the register and memory accessors know their size when Size does (0: not known).
template <Form F>
inline constexpr bool kListedForm = F == Form::RR || F == Form::RM || F == Form::RI ||
                                    F == Form::MR || F == Form::MI || F == Form::R || F == Form::M;
template <Form F, unsigned Size, typename Body>
void with_kinds(Body&& body) {
  using Reg = RegOperand<Size>;
  using Mem = MemOperand<Size>;
  if constexpr (F == Form::RR) return body(Reg{}, Reg{});
  else if constexpr (F == Form::RM) return body(Reg{}, Mem{});
  else if constexpr (F == Form::RI) return body(Reg{}, ImmOperand{});
  else if constexpr (F == Form::MR) return body(Mem{}, Reg{});
  else if constexpr (F == Form::MI) return body(Mem{}, ImmOperand{});
  else if constexpr (F == Form::R) return body(Reg{});
  else if constexpr (F == Form::M) return body(Mem{});
  else static_assert(kListedForm<F>, "a form with_operand_kind(s) lists");
}

// The same with the form of the shape, or, for AnyShape, of the instruction.
template <typename S, typename Body>
void with_operand_kinds(Context& c, Body&& body) {
  if constexpr (!std::is_same_v<S, AnyShape>) {
    return with_kinds<S::form, S::size>(body);
  } else {
    switch (c.in.form) {
      case Form::RR: return with_kinds<Form::RR, 0>(body);
      case Form::RM: return with_kinds<Form::RM, 0>(body);
      case Form::RI: return with_kinds<Form::RI, 0>(body);
      case Form::MR: return with_kinds<Form::MR, 0>(body);
      case Form::MI: return with_kinds<Form::MI, 0>(body);
      default: return body(AnyOperand{}, AnyOperand{});
    }
  }
}
// The same for a one-operand form.
template <typename S, typename Body>
void with_operand_kind(Context& c, Body&& body) {
  if constexpr (!std::is_same_v<S, AnyShape>) {
    return with_kinds<S::form, S::size>(body);
  } else {
    switch (c.in.form) {
      case Form::R: return with_kinds<Form::R, 0>(body);
      case Form::M: return with_kinds<Form::M, 0>(body);
      default: return body(AnyOperand{});
    }
  }
}

// Calls body with the operand-size attribute as a constant, so that the masks and sign
// bits of the flag computation fold away. ALU operands are 1, 2 or 4 bytes.
template <typename S, typename Body>
void with_operand_size(const Context& c, Body&& body) {
  if constexpr (!std::is_same_v<S, AnyShape>) {
    return body(std::integral_constant<unsigned, S::size>{});
  } else {
    switch (c.in.op_size) {
      case 1: return body(std::integral_constant<unsigned, 1>{});
      case 2: return body(std::integral_constant<unsigned, 2>{});
      default: return body(std::integral_constant<unsigned, 4>{});
    }
  }
}

// The forms a shaped body has an instantiation for, each in the three sizes.
template <Form... F>
struct Forms {};
using BinaryForms = Forms<Form::RR, Form::RM, Form::RI, Form::MR, Form::MI>;
using UnaryForms = Forms<Form::R, Form::M>;

template <typename Body, Form F>
Handler sized_handler(unsigned size) {
  switch (size) {
    case 1: return &Body::template run<Shape<F, 1>>;
    case 2: return &Body::template run<Shape<F, 2>>;
    default: return &Body::template run<Shape<F, 4>>;
  }
}
// Body::run's instantiation for in's form and size, or null when the form is not one of
// the list or an operand is of another size (the op's exec_ function, which dispatches at
// run time, serves it then).
template <typename Body, Form... F>
Handler shaped_handler(const Insn& in, Forms<F...>) {
  for (int i = 0; i < in.operand_count; ++i) {
    const Operand& o = in.operand(i);
    if (o.kind != OperandKind::Imm && o.size != in.op_size) return nullptr;
  }
  Handler h = nullptr;
  ((in.form == F ? (void)(h = sized_handler<Body, F>(in.op_size)) : void()), ...);
  return h;
}
// Defines an op's two entry points from its body: exec_<name> for any form, and
// shaped_<name>, the handler for an instruction of a common form.
#define P5_SHAPED_OP(name, Body, forms)                                     \
  void exec_##name(Context& c) { Body::run<AnyShape>(c); }                  \
  Handler shaped_##name(const Insn& in) { return shaped_handler<Body>(in, forms{}); }

// One body per Op, in the family files (alu.cpp, shift.cpp, ...).
#define P5_OP(name, ...) void exec_##name(Context& c);
#include "decode/op_table.def"
#undef P5_OP
// The ops with shaped bodies: their handler is chosen once per decoded instruction.
#define P5_SHAPED(name) Handler shaped_##name(const Insn& in);
#include "exec/shaped_ops.def"
#undef P5_SHAPED

}  // namespace p5
