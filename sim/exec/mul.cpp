// MUL/IMUL (one, two and three operands) and DIV/IDIV. Multiplies set CF=OF when the
// result does not fit the low half; SF/ZF/AF/PF are undefined (p5sim sets them from the
// low half). Divides leave all flags unchanged (they are undefined) and raise #DE on a
// zero divisor or a quotient that does not fit.
#include "exec/arith_flags.h"
#include "exec/context.h"
#include "exec/handlers.h"
#include "exec/operand_access.h"

namespace p5 {
namespace {

using namespace eflags;

// The implicit double-width operand: AX for bytes, DX:AX for words, EDX:EAX for dwords.
uint64_t read_wide(const CpuState& cpu, unsigned size) {
  if (size == 1) return cpu.reg(Gpr::Eax) & 0xFFFF;
  if (size == 2) return ((cpu.reg(Gpr::Edx) & 0xFFFF) << 16) | (cpu.reg(Gpr::Eax) & 0xFFFF);
  return (static_cast<uint64_t>(cpu.reg(Gpr::Edx)) << 32) | cpu.reg(Gpr::Eax);
}

void write_halves(Context& c, uint32_t low, uint32_t high, unsigned size) {
  if (size == 1) {
    c.set_reg({0, Lane::Word}, (low & 0xFF) | ((high & 0xFF) << 8));
  } else {
    const Lane l = size == 2 ? Lane::Word : Lane::Dword;
    c.set_reg({0, l}, low);
    c.set_reg({2, l}, high);
  }
}

void set_multiply_flags(Context& c, uint32_t low, bool overflow) {
  c.set_flags(kArith, (overflow ? CF | OF : 0) | zsp_flags(low, c.in.op_size));
}

template <bool kSigned>
void widening_multiply(Context& c) {
  const unsigned size = c.in.op_size, n = 8 * size;
  const uint32_t src = c.read(0), acc = c.cpu.get({0, size == 1   ? Lane::Low8
                                                      : size == 2 ? Lane::Word
                                                                  : Lane::Dword});
  if (!c.ok()) return;
  uint64_t product;
  bool overflow;
  if (kSigned) {
    const int64_t p = static_cast<int64_t>(sign_extend(acc, size)) * sign_extend(src, size);
    product = static_cast<uint64_t>(p);
    overflow = p != sign_extend(static_cast<uint32_t>(p) & size_mask(size), size);
  } else {
    product = static_cast<uint64_t>(acc) * src;
    overflow = (product >> n) != 0;
  }
  const uint32_t low = static_cast<uint32_t>(product) & size_mask(size);
  write_halves(c, low, static_cast<uint32_t>(product >> n) & size_mask(size), size);
  set_multiply_flags(c, low, overflow);
}

void truncating_multiply(Context& c, uint32_t a, uint32_t b) {
  const unsigned size = c.in.op_size;
  const int64_t p = static_cast<int64_t>(sign_extend(a, size)) * sign_extend(b, size);
  const uint32_t low = static_cast<uint32_t>(p) & size_mask(size);
  if (!c.ok()) return;
  c.write(0, low);
  set_multiply_flags(c, low, p != sign_extend(low, size));
}

template <bool kSigned>
void divide(Context& c) {
  const unsigned size = c.in.op_size, n = 8 * size;
  const uint32_t divisor = c.read(0);
  if (!c.ok()) return;
  const uint64_t dividend = read_wide(c.cpu, size);
  if (divisor == 0) {
    c.stop = StopReason::DivideError;
    return;
  }
  uint64_t q, r;
  if (kSigned) {
    const int64_t sd = n == 32 ? static_cast<int64_t>(dividend)
                               : static_cast<int64_t>(dividend << (64 - 2 * n)) >> (64 - 2 * n);
    const int64_t sv = sign_extend(divisor, size);
    if (sd == INT64_MIN && sv == -1) {
      c.stop = StopReason::DivideError;
      return;
    }
    const int64_t sq = sd / sv, sr = sd % sv;
    const int64_t lo = -(int64_t{1} << (n - 1)), hi = (int64_t{1} << (n - 1)) - 1;
    if (sq < lo || sq > hi) {
      c.stop = StopReason::DivideError;
      return;
    }
    q = static_cast<uint64_t>(sq);
    r = static_cast<uint64_t>(sr);
  } else {
    q = dividend / divisor;
    r = dividend % divisor;
    if (q > size_mask(size)) {
      c.stop = StopReason::DivideError;
      return;
    }
  }
  write_halves(c, static_cast<uint32_t>(q) & size_mask(size),
               static_cast<uint32_t>(r) & size_mask(size), size);
}

}  // namespace

void exec_Mul(Context& c) { widening_multiply<false>(c); }
void exec_Imul1(Context& c) { widening_multiply<true>(c); }
void exec_Imul2(Context& c) { truncating_multiply(c, c.read(0), c.read(1)); }
void exec_Imul3(Context& c) { truncating_multiply(c, c.read(1), c.read(2)); }
void exec_Div(Context& c) { divide<false>(c); }
void exec_Idiv(Context& c) { divide<true>(c); }

}  // namespace p5
