#include "diff/sequence_generator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <iterator>

#include "core/flags.h"
#include "core/reg.h"

namespace p5::test {
namespace {

constexpr const char* kReg32[] = {"eax", "ecx", "edx", "ebx", "esp", "ebp", "esi", "edi"};
constexpr const char* kReg16[] = {"ax", "cx", "dx", "bx", "sp", "bp", "si", "di"};
// Byte registers in encoding order: 0-3 are the low bytes of EAX-EBX, 4-7 their high bytes.
constexpr const char* kReg8[] = {"al", "cl", "dl", "bl", "ah", "ch", "dh", "bh"};
constexpr const char* kConds[] = {"o", "no", "b", "ae", "e", "ne", "be", "a",
                                  "s", "ns", "p", "np", "l", "ge", "le", "g"};
constexpr uint8_t kEsp = static_cast<uint8_t>(Gpr::Esp);

constexpr uint32_t bit(unsigned gpr) { return 1u << gpr; }
constexpr uint32_t kEaxBit = bit(0), kEcxBit = bit(1), kEdxBit = bit(2);
constexpr uint32_t kEspBit = bit(kEsp);

std::string reg(uint8_t gpr, unsigned size) {
  return size == 4 ? kReg32[gpr] : size == 2 ? kReg16[gpr] : kReg8[gpr];
}

const char* size_word(unsigned size) {
  switch (size) {
    case 1: return "byte";
    case 2: return "word";
    case 4: return "dword";
    default: return "";  // CMPXCHG8B: NASM takes the size from the mnemonic
  }
}

const char* suffix(unsigned size) { return size == 1 ? "b" : size == 2 ? "w" : "d"; }

uint32_t mask_of(unsigned size) { return size >= 4 ? 0xFFFFFFFFu : (1u << (8 * size)) - 1; }

int32_t to_signed(uint32_t v, unsigned size) {
  return size >= 4 ? static_cast<int32_t>(v)
                   : static_cast<int32_t>(v << (32 - 8 * size)) >> (32 - 8 * size);
}

std::string hex(uint32_t v) { return fmt::format("0x{:x}", v); }

// "+0x10", "-0x8" or "" for zero: a displacement appended to an address expression.
std::string displacement(int64_t d) {
  if (d == 0) return "";
  return d < 0 ? fmt::format("-0x{:x}", -d) : fmt::format("+0x{:x}", d);
}

}  // namespace

// A memory operand: its address registers were loaded by lines already emitted.
struct SequenceGenerator::MemOperand {
  std::string segment;  // "es:" etc., or empty
  std::string expr;     // the address inside the brackets
  uint32_t regs = 0;    // GPRs the address uses
  std::string at(unsigned size, int32_t extra = 0) const {
    const char* w = size_word(size);
    return fmt::format("{}{}[{}{}{}]", w, *w ? " " : "", segment, expr, displacement(extra));
  }
};

void fill_random_bytes(uint64_t seed, std::span<uint8_t> out) {
  std::mt19937_64 rng(seed);
  for (size_t i = 0; i < out.size(); i += 8) {
    uint64_t v = rng();
    // Zeros and all-ones now and then: zero sources for BSF/BSR, runs that REPE CMPS and
    // SCAS can match.
    switch (v & 15) {
      case 0: v = 0; break;
      case 1: v = ~0ull; break;
      default: break;
    }
    std::memcpy(out.data() + i, &v, std::min<size_t>(8, out.size() - i));
  }
}

uint32_t SequenceGenerator::value(unsigned size) {
  static constexpr uint32_t kEdges[] = {0,          1,          2,          0xFFFFFFFF, 0x7F,
                                        0x80,       0xFF,       0x7FFF,     0x8000,     0xFFFF,
                                        0x7FFFFFFF, 0x80000000, 0x0F0F0F0F, 0x10};
  const uint32_t m = mask_of(size);
  switch (below(8)) {
    case 0: return kEdges[below(std::size(kEdges))] & m;
    case 1: return below(33) & m;
    case 2: return (0u - below(33)) & m;
    case 3: return ((m >> 1) + 1 + between(-2, 2)) & m;  // around the sign bit
    default: return static_cast<uint32_t>(next()) & m;
  }
}

unsigned SequenceGenerator::operand_size() {
  const uint32_t r = below(100);
  return r < 30 ? 1 : r < 55 ? 2 : 4;
}

unsigned SequenceGenerator::wide_size() { return chance(40) ? 2 : 4; }

uint8_t SequenceGenerator::writable_gpr(uint32_t avoid) {
  avoid |= kEspBit;
  for (;;) {
    const auto g = static_cast<uint8_t>(below(8));
    if (!(avoid & bit(g))) return g;
  }
}

std::string SequenceGenerator::dst_reg(unsigned size, uint32_t avoid) {
  if (size == 1) {
    for (;;) {
      const auto enc = static_cast<uint8_t>(below(8));
      if (avoid & bit(enc & 3)) continue;
      return kReg8[enc];
    }
  }
  return reg(writable_gpr(avoid), size);
}

// Sources may be ESP: its value is the same in both and reading it changes nothing.
std::string SequenceGenerator::src_reg(unsigned size, uint32_t avoid) {
  if (size != 1 && !(avoid & kEspBit) && chance(10)) return reg(kEsp, size);
  return dst_reg(size, avoid);
}

std::string SequenceGenerator::imm(uint32_t v) const { return hex(v); }

std::string SequenceGenerator::new_label(const char* what) {
  return fmt::format("{}_{}{}", prefix_, what, label_count_++);
}

void SequenceGenerator::line(const std::string& text) {
  *out_ += "    ";
  *out_ += text;
  *out_ += '\n';
}

SequenceGenerator::MemOperand SequenceGenerator::mem(unsigned size, uint32_t avoid, Margin margin,
                                                     bool written) {
  MemOperand m;
  // Segment overrides change nothing in a flat model but must decode and run in both.
  // CS is read-only in protected mode, so it only appears on operands that are read.
  if (chance(15)) {
    static constexpr const char* kSegments[] = {"ds:", "es:", "ss:", "cs:"};
    m.segment = kSegments[below(written ? 3 : 4)];
  }
  // Offsets into the data region that keep the whole access (and its margin) inside.
  const int32_t lo = static_cast<int32_t>(margin.below);
  const int32_t hi = static_cast<int32_t>(kDiffDataSize - size - margin.above);
  auto disp = [&]() -> int32_t {
    const uint32_t r = below(10);
    if (r < 2) return 0;
    if (r < 7) return between(-128, 127);
    return between(-0x3000, 0x3000);
  };

  const uint32_t form = below(100);
  if (form < 12) {
    m.expr = hex(kDiffDataBase + static_cast<uint32_t>(between(lo, hi)));
    return m;
  }
  if (form < 22 && !in_subroutine_ && !(avoid & kEspBit)) {
    // The stack just above ESP: mapped, randomised and compared like the data region.
    const int32_t d = between(static_cast<int32_t>(margin.below), 0x40);
    m.expr = "esp" + displacement(d);
    m.regs = kEspBit;
    return m;
  }

  const bool with_index = form >= 55;
  const bool with_base = form < 88;
  uint8_t base = 0xFF;
  if (with_base) {
    base = writable_gpr(avoid);
    m.regs |= bit(base);
  }
  int32_t index_min = 0, index_max = 0;
  std::string index_expr;
  if (with_index) {
    const uint8_t index = writable_gpr(avoid | m.regs);
    const int32_t scale = 1 << below(4);
    if (index < 4 && chance(50)) {
      // Bounded but unknown: the low byte of whatever the register holds.
      line(fmt::format("movzx {}, {}", kReg32[index], kReg8[index]));
      index_max = 255 * scale;
    } else {
      const int32_t v = between(-32, 255);
      line(fmt::format("mov {}, {}", kReg32[index], v));
      index_min = index_max = v * scale;
    }
    index_expr = fmt::format("{}*{}", kReg32[index], scale);
    m.regs |= bit(index);
  }
  // Where the access goes when the index contributes nothing.
  const int32_t target = between(lo - index_min, hi - index_max);
  if (!with_base) {
    m.expr = index_expr + "+" + hex(kDiffDataBase + static_cast<uint32_t>(target));
    return m;
  }
  const int32_t d = disp();
  line(fmt::format("mov {}, {}", kReg32[base],
                   hex(kDiffDataBase + static_cast<uint32_t>(target - d))));
  m.expr = kReg32[base];
  if (with_index) m.expr += "+" + index_expr;
  m.expr += displacement(d);
  return m;
}

std::string SequenceGenerator::lea_address() {
  std::string expr;
  const uint32_t form = below(4);
  if (form != 0) expr = kReg32[below(8)];
  if (form != 1) {
    uint8_t index;
    do index = static_cast<uint8_t>(below(8));
    while (index == kEsp);
    if (!expr.empty()) expr += "+";
    expr += fmt::format("{}*{}", kReg32[index], 1 << below(4));
  }
  const uint32_t d = chance(30)   ? 0
                     : chance(50) ? static_cast<uint32_t>(between(-128, 127))
                                  : static_cast<uint32_t>(next());
  if (expr.empty()) return hex(d);
  return expr + displacement(static_cast<int32_t>(d));
}

// ---- instruction families ----

void SequenceGenerator::gen_mov() {
  const unsigned size = operand_size();
  switch (below(5)) {
    case 0: {
      const std::string d = dst_reg(size), s = src_reg(size);
      line(fmt::format("mov {}, {}", d, s));
      break;
    }
    case 1: {
      // With EAX/AX/AL and an absolute address NASM picks the A0-A3 (moffs) forms.
      const MemOperand m = mem(size, 0, {}, false);
      const std::string d = dst_reg(size);
      line(fmt::format("mov {}, {}", d, m.at(size)));
      break;
    }
    case 2: {
      const MemOperand m = mem(size);
      const std::string s = src_reg(size);
      line(fmt::format("mov {}, {}", m.at(size), s));
      break;
    }
    case 3: {
      const std::string d = dst_reg(size);
      line(fmt::format("mov {}, {}", d, imm(value(size))));
      break;
    }
    default: {
      const MemOperand m = mem(size);
      line(fmt::format("mov {}, {}", m.at(size), imm(value(size))));
      break;
    }
  }
}

void SequenceGenerator::gen_movx() {
  const char* op = chance(50) ? "movzx" : "movsx";
  const unsigned dsize = wide_size();
  const unsigned ssize = dsize == 4 && chance(50) ? 2 : 1;
  if (chance(50)) {
    const std::string s = src_reg(ssize), d = dst_reg(dsize);
    line(fmt::format("{} {}, {}", op, d, s));
  } else {
    const MemOperand m = mem(ssize, 0, {}, false);
    const std::string d = dst_reg(dsize);
    line(fmt::format("{} {}, {}", op, d, m.at(ssize)));
  }
}

void SequenceGenerator::gen_alu() {
  static constexpr const char* kOps[] = {"add", "or", "adc", "sbb", "and", "sub", "xor", "cmp"};
  const char* op = kOps[below(8)];
  const bool is_cmp = std::strcmp(op, "cmp") == 0;
  const unsigned size = operand_size();
  auto immediate = [&]() {
    // 83 /x (sign-extended byte) or the full-width 81 /x and accumulator forms.
    if (size == 1) return imm(value(1));
    if (chance(40)) return imm(static_cast<uint32_t>(between(-128, 127)) & mask_of(size));
    return fmt::format("strict {} {}", size_word(size), imm(value(size)));
  };
  switch (below(5)) {
    case 0: {
      const std::string d = is_cmp ? src_reg(size) : dst_reg(size), s = src_reg(size);
      line(fmt::format("{} {}, {}", op, d, s));
      break;
    }
    case 1: {
      const MemOperand m = mem(size, 0, {}, false);
      const std::string d = is_cmp ? src_reg(size) : dst_reg(size);
      line(fmt::format("{} {}, {}", op, d, m.at(size)));
      break;
    }
    case 2: {
      const MemOperand m = mem(size, 0, {}, !is_cmp);
      const std::string s = src_reg(size);
      line(fmt::format("{} {}, {}", op, m.at(size), s));
      break;
    }
    case 3: {
      const std::string d = is_cmp ? src_reg(size) : dst_reg(size);
      line(fmt::format("{} {}, {}", op, d, immediate()));
      break;
    }
    default: {
      const MemOperand m = mem(size, 0, {}, !is_cmp);
      line(fmt::format("{} {}, {}", op, m.at(size), immediate()));
      break;
    }
  }
}

void SequenceGenerator::gen_test() {
  const unsigned size = operand_size();
  switch (below(4)) {
    case 0: {
      const std::string a = src_reg(size), b = src_reg(size);
      line(fmt::format("test {}, {}", a, b));
      break;
    }
    case 1: {
      const MemOperand m = mem(size, 0, {}, false);
      const std::string r = src_reg(size);
      line(fmt::format("test {}, {}", m.at(size), r));
      break;
    }
    case 2: {
      const std::string r = src_reg(size);
      line(fmt::format("test {}, {}", r, imm(value(size))));
      break;
    }
    default: {
      const MemOperand m = mem(size, 0, {}, false);
      line(fmt::format("test {}, {}", m.at(size), imm(value(size))));
      break;
    }
  }
}

void SequenceGenerator::gen_unary() {
  static constexpr const char* kOps[] = {"inc", "dec", "neg", "not"};
  const char* op = kOps[below(4)];
  const unsigned size = operand_size();
  if (chance(60)) {
    line(fmt::format("{} {}", op, dst_reg(size)));
  } else {
    const MemOperand m = mem(size);
    line(fmt::format("{} {}", op, m.at(size)));
  }
}

void SequenceGenerator::gen_shift() {
  static constexpr const char* kOps[] = {"shl", "shr", "sar", "rol", "ror", "rcl", "rcr"};
  const char* op = kOps[below(7)];
  const unsigned size = operand_size(), n = 8 * size;
  auto count = [&]() -> uint32_t {
    const uint32_t edges[] = {0, 1, 2, n - 1, n, n + 1, 2 * n, 31, 32, 33, 255};
    return chance(50) ? edges[below(std::size(edges))] : below(32);
  };
  const uint32_t form = below(3);  // by 1 (D0/D1), by an immediate (C0/C1), by CL (D2/D3)
  const bool to_memory = chance(35);
  std::string dst;
  if (form == 2 && chance(60)) {
    // The count goes into CL first, so CL must not address the operand.
    const MemOperand m = to_memory ? mem(size, kEcxBit) : MemOperand{};
    line(fmt::format("mov cl, {}", count()));
    dst = to_memory ? m.at(size) : dst_reg(size);
  } else {
    dst = to_memory ? mem(size).at(size) : dst_reg(size);
  }
  switch (form) {
    case 0: line(fmt::format("{} {}, 1", op, dst)); break;
    case 1: {
      // "byte 1" keeps NASM from choosing the shift-by-one encoding.
      const uint32_t c = count();
      line(fmt::format("{} {}, {}{}", op, dst, c == 1 ? "byte " : "", c));
      break;
    }
    default: line(fmt::format("{} {}, cl", op, dst)); break;
  }
}

void SequenceGenerator::gen_double_shift() {
  const char* op = chance(50) ? "shld" : "shrd";
  const unsigned size = wide_size();
  // The result of a 16-bit SHLD/SHRD by more than 16 is undefined (Intel SDM), so 16-bit
  // counts stay at or below 16 once masked to 5 bits.
  auto count = [&]() -> uint32_t {
    if (size == 2) return below(17) + (chance(25) ? 32 : 0);
    const uint32_t edges[] = {0, 1, 31, 32, 33, 255};
    return chance(40) ? edges[below(std::size(edges))] : below(32);
  };
  const bool by_cl = chance(50);
  const bool set_cl = by_cl && (size == 2 || chance(60));
  const bool to_memory = chance(35);
  const MemOperand m = to_memory ? mem(size, set_cl ? kEcxBit : 0) : MemOperand{};
  if (set_cl) line(fmt::format("mov cl, {}", count()));
  const std::string dst = to_memory ? m.at(size) : dst_reg(size);
  const std::string src = src_reg(size);
  if (by_cl)
    line(fmt::format("{} {}, {}, cl", op, dst, src));
  else
    line(fmt::format("{} {}, {}, {}", op, dst, src, count()));
}

void SequenceGenerator::gen_multiply() {
  const char* op = chance(50) ? "mul" : "imul";
  const unsigned size = operand_size();
  if (chance(60)) {
    line(fmt::format("{} {}", op, src_reg(size)));
  } else {
    const MemOperand m = mem(size, 0, {}, false);
    line(fmt::format("{} {}", op, m.at(size)));
  }
}

// The dividend's high half (AH, DX or EDX) and the divisor are chosen so that the quotient
// fits whatever the low half holds. Unsigned: high < divisor. Signed: either the high half
// is the sign extension of the low half (CBW/CWD/CDQ) and the divisor is neither 0 nor -1,
// or 2 * (|high| + 1) < |divisor|.
void SequenceGenerator::gen_divide() {
  const bool is_signed = chance(50);
  const unsigned size = operand_size();
  const uint32_t m = mask_of(size);
  uint32_t divisor = 0, high = 0;
  bool extend = false;
  if (!is_signed) {
    do divisor = value(size);
    while (divisor == 0);
    high = static_cast<uint32_t>(next() % divisor);
  } else {
    extend = chance(40);
    int64_t d;
    if (extend) {
      do d = to_signed(value(size), size);
      while (d == 0 || d == -1);
    } else {
      do d = to_signed(value(size), size);
      while (d > -3 && d < 3);
      const int64_t limit = ((d < 0 ? -d : d) - 3) / 2;
      high = static_cast<uint32_t>(
          static_cast<int64_t>(next() % static_cast<uint64_t>(2 * limit + 1)) - limit);
    }
    divisor = static_cast<uint32_t>(d) & m;
  }
  std::string operand;
  if (chance(60)) {
    // Any register but the high half itself.
    do operand = dst_reg(size, size == 1 ? 0 : kEdxBit);
    while (operand == "ah");
    line(fmt::format("mov {}, {}", operand, imm(divisor)));
  } else {
    // The high half is set after the address registers: they must not overlap it.
    const MemOperand mo = mem(size, kEaxBit | kEdxBit);
    operand = mo.at(size);
    line(fmt::format("mov {}, {}", operand, imm(divisor)));
  }
  if (extend)
    line(size == 1 ? "cbw" : size == 2 ? "cwd" : "cdq");
  else
    line(fmt::format("mov {}, {}", size == 1 ? "ah" : reg(2, size), imm(high & m)));
  line(fmt::format("{} {}", is_signed ? "idiv" : "div", operand));
}

void SequenceGenerator::gen_imul() {
  const unsigned size = wide_size();
  const bool from_memory = chance(40);
  const MemOperand m = from_memory ? mem(size, 0, {}, false) : MemOperand{};
  const std::string src = from_memory ? m.at(size) : src_reg(size);
  const std::string dst = dst_reg(size);
  if (chance(50)) {
    line(fmt::format("imul {}, {}", dst, src));
  } else if (chance(50)) {
    line(fmt::format("imul {}, {}, {}", dst, src, between(-128, 127)));  // 6B: imm8
  } else {
    line(fmt::format("imul {}, {}, strict {} {}", dst, src, size_word(size), imm(value(size))));
  }
}

void SequenceGenerator::gen_lea() {
  const unsigned size = wide_size();
  const std::string d = dst_reg(size);
  line(fmt::format("lea {}, [{}]", d, lea_address()));
}

void SequenceGenerator::gen_exchange() {
  const bool xadd = chance(40);
  const char* op = xadd ? "xadd" : "xchg";
  const unsigned size = operand_size();
  switch (below(3)) {
    case 0: {
      const std::string a = dst_reg(size), b = dst_reg(size);
      line(fmt::format("{} {}, {}", op, a, b));
      break;
    }
    case 1: {
      const MemOperand m = mem(size);
      const std::string r = dst_reg(size);
      line(fmt::format("{} {}, {}", op, m.at(size), r));
      break;
    }
    default: {
      const MemOperand m = mem(size);
      const std::string r = dst_reg(size);
      if (xadd)
        line(fmt::format("xadd {}, {}", m.at(size), r));
      else
        line(fmt::format("xchg {}, {}", r, m.at(size)));
      break;
    }
  }
}

void SequenceGenerator::gen_cmpxchg() {
  const unsigned size = operand_size();
  const std::string acc = reg(0, size);
  const bool equal = chance(40);  // otherwise the accumulator rarely matches
  if (chance(50)) {
    const std::string d = dst_reg(size), s = src_reg(size);
    if (equal) line(fmt::format("mov {}, {}", acc, d));
    line(fmt::format("cmpxchg {}, {}", d, s));
  } else {
    const MemOperand m = mem(size, kEaxBit);
    if (equal) line(fmt::format("mov {}, {}", acc, m.at(size)));
    const std::string s = src_reg(size);
    line(fmt::format("cmpxchg {}, {}", m.at(size), s));
  }
}

void SequenceGenerator::gen_cmpxchg8b() {
  const MemOperand m = mem(8);
  if (chance(40)) {
    // Make EDX:EAX match (the address registers may be EAX or EDX: the stores use their
    // current values, which are what CMPXCHG8B compares).
    line(fmt::format("mov {}, eax", m.at(4)));
    line(fmt::format("mov {}, edx", m.at(4, 4)));
  }
  line(fmt::format("cmpxchg8b {}", m.at(8)));
}

void SequenceGenerator::gen_bswap() { line(fmt::format("bswap {}", dst_reg(4))); }

void SequenceGenerator::gen_extend() {
  static constexpr const char* kOps[] = {"cbw", "cwde", "cwd", "cdq"};
  line(kOps[below(4)]);
}

void SequenceGenerator::gen_setcc() {
  const char* cond = kConds[below(16)];
  if (chance(60)) {
    line(fmt::format("set{} {}", cond, dst_reg(1)));
  } else {
    const MemOperand m = mem(1);
    line(fmt::format("set{} {}", cond, m.at(1)));
  }
}

void SequenceGenerator::gen_bit_test() {
  static constexpr const char* kOps[] = {"bt", "bts", "btr", "btc"};
  const char* op = kOps[below(4)];
  const bool writes = op[2] != '\0';
  const unsigned size = wide_size();
  switch (below(4)) {
    case 0: {
      const std::string d = writes ? dst_reg(size) : src_reg(size), s = src_reg(size);
      line(fmt::format("{} {}, {}", op, d, s));
      break;
    }
    case 1: {
      const std::string d = writes ? dst_reg(size) : src_reg(size);
      line(fmt::format("{} {}, {}", op, d, below(256)));
      break;
    }
    case 2: {
      const MemOperand m = mem(size, 0, {}, writes);
      line(fmt::format("{} {}, {}", op, m.at(size), below(256)));
      break;
    }
    default: {
      // A register bit offset reaches outside the operand (signed, in operand-size units):
      // bound it to +-255 bits, within the 32-byte margin kept around the operand.
      const uint8_t offset = writable_gpr();
      const MemOperand m = mem(size, bit(offset), {32, 32}, writes);
      if (offset < 4 && chance(50))
        line(fmt::format("movsx {}, {}", kReg32[offset], kReg8[offset]));
      else
        line(fmt::format("mov {}, {}", kReg32[offset], between(-255, 255)));
      line(fmt::format("{} {}, {}", op, m.at(size), reg(offset, size)));
      break;
    }
  }
}

// A zero source leaves the destination architecturally undefined; the Pentium and Unicorn
// both leave it unchanged (checked by the comparison), so zero sources are generated on
// purpose.
void SequenceGenerator::gen_bit_scan() {
  const char* op = chance(50) ? "bsf" : "bsr";
  const unsigned size = wide_size();
  const bool zero = chance(25);
  if (chance(60)) {
    const std::string s = dst_reg(size);
    if (zero) line(fmt::format("mov {}, 0", s));
    const std::string d = dst_reg(size);
    line(fmt::format("{} {}, {}", op, d, s));
  } else {
    const MemOperand m = mem(size, 0, {}, false);
    if (zero) line(fmt::format("mov {}, 0", m.at(size)));
    const std::string d = dst_reg(size);
    line(fmt::format("{} {}, {}", op, d, m.at(size)));
  }
}

void SequenceGenerator::gen_push_pop() {
  const unsigned size = chance(25) ? 2 : 4;
  const int bytes = static_cast<int>(size);
  const bool push = can_push(bytes) && (!can_pop(bytes) || chance(55));
  if (!push && !can_pop(bytes)) return gen_nop();
  if (push) {
    depth_ += bytes;
    switch (below(4)) {
      case 0: line(fmt::format("push {}", src_reg(size))); break;
      case 1: {
        // 6A (sign-extended byte) or 68, with the operand size saying 2 or 4 bytes.
        const uint32_t v = chance(50) ? static_cast<uint32_t>(between(-128, 127)) : value(size);
        line(fmt::format("push {} {}", size_word(size), imm(v & mask_of(size))));
        break;
      }
      case 2: {
        const MemOperand m = mem(size, 0, {}, false);
        line(fmt::format("push {}", m.at(size)));
        break;
      }
      default:
        if (size == 4) {
          // PUSH ESP pushes the value before the push; POP ESP loads the popped value.
          line("push esp");
          if (chance(50)) {
            line("pop esp");
            depth_ -= bytes;
          }
        } else {
          line(fmt::format("push {}", src_reg(size)));
        }
        break;
    }
  } else {
    depth_ -= bytes;
    if (chance(65)) {
      line(fmt::format("pop {}", dst_reg(size)));
    } else {
      // With an ESP-based address, POP computes it with the incremented ESP.
      const MemOperand m = mem(size);
      line(fmt::format("pop {}", m.at(size)));
    }
  }
}

void SequenceGenerator::gen_push_pop_all() {
  const int bytes = chance(25) ? 16 : 32;
  const char* suffix_text = bytes == 16 ? "w" : "d";
  const bool push = can_push(bytes) && (!can_pop(bytes) || chance(50));
  if (!push && !can_pop(bytes)) return gen_nop();
  depth_ += push ? bytes : -bytes;
  line(fmt::format("{}{}", push ? "pusha" : "popa", suffix_text));
}

// POPF(D) only ever pops a value chosen here: TF clear (a trap would end Unicorn's step),
// IF set, and the flags user code can write random.
void SequenceGenerator::gen_flags_stack() {
  const unsigned size = chance(25) ? 2 : 4;
  const char* s = size == 2 ? "w" : "d";
  const uint32_t user = static_cast<uint32_t>(next()) & eflags::kUserWritable;
  if (!can_push(8)) return gen_nop();
  switch (below(3)) {
    case 0:
      line(fmt::format("pushf{}", s));
      depth_ += static_cast<int>(size);
      break;
    case 1:
      line(fmt::format("push {} {}", size_word(size),
                       imm((user | eflags::kReserved1 | eflags::IF) & mask_of(size))));
      line(fmt::format("popf{}", s));
      break;
    default:
      line(fmt::format("pushf{}", s));
      line(fmt::format("xor {} [esp], {}", size_word(size), imm(user & mask_of(size))));
      line(fmt::format("popf{}", s));
      break;
  }
}

// CALL (direct, through a register or through memory) of a subroutine placed after the
// sequence's end label, which returns with RET or RET n, after up to three pushed arguments.
void SequenceGenerator::gen_call() {
  const int args = static_cast<int>(below(3));
  if (!can_push(4 * args + 4)) return gen_nop();
  for (int i = 0; i < args; ++i) line(fmt::format("push {}", src_reg(4)));
  depth_ += 4 * args;
  const std::string target = new_label("sub");
  switch (below(5)) {
    case 0: {
      const std::string r = dst_reg(4);
      line(fmt::format("mov {}, {}", r, target));
      line(fmt::format("call {}", r));
      break;
    }
    case 1: {
      const MemOperand m = mem(4);
      line(fmt::format("mov {}, {}", m.at(4), target));
      line(fmt::format("call {}", m.at(4)));
      break;
    }
    default: line(fmt::format("call {}", target)); break;
  }

  std::string* saved = out_;
  out_ = &subroutines_;
  in_subroutine_ = true;
  subroutines_ += target + ":\n";
  const int body = static_cast<int>(below(4));
  for (int i = 0; i < body; ++i) instruction();
  int pop = 0;
  if (chance(50)) {
    pop = chance(70) ? 4 * args : 2 * static_cast<int>(below(5));
    if (!can_pop(pop)) pop = 0;
  }
  if (pop == 0 && chance(70))
    line("ret");
  else
    line(fmt::format("ret {}", pop));
  depth_ -= pop;
  in_subroutine_ = false;
  out_ = saved;
}

void SequenceGenerator::gen_leave() {
  const int locals = 4 * static_cast<int>(below(9));
  if (!can_push(4 + locals + 4)) return gen_nop();
  line("push ebp");
  line("mov ebp, esp");
  if (locals) {
    line(fmt::format("sub esp, {}", locals));
    line(fmt::format("mov dword [ebp-4], {}", imm(value(4))));
  }
  // The 16-bit form pops BP only: ESP ends 2 bytes lower than before the PUSH EBP.
  if (chance(25)) {
    line("o16 leave");
    depth_ += 2;
  } else {
    line("leave");
  }
}

void SequenceGenerator::gen_branch() {
  const std::string target = new_label("l");
  const uint32_t kind = below(100);
  int countdown;
  if (kind < 15) {
    countdown = between(0, 4);
    const char* distance = countdown <= 2 && chance(40) ? "short " : chance(40) ? "near " : "";
    line(fmt::format("jmp {}{}", distance, target));
  } else if (kind < 70) {
    countdown = between(0, 4);
    const char* distance = countdown <= 2 && chance(40) ? "short " : chance(40) ? "near " : "";
    line(fmt::format("j{} {}{}", kConds[below(16)], distance, target));
  } else {
    // LOOP/LOOPcc/JECXZ have only a rel8 form: keep the target close.
    countdown = between(0, 2);
    static constexpr const char* kOps[] = {"loop", "loope", "loopne", "jecxz"};
    const char* op = kOps[below(4)];
    if (chance(30)) line(fmt::format("mov ecx, {}", below(3)));
    line(fmt::format("{} {}", op, target));
  }
  pending_.push_back({target, countdown + 1});
}

void SequenceGenerator::gen_indirect_jump() {
  const std::string target = new_label("l");
  if (chance(50)) {
    const std::string r = dst_reg(4);
    line(fmt::format("mov {}, {}", r, target));
    line(fmt::format("jmp {}", r));
  } else {
    const MemOperand m = mem(4);
    line(fmt::format("mov {}, {}", m.at(4), target));
    line(fmt::format("jmp {}", m.at(4)));
  }
  pending_.push_back({target, between(0, 3) + 1});
}

void SequenceGenerator::gen_string() {
  static constexpr const char* kOps[] = {"movs", "stos", "lods", "scas", "cmps"};
  const uint32_t which = below(5);
  const char* op = kOps[which];
  const unsigned size = operand_size();
  const bool uses_esi = which == 0 || which == 2 || which == 4;
  const bool uses_edi = which != 2;
  const bool compares = which >= 3;
  // Up to 16 iterations of 4 bytes either way (DF is whatever the flags say).
  constexpr int32_t kReach = 16 * 4 + 8;
  if (uses_esi)
    line(fmt::format("mov esi, {}", hex(kDiffDataBase + between(kReach, kDiffDataSize - kReach))));
  if (uses_edi)
    line(fmt::format("mov edi, {}", hex(kDiffDataBase + between(kReach, kDiffDataSize - kReach))));
  std::string rep;
  if (chance(60)) {
    // MOVS/STOS/LODS repeat on ECX alone whichever of F2/F3 they carry.
    static constexpr const char* kCompareReps[] = {"rep ", "repe ", "repne "};
    rep = compares ? kCompareReps[below(3)] : chance(80) ? "rep " : "repne ";
    line(fmt::format("mov ecx, {}", below(17)));
  }
  std::string segment;
  if (uses_esi && chance(15)) {
    static constexpr const char* kSegments[] = {"ds ", "es ", "ss ", "cs "};
    segment = kSegments[below(4)];  // overrides the source (DS:ESI) only
  }
  line(fmt::format("{}{}{}{}", rep, segment, op, suffix(size)));
}

void SequenceGenerator::gen_flag_op() {
  static constexpr const char* kOps[] = {"clc", "stc", "cmc", "cld", "std", "lahf", "sahf"};
  line(kOps[below(7)]);
}

void SequenceGenerator::gen_xlat() {
  line(fmt::format("mov ebx, {}", hex(kDiffDataBase + below(kDiffDataSize - 256))));
  static constexpr const char* kSegments[] = {"", "", "", "es ", "cs ", "ss "};
  line(fmt::format("{}xlatb", kSegments[below(6)]));
}

void SequenceGenerator::gen_nop() { line("nop"); }

void SequenceGenerator::gen_esp_arith() {
  const int k = chance(20) ? 2 : 4 * between(1, 8);
  const bool grow = can_push(k) && (!can_pop(k) || chance(50));
  if (!grow && !can_pop(k)) return gen_nop();
  depth_ += grow ? k : -k;
  if (chance(50))
    line(fmt::format("{} esp, {}", grow ? "sub" : "add", k));
  else
    line(fmt::format("lea esp, [esp{}]", displacement(grow ? -k : k)));
}

// ---- sequences ----

namespace {

struct Choice {
  void (SequenceGenerator::*gen)();
  int weight;
  bool simple;  // allowed in a subroutine body
};

}  // namespace

void SequenceGenerator::instruction() {
  // Weights favour the flag-heavy families (ALU, shifts) whose corner cases are many.
  static constexpr Choice kChoices[] = {
      {&SequenceGenerator::gen_mov, 8, true},
      {&SequenceGenerator::gen_movx, 3, true},
      {&SequenceGenerator::gen_alu, 14, true},
      {&SequenceGenerator::gen_test, 3, true},
      {&SequenceGenerator::gen_unary, 5, true},
      {&SequenceGenerator::gen_shift, 12, true},
      {&SequenceGenerator::gen_double_shift, 4, true},
      {&SequenceGenerator::gen_multiply, 3, true},
      {&SequenceGenerator::gen_divide, 3, true},
      {&SequenceGenerator::gen_imul, 3, true},
      {&SequenceGenerator::gen_lea, 2, true},
      {&SequenceGenerator::gen_exchange, 4, true},
      {&SequenceGenerator::gen_cmpxchg, 3, true},
      {&SequenceGenerator::gen_cmpxchg8b, 1, true},
      {&SequenceGenerator::gen_bswap, 1, true},
      {&SequenceGenerator::gen_extend, 2, true},
      {&SequenceGenerator::gen_setcc, 4, true},
      {&SequenceGenerator::gen_bit_test, 5, true},
      {&SequenceGenerator::gen_bit_scan, 3, true},
      {&SequenceGenerator::gen_push_pop, 5, false},
      {&SequenceGenerator::gen_push_pop_all, 1, false},
      {&SequenceGenerator::gen_flags_stack, 2, false},
      {&SequenceGenerator::gen_call, 2, false},
      {&SequenceGenerator::gen_leave, 1, false},
      {&SequenceGenerator::gen_branch, 7, false},
      {&SequenceGenerator::gen_indirect_jump, 1, false},
      {&SequenceGenerator::gen_string, 5, true},
      {&SequenceGenerator::gen_flag_op, 4, true},
      {&SequenceGenerator::gen_xlat, 1, true},
      {&SequenceGenerator::gen_nop, 1, true},
      {&SequenceGenerator::gen_esp_arith, 1, false},
  };
  int total = 0;
  for (const Choice& c : kChoices)
    if (!in_subroutine_ || c.simple) total += c.weight;
  int r = static_cast<int>(below(static_cast<uint32_t>(total)));
  for (const Choice& c : kChoices) {
    if (in_subroutine_ && !c.simple) continue;
    if (r < c.weight) return (this->*c.gen)();
    r -= c.weight;
  }
}

void SequenceGenerator::sequence(GeneratedRun& run, int index, int length) {
  GeneratedSequence s;
  s.index = index;
  prefix_ = fmt::format("seq{}", index);
  s.start_label = prefix_;
  s.end_label = prefix_ + "_end";
  s.length = length;
  for (auto& r : s.initial.gpr) r = value(4);
  // ESP near the middle of the stack, now and then misaligned.
  s.initial.reg(Gpr::Esp) = kDiffStackStart - 4 * below(8) - (chance(10) ? between(1, 3) : 0);
  s.initial.eflags =
      eflags::kReserved1 | eflags::IF | (static_cast<uint32_t>(next()) & eflags::kUserWritable);
  s.memory_seed = next();

  body_.clear();
  subroutines_.clear();
  pending_.clear();
  label_count_ = 0;
  depth_ = 0;
  out_ = &body_;
  body_ += s.start_label + ":\n";
  for (int i = 0; i < length; ++i) {
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (it->countdown <= 0) {
        body_ += it->name + ":\n";
        it = pending_.erase(it);
      } else {
        ++it;
      }
    }
    instruction();
    for (auto& p : pending_) --p.countdown;
  }
  for (const auto& p : pending_) body_ += p.name + ":\n";
  body_ += s.end_label + ":\n";
  // The run stops at the end label, so a subroutine must not start there. Never executed.
  if (!subroutines_.empty()) body_ += "    int3\n";

  s.first_line = line_count_ + 1;
  const std::string text = body_ + subroutines_;
  line_count_ += static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  s.last_line = line_count_;
  run.source += text;
  run.sequences.push_back(std::move(s));
}

GeneratedRun SequenceGenerator::generate(int count, int max_length) {
  GeneratedRun run;
  run.seed = seed_;
  run.source = fmt::format("; {} random sequences from seed 0x{:x}\n", count, seed_);
  line_count_ = 1;
  run.sequences.reserve(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    // Half the sequences at full length, the rest spread over shorter ones.
    const int length = chance(50) ? max_length : 1 + static_cast<int>(below(max_length));
    sequence(run, i, length);
  }
  return run;
}

}  // namespace p5::test
