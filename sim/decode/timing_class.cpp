#include "decode/timing_class.h"

namespace p5 {
namespace {

struct Timing {
  PairClass pair;
  uint8_t clocks;
  CycleClass cycle = CycleClass::Simple;
  const char* why = nullptr;  // for PU/NP
  uint8_t per_repeat = 0;
};

bool operand_is(const Insn& in, int i, OperandKind k) {
  return i < in.operand_count && in.operand(i).kind == k;
}
bool any_memory(const Insn& in) {
  for (int i = 0; i < in.operand_count; ++i)
    if (in.operand(i).kind == OperandKind::Mem) return true;
  return false;
}
bool any_immediate(const Insn& in) {
  for (int i = 0; i < in.operand_count; ++i)
    if (in.operand(i).kind == OperandKind::Imm) return true;
  return false;
}
bool is_accumulator(const Operand& o) {
  return o.kind == OperandKind::Reg && o.reg.gpr == 0 && o.reg.lane != Lane::High8;
}
uint8_t opcode_byte(const Insn& in) { return in.bytes[in.prefix_count]; }

// Count operand of a shift or rotate: 1 (by-one encoding or an immediate 1), an
// immediate, or CL.
enum class Count { One, Immediate, Cl };
Count count_of(const Insn& in) {
  if (in.form == Form::R1 || in.form == Form::M1) return Count::One;
  if (operand_is(in, 1, OperandKind::Imm)) return (in.operand(1).imm & 31) == 1 ? Count::One : Count::Immediate;
  return Count::Cl;
}

// ALU r,r/i = 1; r,m = 2 (read/modify); m,r/i = 3 (read/modify/write). [11, 4.1]
Timing alu(const Insn& in, PairClass pair, const char* why = nullptr) {
  if (operand_is(in, 0, OperandKind::Mem)) return {pair, 3, CycleClass::ReadModifyWrite, why};
  if (operand_is(in, 1, OperandKind::Mem)) return {pair, 2, CycleClass::ReadModify, why};
  return {pair, 1, CycleClass::Simple, why};
}

// Rotates: by 1 pairs in U (1 clock, 3 with memory); by another immediate or by CL it is
// not pairable, with the clocks of `by_imm` / `by_cl` for a register / memory operand.
struct NpClocks {
  uint8_t reg, mem;
  const char* why;
};
Timing rotate(const Insn& in, NpClocks by_imm, NpClocks by_cl) {
  const bool mem = any_memory(in);
  const Count c = count_of(in);
  if (c == Count::One)
    return mem ? Timing{PairClass::PU, 3, CycleClass::ReadModifyWrite, "rotate is U-only"}
               : Timing{PairClass::PU, 1, CycleClass::Simple, "rotate is U-only"};
  const NpClocks& np = c == Count::Immediate ? by_imm : by_cl;
  return {PairClass::NP, mem ? np.mem : np.reg, CycleClass::Simple, np.why};
}

Timing timing_of(const Insn& in) {
  const bool mem = any_memory(in);
  const unsigned size = in.op_size;
  switch (in.op) {
    case Op::Mov: return {PairClass::UV, 1};
    case Op::Lea: case Op::Nop: return {PairClass::UV, 1};
    case Op::Add: case Op::Or: case Op::And: case Op::Sub: case Op::Xor:
      return alu(in, PairClass::UV);
    case Op::Cmp:  // CMP m,r/i reads only: 2 clocks [11]
      return mem ? Timing{PairClass::UV, 2, CycleClass::ReadModify} : Timing{PairClass::UV, 1};
    case Op::Test:  // [2.5, 15.4]
      if (operand_is(in, 1, OperandKind::Imm)) {
        if (mem) return {PairClass::NP, 2, CycleClass::ReadModify, "TEST m,imm never pairs"};
        if (!is_accumulator(in.operand(0)))
          return {PairClass::NP, 1, CycleClass::Simple, "TEST r,imm pairs only with AL/AX/EAX"};
        return {PairClass::UV, 1};
      }
      return mem ? Timing{PairClass::UV, 2, CycleClass::ReadModify} : Timing{PairClass::UV, 1};
    case Op::Adc: case Op::Sbb: return alu(in, PairClass::PU, "ADC/SBB are U-only");
    case Op::Inc: case Op::Dec:
      return mem ? Timing{PairClass::UV, 3, CycleClass::ReadModifyWrite} : Timing{PairClass::UV, 1};
    case Op::Neg: case Op::Not:
      return {PairClass::NP, static_cast<uint8_t>(mem ? 3 : 1), CycleClass::Simple,
              "NEG/NOT are not pairable"};
    case Op::Shl: case Op::Shr: case Op::Sar:  // [2.2, 2.4, 11]
      if (count_of(in) == Count::Cl)
        return {PairClass::NP, static_cast<uint8_t>(mem ? 5 : 4), CycleClass::Simple,
                "shift by CL is not pairable"};
      return mem ? Timing{PairClass::PU, 3, CycleClass::ReadModifyWrite, "shift is U-only"}
                 : Timing{PairClass::PU, 1, CycleClass::Simple, "shift is U-only"};
    case Op::Rol: case Op::Ror:  // by imm != 1: Agner measured NP [15.3]
      return rotate(in, {1, 3, "rotate by an immediate other than 1 is not pairable"},
                    {4, 5, "rotate by CL is not pairable"});
    case Op::Rcl: case Op::Rcr:
      return rotate(in, {8, 10, "RCL/RCR by an immediate other than 1 are not pairable"},
                    {7, 9, "RCL/RCR by CL are not pairable"});
    case Op::Shld: case Op::Shrd:
      return {PairClass::NP, static_cast<uint8_t>(mem ? 5 : 4), CycleClass::Simple,
              "SHLD/SHRD are not pairable"};
    case Op::Mul: case Op::Imul1:
      return {PairClass::NP, static_cast<uint8_t>(size == 4 ? 9 : 11), CycleClass::Simple,
              "MUL/IMUL are not pairable"};
    case Op::Imul2: case Op::Imul3:
      return {PairClass::NP, 9, CycleClass::Simple, "IMUL is not pairable"};
    case Op::Div:
      return {PairClass::NP, static_cast<uint8_t>(size == 1 ? 17 : size == 2 ? 25 : 41),
              CycleClass::Simple, "DIV is not pairable"};
    case Op::Idiv:
      return {PairClass::NP, static_cast<uint8_t>(size == 1 ? 22 : size == 2 ? 30 : 46),
              CycleClass::Simple, "IDIV is not pairable"};
    case Op::Cbw: case Op::Cwde: return {PairClass::NP, 3, CycleClass::Simple, "CBW/CWDE are not pairable"};
    case Op::Cwd: case Op::Cdq: return {PairClass::NP, 2, CycleClass::Simple, "CWD/CDQ are not pairable"};
    case Op::Movzx: case Op::Movsx:
      return {PairClass::NP, 3, CycleClass::Simple, "MOVZX/MOVSX are not pairable"};
    case Op::Xchg: {
      const uint8_t op = opcode_byte(in);
      // 90+r is XCHG (E)AX,r; with memory the implicit LOCK makes it over 15 clocks [11.3].
      const uint8_t clocks = mem ? 15 : (op >= 0x91 && op <= 0x97) ? 2 : 3;
      return {PairClass::NP, clocks, CycleClass::Simple, "XCHG is not pairable"};
    }
    // Not in section 11: the Pentium data book's figures (XADD 3/4, CMPXCHG 6,
    // CMPXCHG8B 10, LEAVE 3, SCAS 4, CMPS 5).
    case Op::Xadd: return {PairClass::NP, static_cast<uint8_t>(mem ? 4 : 3), CycleClass::Simple, "XADD is not pairable"};
    case Op::Cmpxchg: return {PairClass::NP, 6, CycleClass::Simple, "CMPXCHG is not pairable"};
    case Op::Cmpxchg8b: return {PairClass::NP, 10, CycleClass::Simple, "CMPXCHG8B is not pairable"};
    case Op::Leave: return {PairClass::NP, 3, CycleClass::Simple, "LEAVE is not pairable"};
    case Op::Bswap: return {PairClass::NP, 1, CycleClass::Simple, "BSWAP is not pairable"};
    case Op::Setcc:
      return {PairClass::NP, static_cast<uint8_t>(mem ? 2 : 1), CycleClass::Simple, "SETcc is not pairable"};
    case Op::Bt: return {PairClass::NP, 4, CycleClass::Simple, "BT is not pairable"};
    case Op::Bts: case Op::Btr: case Op::Btc:
      return {PairClass::NP, 7, CycleClass::Simple, "BTS/BTR/BTC are not pairable"};
    // 7 is the minimum; the Pentium takes about 11+2n for a result bit n [11, AF97].
    case Op::Bsf: case Op::Bsr: return {PairClass::NP, 7, CycleClass::Simple, "BSF/BSR are not pairable"};
    case Op::Xlat: return {PairClass::NP, 4, CycleClass::Simple, "XLAT is not pairable"};
    case Op::Push:
      return mem ? Timing{PairClass::NP, 2, CycleClass::Simple, "PUSH m is not pairable"}
                 : Timing{PairClass::UV, 1};
    case Op::Pop:
      return mem ? Timing{PairClass::NP, 3, CycleClass::Simple, "POP m is not pairable"}
                 : Timing{PairClass::UV, 1};
    // PUSHF 3-5 and POPF 4-6 clocks: the minimum is used.
    case Op::Pushfd: return {PairClass::NP, 3, CycleClass::Simple, "PUSHF is not pairable"};
    case Op::Popfd: return {PairClass::NP, 4, CycleClass::Simple, "POPF is not pairable"};
    case Op::Pushad: case Op::Popad:
      return {PairClass::NP, 5, CycleClass::Simple, "PUSHA/POPA are not pairable"};
    case Op::Lahf: case Op::Sahf: return {PairClass::NP, 2, CycleClass::Simple, "LAHF/SAHF are not pairable"};
    case Op::Clc: case Op::Stc: case Op::Cmc: case Op::Cld: case Op::Std:
      return {PairClass::NP, 2, CycleClass::Simple, "flag instructions are not pairable"};
    case Op::Jmp: case Op::Call:
      if (in.is_indirect)
        return {PairClass::NP, 2, CycleClass::Simple, "indirect JMP/CALL is not pairable"};
      return {PairClass::PV, 1, CycleClass::Simple, "a branch pairs only in V"};
    case Op::Jcc: return {PairClass::PV, 1, CycleClass::Simple, "a branch pairs only in V"};
    case Op::Ret:
      return {PairClass::NP, static_cast<uint8_t>(in.operand_count ? 3 : 2), CycleClass::Simple,
              "RET is not pairable"};
    // LOOP 5-10 and JECXZ 4-11: the low figures; mispredictions add their penalty.
    case Op::Loop: case Op::Loope: case Op::Loopne:
      return {PairClass::NP, 5, CycleClass::Simple, "LOOP is not pairable"};
    case Op::Jecxz: return {PairClass::NP, 4, CycleClass::Simple, "JECXZ is not pairable"};
    // String instructions: plain / REP as base + per-iteration clocks [11]. The pipeline
    // issues each REP iteration as a slot: the first takes both, each further one its own.
    case Op::Lods:
      return in.rep != Rep::None ? Timing{PairClass::NP, 7, CycleClass::Simple, "string instructions are not pairable", 3}
                                 : Timing{PairClass::NP, 2, CycleClass::Simple, "string instructions are not pairable"};
    case Op::Stos:
      return in.rep != Rep::None ? Timing{PairClass::NP, 10, CycleClass::Simple, "string instructions are not pairable", 1}
                                 : Timing{PairClass::NP, 3, CycleClass::Simple, "string instructions are not pairable"};
    case Op::Movs:
      return in.rep != Rep::None ? Timing{PairClass::NP, 12, CycleClass::Simple, "string instructions are not pairable", 1}
                                 : Timing{PairClass::NP, 4, CycleClass::Simple, "string instructions are not pairable"};
    case Op::Scas:
      return in.rep != Rep::None ? Timing{PairClass::NP, 9, CycleClass::Simple, "string instructions are not pairable", 4}
                                 : Timing{PairClass::NP, 4, CycleClass::Simple, "string instructions are not pairable"};
    case Op::Cmps:
      return in.rep != Rep::None ? Timing{PairClass::NP, 8, CycleClass::Simple, "string instructions are not pairable", 4}
                                 : Timing{PairClass::NP, 5, CycleClass::Simple, "string instructions are not pairable"};
    case Op::Cpuid: return {PairClass::NP, 13, CycleClass::Simple, "CPUID is not pairable"};
    case Op::Rdtsc: return {PairClass::NP, 6, CycleClass::Simple, "RDTSC is not pairable"};
    case Op::Hlt: return {PairClass::NP, 1, CycleClass::Simple, "HLT is not pairable"};
    case Op::Unsupported: case Op::Invalid: break;
  }
  return {PairClass::NP, 1, CycleClass::Simple, "not executable"};
}

bool implicit_stack_op(const Insn& in) {
  switch (in.op) {
    case Op::Push: case Op::Pop: case Op::Call: case Op::Ret: case Op::Pushad:
    case Op::Popad: case Op::Pushfd: case Op::Popfd:
      return true;
    default:
      return false;
  }
}

constexpr RegSet kEsp = RegSet::of(reg32(Gpr::Esp));

// The short-form accumulator store MOV [moffs],AL/AX/EAX (A2/A3) counts for pairing as if
// it wrote the accumulator (3.15).
RegSet pairing_writes(const Insn& in) {
  RegSet w = in.regs_written;
  const uint8_t op = opcode_byte(in);
  if (in.op == Op::Mov && (op == 0xA2 || op == 0xA3))
    w |= RegSet::of({0, in.op_size == 1 ? Lane::Low8 : in.op_size == 2 ? Lane::Word : Lane::Dword});
  return w;
}

// Any write of any part of a register counts for AGI (6.3), except that the ESP changes of
// PUSH/POP/CALL/RET are predicted and never cause one; RET n does (6.5).
RegSet agi_writes(const Insn& in) {
  RegSet w = in.regs_written.whole();
  const bool ret_n = in.op == Op::Ret && in.operand_count > 0;
  return implicit_stack_op(in) && !ret_n ? w.without(kEsp) : w;
}

// Base and index registers, LEA's included (6.4); ESP for instructions that address the
// stack implicitly (6.5); LEAVE forms ESP from EBP.
RegSet agi_uses(const Insn& in) {
  RegSet r = in.addr_regs.whole();
  if (implicit_stack_op(in)) r |= kEsp;
  if (in.op == Op::Leave) r |= RegSet::of(reg32(Gpr::Ebp));
  return r;
}

}  // namespace

void classify_timing(Insn& in) {
  Timing t = timing_of(in);
  // Every prefix byte costs a decode clock on P1, and so does the 0Fh escape except on a
  // near Jcc [3.11, 7.1]; a prefixed pairable instruction can only go to U.
  const bool free_escape = in.op == Op::Jcc;
  in.decode_prefixes = static_cast<uint8_t>(in.prefix_count + (in.has_0f && !free_escape ? 1 : 0));
  if (t.pair == PairClass::UV && in.decode_prefixes > 0) {
    t.pair = PairClass::PU;
    t.why = "prefixed instructions are U-only";
  }
  // A displacement together with an immediate never pairs on P1 [3.10].
  if ((t.pair == PairClass::UV || t.pair == PairClass::PU) && in.has_displacement &&
      any_immediate(in) && any_memory(in)) {
    t.pair = PairClass::NP;
    t.why = "displacement and immediate together never pair";
  }
  in.pair = t.pair;
  in.clocks = t.clocks;
  in.cycle_class = t.cycle;
  in.not_pairable_why = t.why;
  in.clocks_per_repeat = t.per_repeat;
  in.pair_writes = pairing_writes(in);
  in.agi_writes = agi_writes(in);
  in.agi_uses = agi_uses(in);
}

}  // namespace p5
