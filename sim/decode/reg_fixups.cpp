#include "decode/reg_fixups.h"

namespace p5::fixups {

Prefixes scan_prefixes(std::span<const uint8_t> bytes) {
  Prefixes p;
  for (uint8_t b : bytes) {
    switch (b) {
      case 0x66: p.operand_size = true; break;
      case 0x67: p.address_size = true; break;
      case 0xF2: p.rep = Rep::Repne; break;
      case 0xF3: p.rep = Rep::Repe; break;
      case 0xF0:
      case 0x26:
      case 0x2E:
      case 0x36:
      case 0x3E:
      case 0x64:
      case 0x65: break;  // LOCK, segments
      default: return p;
    }
    ++p.count;
  }
  return p;
}

uint8_t string_operand_size(uint8_t opcode, const Prefixes& p) {
  if ((opcode & 1) == 0) return 1;  // A4, A6, AA, AC, AE: byte forms
  return p.operand_size ? 2 : 4;
}

Rep string_rep(Op op, Rep raw) {
  if (raw == Rep::None) return raw;
  if (op == Op::Scas || op == Op::Cmps) return raw;
  return Rep::Rep;  // MOVS/STOS/LODS repeat on ECX alone, whichever of F2/F3 it was
}

bool is_p6_nop(std::span<const uint8_t> op) {
  return op.size() >= 2 && op[0] == 0x0F && (op[1] == 0x1F || op[1] == 0x18);
}

RegSet implicit_regs(uint32_t tokens, uint8_t op_size) {
  auto lane = [&](Gpr g) { return RegSet::of({static_cast<uint8_t>(g), lane_for_size(op_size)}); };
  RegSet s;
  if (tokens & ImpAcc) s |= lane(Gpr::Eax);
  if (tokens & ImpAccHigh) s |= op_size == 1 ? RegSet::of({0, Lane::High8}) : lane(Gpr::Edx);
  if (tokens & ImpAl) s |= RegSet::of({0, Lane::Low8});
  if (tokens & ImpAh) s |= RegSet::of({0, Lane::High8});
  if (tokens & ImpAx) s |= RegSet::of({0, Lane::Word});
  if (tokens & ImpDx) s |= RegSet::of({2, Lane::Word});
  if (tokens & ImpEax) s |= RegSet::of(reg32(Gpr::Eax));
  if (tokens & ImpEcx) s |= RegSet::of(reg32(Gpr::Ecx));
  if (tokens & ImpEdx) s |= RegSet::of(reg32(Gpr::Edx));
  if (tokens & ImpEbx) s |= RegSet::of(reg32(Gpr::Ebx));
  if (tokens & ImpEsp) s |= RegSet::of(reg32(Gpr::Esp));
  if (tokens & ImpEbp) s |= RegSet::of(reg32(Gpr::Ebp));
  if (tokens & ImpEsi) s |= RegSet::of(reg32(Gpr::Esi));
  if (tokens & ImpEdi) s |= RegSet::of(reg32(Gpr::Edi));
  if (tokens & ImpAll) s |= RegSet::all();
  return s;
}

}  // namespace p5::fixups
