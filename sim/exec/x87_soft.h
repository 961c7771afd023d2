#pragma once
#include <bit>
#include <cstdint>
#include <optional>

#include "exec/x87_state.h"

namespace p5::x87soft {

// FLD m32 and m64, FADD, FSUB and FMUL, and FST to m32 and m64, computed without the host's x87 for
// the operands that make up nearly all of a program's arithmetic: finite, normal values (or zeros)
// whose result is normal, at precision control 24, 53 or 64 bits. Exact: the result is the
// infinitely precise one rounded once, as the hardware rounds it, and the only flag such operands
// can raise is PE, with C1 telling a rounding up. Anything else (denormal, infinite, NaN or
// unnormal operands, a result that overflows or is tiny, the reserved precision control) is
// nullopt, and the host computes it (x87_host.h). tests/exec/x87_soft_test.cpp checks every case
// against the host's x87.

// An m32 (Bytes 4) or m64 (8) value as the x87 loads it: exact (the 80-bit format holds
// every value), denormals normalized with DE, a signaling NaN quieted with IE; `raised`
// gets the flags. Inline: every FLD and FADD m32 asks it.
template <unsigned Bytes>
F80 extended(uint64_t bits, uint16_t& raised) {
  static_assert(Bytes == 4 || Bytes == 8);
  constexpr unsigned kFractionBits = Bytes == 4 ? 23 : 52, kExponentBits = Bytes == 4 ? 8 : 11;
  constexpr unsigned kAllOnes = (1u << kExponentBits) - 1, kFormatBias = kAllOnes >> 1;
  constexpr unsigned kShift = 63 - kFractionBits;  // the fraction below the integer bit
  constexpr int kBias = x87::kExponentBias;
  const uint64_t fraction = bits & ((uint64_t{1} << kFractionBits) - 1);
  const unsigned exponent = static_cast<unsigned>(bits >> kFractionBits) & kAllOnes;
  const uint16_t sign = static_cast<uint16_t>((bits >> (kFractionBits + kExponentBits) & 1) << 15);
  if (exponent - 1 < kAllOnes - 1) [[likely]]  // normal
    return {uint64_t{1} << 63 | fraction << kShift,
            static_cast<uint16_t>(sign | (exponent - kFormatBias + kBias))};
  if (exponent == 0) {
    if (fraction == 0) return {0, sign};
    raised |= x87::DE;
    const int top = std::countl_zero(fraction);  // the normalizing shift
    return {fraction << top,
            static_cast<uint16_t>(sign | (kBias + 63 + 1 - kFormatBias - kFractionBits - top))};
  }
  const bool signaling = fraction != 0 && !(fraction >> (kFractionBits - 1) & 1);
  if (signaling) raised |= x87::IE;
  return {uint64_t{1} << 63 | fraction << kShift | (signaling ? uint64_t{1} << 62 : 0),
          static_cast<uint16_t>(sign | 0x7FFF)};
}

struct Result {
  F80 value;
  uint16_t raised = 0;      // PE or none
  bool rounded_up = false;  // C1: the significand was rounded away from zero
};
// The control word's precision and rounding control apply.
std::optional<Result> add(const F80& a, const F80& b, uint16_t control);
std::optional<Result> subtract(const F80& a, const F80& b, uint16_t control);  // a - b
std::optional<Result> multiply(const F80& a, const F80& b, uint16_t control);

struct Stored {
  uint64_t bits;  // the m32 or m64 value
  uint16_t raised = 0;
  bool rounded_up = false;
};
// FST m32 (bytes 4) or m64 (8): rounded to the format's precision by the rounding control.
std::optional<Stored> store(const F80& v, unsigned bytes, uint16_t control);

}  // namespace p5::x87soft
