// Data movement and exchange: MOV/MOVZX/MOVSX/LEA, XCHG/XADD/CMPXCHG(8B), BSWAP,
// sign extension of the accumulator, SETcc, XLAT.
#include "exec/arith_flags.h"
#include "exec/context.h"
#include "exec/handlers.h"
#include "exec/operand_access.h"
#include "exec/shapes.h"

namespace p5 {
namespace {

RegRef accumulator(unsigned size) { return {0, lane_for_size(size)}; }

// Writes the source to the destination unless the source's read faulted. Flattened as the
// ALU bodies are (alu.cpp).
struct MovOp {
  template <typename S>
  [[gnu::flatten]] static void run(Context& c) {
    with_operand_kinds<S>([&](auto dst, auto src) {
      using Dst = decltype(dst);
      using Src = decltype(src);
      const uint32_t v = Src::read(c, 1);
      if (reads_ok<Src>(c)) Dst::write(c, 0, v);
    });
  }
};

}  // namespace

// MOV's handler (shaped_ops.def): its body compiled for the instruction's form and size.
Handler shaped_Mov(const Insn& in) { return shaped_handler<MovOp>(in, BinaryForms{}); }

// The source's read zero-extends it; after a faulting read the write is dropped.
void exec_Movzx(Context& c) { c.write(0, c.read(1)); }
void exec_Movsx(Context& c) {
  c.write(0, static_cast<uint32_t>(sign_extend(c.read(1), c.in.operand(1).size)));
}
void exec_Lea(Context& c) { c.write(0, c.effective_address(c.in.operand(1).mem)); }

// The memory operand is stored before the register: its address may use the register
// (xchg [ebx+4], bl), and the processor forms the address once, from the old value.
void exec_Xchg(Context& c) {
  uint32_t a = c.read(0), b = c.read(1);
  if (c.in.operand(0).kind == OperandKind::Mem) {
    c.write(0, b);
    c.write(1, a);
  } else {
    c.write(1, a);
    c.write(0, b);
  }
}

// As for XCHG, memory first; with two registers DEST is written last, so that
// XADD r, r leaves the sum.
void exec_Xadd(Context& c) {
  uint32_t dst = c.read(0), src = c.read(1);
  auto r = add_with_flags(dst, src, 0, c.in.op_size);
  if (c.in.operand(0).kind == OperandKind::Mem) {
    c.write(0, r.value);
    c.write(1, dst);
  } else {
    c.write(1, dst);
    c.write(0, r.value);
  }
  c.set_flags(eflags::kArith, r.flags);
}

void exec_Cmpxchg(Context& c) {
  const RegRef acc = accumulator(c.in.op_size);
  uint32_t dst = c.read(0), a = c.cpu.get(acc);
  auto r = sub_with_flags(a, dst, 0, c.in.op_size);
  if (a == dst) {
    c.write(0, c.read(1));
  } else {
    c.write(0, dst);  // the processor writes the old value back when the compare fails
    c.set_reg(acc, dst);
  }
  c.set_flags(eflags::kArith, r.flags);
}

void exec_Cmpxchg8b(Context& c) {
  const Addr a = c.effective_address(c.in.operand(0).mem);
  const uint64_t old = c.load(a, 8);
  const uint64_t expected =
      (static_cast<uint64_t>(c.cpu.reg(Gpr::Edx)) << 32) | c.cpu.reg(Gpr::Eax);
  if (old == expected) {
    c.store(a, 8, (static_cast<uint64_t>(c.cpu.reg(Gpr::Ecx)) << 32) | c.cpu.reg(Gpr::Ebx));
    c.set_flags(eflags::ZF, eflags::ZF);
  } else {
    c.store(a, 8, old);
    c.set_gpr(Gpr::Eax, static_cast<uint32_t>(old));
    c.set_gpr(Gpr::Edx, static_cast<uint32_t>(old >> 32));
    c.set_flags(eflags::ZF, 0);
  }
}

void exec_Bswap(Context& c) { c.write(0, __builtin_bswap32(c.read(0))); }

void exec_Cbw(Context& c) {
  c.set_reg({0, Lane::Word}, static_cast<uint32_t>(sign_extend(c.cpu.get({0, Lane::Low8}), 1)));
}
void exec_Cwde(Context& c) {
  c.set_gpr(Gpr::Eax, static_cast<uint32_t>(sign_extend(c.cpu.get({0, Lane::Word}), 2)));
}
void exec_Cwd(Context& c) {
  c.set_reg({2, Lane::Word}, (c.cpu.reg(Gpr::Eax) & 0x8000) ? 0xFFFF : 0);
}
void exec_Cdq(Context& c) {
  c.set_gpr(Gpr::Edx, (c.cpu.reg(Gpr::Eax) & 0x80000000u) ? 0xFFFFFFFFu : 0);
}

void exec_Setcc(Context& c) { c.write(0, cond_holds(c.in.cond, c.cpu.eflags) ? 1 : 0); }

void exec_Xlat(Context& c) {
  const Addr a = c.cpu.reg(Gpr::Ebx) + (c.cpu.reg(Gpr::Eax) & 0xFF);
  c.set_reg({0, Lane::Low8}, static_cast<uint32_t>(c.load(a, 1)));
}

}  // namespace p5
