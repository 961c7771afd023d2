// BT/BTS/BTR/BTC and BSF/BSR.
#include "exec/arith_flags.h"
#include "exec/context.h"
#include "exec/handlers.h"
#include "exec/operand_access.h"

namespace p5 {
namespace {

enum class BitAction { Test, Set, Reset, Complement };

// With a register bit offset and a memory operand the offset selects a bit anywhere in
// memory (signed, relative to the operand's address); otherwise it is taken modulo the
// operand size.
void bit_op(Context& c, BitAction action) {
  const Operand& dst = c.in.operand(0);
  const unsigned bits = 8u * c.in.op_size;
  uint32_t offset = c.read(1);
  Addr addr = 0;
  uint32_t value;
  if (dst.kind == OperandKind::Mem && c.in.operand(1).kind == OperandKind::Reg) {
    const int32_t signed_offset = sign_extend(offset, c.in.op_size);
    const int32_t unit = signed_offset >> (bits == 32 ? 5 : 4);
    addr = c.effective_address(dst.mem) + static_cast<Addr>(unit) * c.in.op_size;
    offset = static_cast<uint32_t>(signed_offset) & (bits - 1);
    value = static_cast<uint32_t>(c.load(addr, c.in.op_size));
  } else {
    offset &= bits - 1;
    if (dst.kind == OperandKind::Mem) addr = c.effective_address(dst.mem);
    value = dst.kind == OperandKind::Mem ? static_cast<uint32_t>(c.load(addr, c.in.op_size))
                                         : c.read(0);
  }
  const uint32_t bit = 1u << offset;
  c.set_flags(eflags::CF, (value & bit) ? eflags::CF : 0);
  uint32_t out = value;
  switch (action) {
    case BitAction::Test: return;
    case BitAction::Set: out |= bit; break;
    case BitAction::Reset: out &= ~bit; break;
    case BitAction::Complement: out ^= bit; break;
  }
  if (dst.kind == OperandKind::Mem)
    c.store(addr, c.in.op_size, out);
  else
    c.write(0, out);
}

// The destination is undefined for a zero source; the Pentium leaves it unchanged.
template <bool kForward>
void bit_scan(Context& c) {
  const uint32_t src = c.read(1);
  if (src == 0) {
    c.set_flags(eflags::ZF, eflags::ZF);
    return;
  }
  c.write(0, kForward ? __builtin_ctz(src) : 31 - __builtin_clz(src));
  c.set_flags(eflags::ZF, 0);
}

}  // namespace

void exec_Bt(Context& c) { bit_op(c, BitAction::Test); }
void exec_Bts(Context& c) { bit_op(c, BitAction::Set); }
void exec_Btr(Context& c) { bit_op(c, BitAction::Reset); }
void exec_Btc(Context& c) { bit_op(c, BitAction::Complement); }
void exec_Bsf(Context& c) { bit_scan<true>(c); }
void exec_Bsr(Context& c) { bit_scan<false>(c); }

}  // namespace p5
