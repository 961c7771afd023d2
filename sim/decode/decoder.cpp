// The only file that sees Capstone.
#include "decode/decoder.h"

#include <capstone/capstone.h>
#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "decode/reg_fixups.h"
#include "decode/timing_class.h"

namespace p5 {
namespace {

struct OpRow {
  Access access[3];
  uint32_t implicit_read;
  uint32_t implicit_write;
  uint32_t flags_read;
  uint32_t flags_written;
  uint32_t flags_undefined;
  bool uses_cond;
};

// COND in the table means "the flags of the instruction's condition code".
constexpr uint32_t kCondMarker = 1u << 31;

const OpRow& row_of(Op op) {
  using namespace eflags;
  using namespace fixups;
  using enum Access;
  constexpr uint32_t ARITH = kArith;
  constexpr uint32_t ARITH_NO_CF = kArith & ~CF;
  constexpr uint32_t USER = kUserWritable;
  constexpr uint32_t COND = kCondMarker;
  static const OpRow kRows[] = {
#define P5_OP(name, a1, a2, a3, ir, iw, fr, fw, fu) \
  {{a1, a2, a3}, ir, iw, (fr) & ~COND, fw, fu, ((fr) & COND) != 0},
#include "decode/op_table.def"
#undef P5_OP
  };
  (void)ARITH_NO_CF;
  (void)USER;
  return kRows[static_cast<int>(op)];
}

struct IdMap {
  unsigned id;
  Op op;
  Cond cond = Cond::None;
};

// Capstone instruction ids p5sim executes. Anything else is Unsupported.
constexpr IdMap kIds[] = {
    {X86_INS_MOV, Op::Mov}, {X86_INS_MOVZX, Op::Movzx}, {X86_INS_MOVSX, Op::Movsx},
    {X86_INS_ADD, Op::Add}, {X86_INS_OR, Op::Or}, {X86_INS_ADC, Op::Adc},
    {X86_INS_SBB, Op::Sbb}, {X86_INS_AND, Op::And}, {X86_INS_SUB, Op::Sub},
    {X86_INS_XOR, Op::Xor}, {X86_INS_CMP, Op::Cmp}, {X86_INS_TEST, Op::Test},
    {X86_INS_INC, Op::Inc}, {X86_INS_DEC, Op::Dec}, {X86_INS_NEG, Op::Neg},
    {X86_INS_NOT, Op::Not}, {X86_INS_SHL, Op::Shl}, {X86_INS_SAL, Op::Shl},
    {X86_INS_SHR, Op::Shr}, {X86_INS_SAR, Op::Sar}, {X86_INS_ROL, Op::Rol},
    {X86_INS_ROR, Op::Ror}, {X86_INS_RCL, Op::Rcl}, {X86_INS_RCR, Op::Rcr},
    {X86_INS_SHLD, Op::Shld}, {X86_INS_SHRD, Op::Shrd}, {X86_INS_MUL, Op::Mul},
    {X86_INS_IMUL, Op::Imul1}, {X86_INS_DIV, Op::Div}, {X86_INS_IDIV, Op::Idiv},
    {X86_INS_LEA, Op::Lea}, {X86_INS_XCHG, Op::Xchg}, {X86_INS_XADD, Op::Xadd},
    {X86_INS_CMPXCHG, Op::Cmpxchg}, {X86_INS_CMPXCHG8B, Op::Cmpxchg8b},
    {X86_INS_BSWAP, Op::Bswap}, {X86_INS_CBW, Op::Cbw}, {X86_INS_CWDE, Op::Cwde},
    {X86_INS_CWD, Op::Cwd}, {X86_INS_CDQ, Op::Cdq},
    {X86_INS_SETO, Op::Setcc, Cond::O}, {X86_INS_SETNO, Op::Setcc, Cond::NO},
    {X86_INS_SETB, Op::Setcc, Cond::B}, {X86_INS_SETAE, Op::Setcc, Cond::AE},
    {X86_INS_SETE, Op::Setcc, Cond::E}, {X86_INS_SETNE, Op::Setcc, Cond::NE},
    {X86_INS_SETBE, Op::Setcc, Cond::BE}, {X86_INS_SETA, Op::Setcc, Cond::A},
    {X86_INS_SETS, Op::Setcc, Cond::S}, {X86_INS_SETNS, Op::Setcc, Cond::NS},
    {X86_INS_SETP, Op::Setcc, Cond::P}, {X86_INS_SETNP, Op::Setcc, Cond::NP},
    {X86_INS_SETL, Op::Setcc, Cond::L}, {X86_INS_SETGE, Op::Setcc, Cond::GE},
    {X86_INS_SETLE, Op::Setcc, Cond::LE}, {X86_INS_SETG, Op::Setcc, Cond::G},
    {X86_INS_BT, Op::Bt}, {X86_INS_BTS, Op::Bts}, {X86_INS_BTR, Op::Btr},
    {X86_INS_BTC, Op::Btc}, {X86_INS_BSF, Op::Bsf}, {X86_INS_BSR, Op::Bsr},
    {X86_INS_PUSH, Op::Push}, {X86_INS_POP, Op::Pop}, {X86_INS_PUSHAL, Op::Pushad},
    {X86_INS_PUSHAW, Op::Pushad}, {X86_INS_POPAL, Op::Popad}, {X86_INS_POPAW, Op::Popad},
    {X86_INS_PUSHFD, Op::Pushfd}, {X86_INS_PUSHF, Op::Pushfd}, {X86_INS_POPFD, Op::Popfd},
    {X86_INS_POPF, Op::Popfd}, {X86_INS_CALL, Op::Call}, {X86_INS_RET, Op::Ret},
    {X86_INS_LEAVE, Op::Leave}, {X86_INS_JMP, Op::Jmp},
    {X86_INS_JO, Op::Jcc, Cond::O}, {X86_INS_JNO, Op::Jcc, Cond::NO},
    {X86_INS_JB, Op::Jcc, Cond::B}, {X86_INS_JAE, Op::Jcc, Cond::AE},
    {X86_INS_JE, Op::Jcc, Cond::E}, {X86_INS_JNE, Op::Jcc, Cond::NE},
    {X86_INS_JBE, Op::Jcc, Cond::BE}, {X86_INS_JA, Op::Jcc, Cond::A},
    {X86_INS_JS, Op::Jcc, Cond::S}, {X86_INS_JNS, Op::Jcc, Cond::NS},
    {X86_INS_JP, Op::Jcc, Cond::P}, {X86_INS_JNP, Op::Jcc, Cond::NP},
    {X86_INS_JL, Op::Jcc, Cond::L}, {X86_INS_JGE, Op::Jcc, Cond::GE},
    {X86_INS_JLE, Op::Jcc, Cond::LE}, {X86_INS_JG, Op::Jcc, Cond::G},
    {X86_INS_LOOP, Op::Loop}, {X86_INS_LOOPE, Op::Loope}, {X86_INS_LOOPNE, Op::Loopne},
    {X86_INS_JECXZ, Op::Jecxz}, {X86_INS_JCXZ, Op::Jecxz},  // JCXZ: 67h, refused below
    {X86_INS_MOVSB, Op::Movs}, {X86_INS_MOVSW, Op::Movs},
    {X86_INS_MOVSD, Op::Movs}, {X86_INS_STOSB, Op::Stos}, {X86_INS_STOSW, Op::Stos},
    {X86_INS_STOSD, Op::Stos}, {X86_INS_LODSB, Op::Lods}, {X86_INS_LODSW, Op::Lods},
    {X86_INS_LODSD, Op::Lods}, {X86_INS_SCASB, Op::Scas}, {X86_INS_SCASW, Op::Scas},
    {X86_INS_SCASD, Op::Scas}, {X86_INS_CMPSB, Op::Cmps}, {X86_INS_CMPSW, Op::Cmps},
    {X86_INS_CMPSD, Op::Cmps}, {X86_INS_CLC, Op::Clc}, {X86_INS_STC, Op::Stc},
    {X86_INS_CMC, Op::Cmc}, {X86_INS_CLD, Op::Cld}, {X86_INS_STD, Op::Std},
    {X86_INS_LAHF, Op::Lahf}, {X86_INS_SAHF, Op::Sahf}, {X86_INS_XLATB, Op::Xlat},
    {X86_INS_NOP, Op::Nop}, {X86_INS_PAUSE, Op::Nop}, {X86_INS_CPUID, Op::Cpuid},
    {X86_INS_RDTSC, Op::Rdtsc}, {X86_INS_HLT, Op::Hlt},
};

std::optional<IdMap> map_id(unsigned id) {
  for (const auto& m : kIds)
    if (m.id == id) return m;
  return std::nullopt;
}

std::optional<RegRef> map_reg(unsigned r) {
  auto d = [](Gpr g) { return RegRef{static_cast<uint8_t>(g), Lane::Dword}; };
  auto w = [](Gpr g) { return RegRef{static_cast<uint8_t>(g), Lane::Word}; };
  auto l = [](Gpr g) { return RegRef{static_cast<uint8_t>(g), Lane::Low8}; };
  auto h = [](Gpr g) { return RegRef{static_cast<uint8_t>(g), Lane::High8}; };
  switch (r) {
    case X86_REG_EAX: return d(Gpr::Eax);
    case X86_REG_ECX: return d(Gpr::Ecx);
    case X86_REG_EDX: return d(Gpr::Edx);
    case X86_REG_EBX: return d(Gpr::Ebx);
    case X86_REG_ESP: return d(Gpr::Esp);
    case X86_REG_EBP: return d(Gpr::Ebp);
    case X86_REG_ESI: return d(Gpr::Esi);
    case X86_REG_EDI: return d(Gpr::Edi);
    case X86_REG_AX: return w(Gpr::Eax);
    case X86_REG_CX: return w(Gpr::Ecx);
    case X86_REG_DX: return w(Gpr::Edx);
    case X86_REG_BX: return w(Gpr::Ebx);
    case X86_REG_SP: return w(Gpr::Esp);
    case X86_REG_BP: return w(Gpr::Ebp);
    case X86_REG_SI: return w(Gpr::Esi);
    case X86_REG_DI: return w(Gpr::Edi);
    case X86_REG_AL: return l(Gpr::Eax);
    case X86_REG_CL: return l(Gpr::Ecx);
    case X86_REG_DL: return l(Gpr::Edx);
    case X86_REG_BL: return l(Gpr::Ebx);
    case X86_REG_AH: return h(Gpr::Eax);
    case X86_REG_CH: return h(Gpr::Ecx);
    case X86_REG_DH: return h(Gpr::Edx);
    case X86_REG_BH: return h(Gpr::Ebx);
    default: return std::nullopt;
  }
}

bool is_shift_or_rotate(Op op) {
  switch (op) {
    case Op::Shl: case Op::Shr: case Op::Sar: case Op::Rol: case Op::Ror: case Op::Rcl:
    case Op::Rcr: return true;
    default: return false;
  }
}

bool is_string(Op op) {
  return op == Op::Movs || op == Op::Stos || op == Op::Lods || op == Op::Scas || op == Op::Cmps;
}

char kind_letter(const Operand& o) {
  switch (o.kind) {
    case OperandKind::Reg: return o.size == 1 && o.reg.gpr == 1 && o.reg.lane == Lane::Low8 ? 'c' : 'r';
    case OperandKind::Mem: return 'm';
    case OperandKind::Imm: return 'i';
    case OperandKind::None: return '-';
  }
  return '-';
}

Form classify(const Insn& in, uint8_t opcode) {
  std::string k;
  for (int i = 0; i < in.operand_count; ++i) k += kind_letter(in.operands[static_cast<size_t>(i)]);
  bool shift_by_one = opcode >= 0xD0 && opcode <= 0xD1;
  bool count_in_cl = is_shift_or_rotate(in.op) || in.op == Op::Shld || in.op == Op::Shrd;
  // CL as an ordinary operand (mov cl, 1) is just a register.
  if (!count_in_cl) {
    for (char& c : k)
      if (c == 'c') c = 'r';
  }
  if (in.is_branch && k == "i") return Form::Rel;
  if (k.empty()) return Form::None;
  if (k == "r" || k == "c") return Form::R;
  if (k == "m") return Form::M;
  if (k == "i") return Form::I;
  if (k[0] == 'c') k[0] = 'r';
  if (shift_by_one && k.size() == 2) return k[0] == 'r' ? Form::R1 : Form::M1;
  if (k == "rr" || k == "rc") return k[1] == 'c' ? Form::RCl : Form::RR;
  if (k == "rm") return Form::RM;
  if (k == "mr") return Form::MR;
  if (k == "mc") return Form::MCl;
  if (k == "ri") return Form::RI;
  if (k == "mi") return Form::MI;
  if (k == "rri") return Form::RRI;
  if (k == "rmi") return Form::RMI;
  if (k == "mri") return Form::MRI;
  if (k == "rrc") return Form::RRCl;
  if (k == "mrc") return Form::MRCl;
  return Form::Other;
}

}  // namespace

Decoder::Decoder() {
  csh h;
  if (cs_open(CS_ARCH_X86, CS_MODE_32, &h) != CS_ERR_OK)
    throw std::runtime_error("capstone: cs_open failed");
  cs_option(h, CS_OPT_DETAIL, CS_OPT_ON);
  handle_ = h;
  scratch_ = cs_malloc(h);
}

Decoder::~Decoder() {
  cs_free(static_cast<cs_insn*>(scratch_), 1);
  csh h = handle_;
  cs_close(&h);
}

Insn Decoder::decode(Addr addr, std::span<const uint8_t> bytes) const {
  Insn in;
  in.addr = addr;
  auto* ci = static_cast<cs_insn*>(scratch_);
  const uint8_t* code = bytes.data();
  size_t size = std::min<size_t>(bytes.size(), 15);
  uint64_t pc = addr;
  if (!cs_disasm_iter(handle_, &code, &size, &pc, ci)) {
    in.length = 1;
    in.bytes[0] = bytes.empty() ? 0 : bytes[0];
    in.text = "(bad)";
    in.problem = "bytes do not decode as an x86 instruction";
    return in;
  }
  in.length = static_cast<uint8_t>(ci->size);
  std::copy_n(ci->bytes, in.length, in.bytes.begin());
  in.text = ci->mnemonic;
  if (ci->op_str[0]) in.text += std::string(" ") + ci->op_str;

  const auto raw = std::span<const uint8_t>(in.bytes.data(), in.length);
  const fixups::Prefixes pre = fixups::scan_prefixes(raw);
  in.prefix_count = pre.count;
  const auto opcode = raw.subspan(pre.count);
  in.has_0f = !opcode.empty() && opcode[0] == 0x0F;

  auto unsupported = [&](std::string why) {
    in.op = Op::Unsupported;
    in.problem = std::move(why);
    return in;
  };

  auto mapped = map_id(ci->id);
  if (!mapped) return unsupported("not a Pentium integer instruction p5sim executes");
  if (fixups::is_p6_nop(opcode)) return unsupported("multi-byte NOP (0F 1F) is a P6 instruction");
  in.op = mapped->op;
  in.cond = mapped->cond;

  const cs_x86& x = ci->detail->x86;
  // 67h changes only how memory is addressed (and which counter LOOP and JECXZ count), so
  // an instruction without a memory operand runs as if it were not there.
  if (pre.address_size) {
    const bool counts_cx = in.op == Op::Loop || in.op == Op::Loope || in.op == Op::Loopne ||
                           in.op == Op::Jecxz;
    if (counts_cx)
      return unsupported("with the 67h prefix it counts in CX, which is not modelled");
    if (is_string(in.op) || in.op == Op::Xlat)
      return unsupported("16-bit addressing (67h prefix: SI, DI or BX) is not modelled");
    for (int i = 0; i < x.op_count; ++i)
      if (x.operands[i].type == X86_OP_MEM)
        return unsupported("16-bit addressing (67h prefix) is not modelled");
  }
  if (in.op == Op::Imul1 && x.op_count == 2) in.op = Op::Imul2;
  if (in.op == Op::Imul1 && x.op_count == 3) in.op = Op::Imul3;

  const OpRow& row = row_of(in.op);
  const bool string_op = is_string(in.op);
  if (string_op) {
    // MOVSD/CMPSD are also SSE2 mnemonics; only the A4-A7 forms are string instructions.
    if (opcode.empty() || opcode[0] < 0xA4 || opcode[0] > 0xAF)
      return unsupported("SSE instruction");
    in.op_size = fixups::string_operand_size(opcode[0], pre);
    in.rep = fixups::string_rep(in.op, pre.rep);
  } else {
    in.op_size = pre.operand_size ? 2 : 4;
  }

  // Explicit operands: string instructions, XLAT and the like have only implicit ones.
  int explicit_count = 0;
  for (Access a : row.access)
    if (a != Access::N) ++explicit_count;
  if (in.op == Op::Ret) explicit_count = x.op_count > 0 ? 1 : 0;
  if (string_op || in.op == Op::Xlat) explicit_count = 0;
  if (x.op_count < explicit_count && in.op != Op::Ret)
    return unsupported(fmt::format("expected {} operands, Capstone gave {}", explicit_count,
                                   x.op_count));

  for (int i = 0; i < explicit_count; ++i) {
    const cs_x86_op& co = x.operands[i];
    Operand& o = in.operands[static_cast<size_t>(i)];
    o.size = co.size;
    o.access = row.access[i];
    switch (co.type) {
      case X86_OP_REG: {
        auto r = map_reg(co.reg);
        if (!r) return unsupported(fmt::format("register {} is not modelled",
                                               cs_reg_name(handle_, co.reg)));
        o.kind = OperandKind::Reg;
        o.reg = *r;
        o.size = static_cast<uint8_t>(r->size());
        break;
      }
      case X86_OP_IMM:
        o.kind = OperandKind::Imm;
        o.imm = static_cast<uint32_t>(co.imm);
        break;
      case X86_OP_MEM: {
        o.kind = OperandKind::Mem;
        auto base = co.mem.base == X86_REG_INVALID ? std::optional<RegRef>(RegRef{})
                                                    : map_reg(co.mem.base);
        auto index = co.mem.index == X86_REG_INVALID ? std::optional<RegRef>(RegRef{})
                                                      : map_reg(co.mem.index);
        if (!base || !index) return unsupported("address register is not a 32-bit GPR");
        o.mem.base = base->gpr;
        o.mem.index = index->gpr;
        o.mem.scale = static_cast<uint8_t>(co.mem.scale);
        o.mem.disp = static_cast<int32_t>(co.mem.disp);
        break;
      }
      default:
        return unsupported("operand type not modelled");
    }
  }
  in.operand_count = static_cast<uint8_t>(explicit_count);
  in.has_displacement = x.encoding.disp_size > 0;

  // Operand size: the first explicit register/memory operand, else the prefix attribute.
  if (!string_op) {
    const bool sized_by_operand = in.operand_count > 0 &&
                                  in.operands[0].kind != OperandKind::Imm &&
                                  in.op != Op::Push && in.op != Op::Pop && in.op != Op::Call &&
                                  in.op != Op::Jmp && in.op != Op::Cmpxchg8b;
    if (sized_by_operand) in.op_size = in.operands[0].size;
  }

  for (int i = 0; i < in.operand_count; ++i) {
    const Operand& o = in.operands[static_cast<size_t>(i)];
    if (o.kind == OperandKind::Reg) {
      if (reads(o.access)) in.regs_read |= RegSet::of(o.reg);
      if (writes(o.access)) in.regs_written |= RegSet::of(o.reg);
    } else if (o.kind == OperandKind::Mem) {
      RegSet addr_regs = RegSet::of({o.mem.base, Lane::Dword}) |
                         RegSet::of({o.mem.index, Lane::Dword});
      in.addr_regs |= addr_regs;
      in.regs_read |= addr_regs;
      if (reads(o.access)) in.reads_memory = true;
      if (writes(o.access)) in.writes_memory = true;
    }
  }
  in.regs_read |= fixups::implicit_regs(row.implicit_read, in.op_size);
  in.regs_written |= fixups::implicit_regs(row.implicit_write, in.op_size);
  if (in.rep != Rep::None) {
    in.regs_read |= RegSet::of(reg32(Gpr::Ecx));
    in.regs_written |= RegSet::of(reg32(Gpr::Ecx));
  }

  in.flags_read = FlagSet(row.flags_read);
  if (row.uses_cond) in.flags_read |= flags_read_by(in.cond);
  in.flags_written = FlagSet(row.flags_written);
  in.flags_undefined = FlagSet(row.flags_undefined);

  // Memory touched implicitly.
  switch (in.op) {
    case Op::Push: case Op::Pushad: case Op::Pushfd: case Op::Call:
      in.writes_memory = true;
      break;
    case Op::Pop: case Op::Popad: case Op::Popfd: case Op::Ret: case Op::Leave:
    case Op::Xlat: case Op::Lods:
      in.reads_memory = true;
      break;
    case Op::Stos: in.writes_memory = true; break;
    case Op::Movs: in.reads_memory = in.writes_memory = true; break;
    case Op::Scas: case Op::Cmps: in.reads_memory = true; break;
    default: break;
  }
  if (in.op == Op::Xlat) in.addr_regs = RegSet::of(reg32(Gpr::Ebx)) | RegSet::of({0, Lane::Low8});
  if (string_op) {
    if (in.op != Op::Stos && in.op != Op::Scas) in.addr_regs |= RegSet::of(reg32(Gpr::Esi));
    if (in.op != Op::Lods) in.addr_regs |= RegSet::of(reg32(Gpr::Edi));
  }

  switch (in.op) {
    case Op::Jmp: case Op::Jcc: case Op::Call: case Op::Ret: case Op::Loop: case Op::Loope:
    case Op::Loopne: case Op::Jecxz:
      in.is_branch = true;
      break;
    default: break;
  }
  if (in.is_branch && in.op != Op::Ret) {
    const Operand& t = in.operands[0];
    if (t.kind == OperandKind::Imm) in.branch_target = t.imm;
    else in.is_indirect = true;
  }
  if (in.op == Op::Ret) in.is_indirect = true;

  in.form = classify(in, opcode.empty() ? 0 : opcode[in.has_0f ? 1 : 0]);
  classify_timing(in);
  return in;
}

}  // namespace p5
