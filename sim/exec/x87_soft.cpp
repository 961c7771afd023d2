#include "exec/x87_soft.h"

#include <bit>

namespace p5::x87soft {
namespace {

using u128 = unsigned __int128;
using x87::PE;

constexpr int kBias = x87::kExponentBias, kMaxExponent = 0x7FFE;
enum class Rounding : unsigned { Nearest = 0, Down = 1, Up = 2, Chop = 3 };
Rounding rounding_of(uint16_t control) { return static_cast<Rounding>(control >> 10 & 3); }
// The significand bits of precision control 00, 10 and 11; 0 for the reserved 01.
unsigned precision_of(uint16_t control) {
  constexpr unsigned kBits[4] = {24, 0, 53, 64};
  return kBits[control >> 8 & 3];
}

bool is_zero(const F80& v) { return x87::tag_of(v) == x87::Tag::Zero; }
bool is_normal(const F80& v) { return x87::tag_of(v) == x87::Tag::Valid; }
uint16_t sign_bit(bool negative) { return negative ? 0x8000 : 0; }

struct Rounded {
  uint64_t significand;  // integer bit 63 set; the bits below the precision zero
  int exponent;          // biased, one more when the rounding carried out
  bool inexact, up;
};
// Rounds `sig` (bit 127 set; every bit below it counts) to `bits` significant bits, in
// 64-bit words: the high word keeps the result, and the bits below the cut are gathered
// left-aligned in one word, those of the low word folded into its bit 0 (only whether
// they are zero matters once the cut is above them).
Rounded round(bool negative, int exponent, u128 sig, unsigned bits, Rounding rc) {
  const uint64_t high = static_cast<uint64_t>(sig >> 64), low = static_cast<uint64_t>(sig);
  const unsigned drop = 64 - bits;  // 40, 11 or 0 bits of the high word below the cut
  uint64_t kept = high >> drop;
  const uint64_t rest = drop == 0 ? low : high << (64 - drop) | (low != 0);
  constexpr uint64_t kHalf = uint64_t{1} << 63;
  bool up = false;
  switch (rc) {
    case Rounding::Nearest: up = rest > kHalf || (rest == kHalf && (kept & 1)); break;
    case Rounding::Down: up = rest != 0 && negative; break;
    case Rounding::Up: up = rest != 0 && !negative; break;
    case Rounding::Chop: break;
  }
  if (up) {
    ++kept;
    // 1.11...1 rounded up to 10.0...0: for 64 bits the word wrapped to zero.
    if (drop == 0 ? kept == 0 : (kept >> bits) != 0) {
      kept = drop == 0 ? kHalf : kept >> 1;
      ++exponent;
    }
  }
  return {kept << drop, exponent, rest != 0, up};
}

// The register result of an exact value: `sig` with bit 127 set, `exponent` biased.
std::optional<Result> register_result(bool negative, int exponent, u128 sig, uint16_t control) {
  const unsigned bits = precision_of(control);
  if (bits == 0 || exponent < 1) return std::nullopt;  // reserved precision; tiny
  const Rounded r = round(negative, exponent, sig, bits, rounding_of(control));
  if (r.exponent > kMaxExponent) return std::nullopt;  // overflow
  return Result{{r.significand, static_cast<uint16_t>(sign_bit(negative) | r.exponent)},
                r.inexact ? PE : uint16_t{0},
                r.up};
}
std::optional<Result> rounded_copy(const F80& v, uint16_t control) {
  return register_result(v.negative(), v.exponent(), u128{v.significand} << 64, control);
}

int leading_zeros(u128 v) {
  const uint64_t high = static_cast<uint64_t>(v >> 64);
  return high ? std::countl_zero(high) : 64 + std::countl_zero(static_cast<uint64_t>(v));
}

// a + b, b's sign flipped by `negate_b`.
std::optional<Result> sum(const F80& a, const F80& b, bool negate_b, uint16_t control) {
  const bool a_zero = is_zero(a), b_zero = is_zero(b);
  if ((!a_zero && !is_normal(a)) || (!b_zero && !is_normal(b)) || (a_zero && b_zero))
    return std::nullopt;
  const bool b_negative = b.negative() != negate_b;
  if (b_zero) return rounded_copy(a, control);
  if (a_zero)
    return rounded_copy({b.significand, static_cast<uint16_t>(sign_bit(b_negative) | b.exponent())},
                        control);
  // x is the operand of the larger magnitude, y the other.
  struct Operand {
    uint64_t significand;
    int exponent;
    bool negative;
  };
  Operand x{a.significand, a.exponent(), a.negative()}, y{b.significand, b.exponent(), b_negative};
  if (y.exponent > x.exponent || (y.exponent == x.exponent && y.significand > x.significand))
    std::swap(x, y);
  // Both at bits 125-62, y shifted right by the exponents' difference; the bits that fall
  // off set y's bit 0 (a sticky bit). x's low bits are zero and the rounding points are
  // far above bit 0, so the computed value, odd then, rounds as the exact one does.
  const unsigned d = static_cast<unsigned>(x.exponent - y.exponent);
  const u128 big = u128{x.significand} << 62;
  u128 small = u128{y.significand} << 62;
  if (d >= 128) {
    small = 1;
  } else {
    const bool lost = (small & ((u128{1} << d) - 1)) != 0;
    small = small >> d | static_cast<u128>(lost);
  }
  const u128 r = x.negative == y.negative ? big + small : big - small;
  if (r == 0)  // exact cancellation: +0, or -0 when rounding down
    return Result{{0, sign_bit(rounding_of(control) == Rounding::Down)}, 0, false};
  const int msb = 127 - leading_zeros(r);
  return register_result(x.negative, x.exponent + msb - 125, r << (127 - msb), control);
}

}  // namespace

std::optional<Result> add(const F80& a, const F80& b, uint16_t control) {
  return sum(a, b, false, control);
}
std::optional<Result> subtract(const F80& a, const F80& b, uint16_t control) {
  return sum(a, b, true, control);
}

std::optional<Result> multiply(const F80& a, const F80& b, uint16_t control) {
  const bool negative = a.negative() != b.negative();
  if (is_normal(a) && is_normal(b)) {
    u128 p = u128{a.significand} * b.significand;  // bit 127 or 126 the highest
    int exponent = a.exponent() + b.exponent() - kBias;
    if ((p >> 127) != 0)
      ++exponent;
    else
      p <<= 1;
    return register_result(negative, exponent, p, control);
  }
  const bool zeros = (is_zero(a) || is_normal(a)) && (is_zero(b) || is_normal(b));
  if (zeros && precision_of(control) != 0) return Result{{0, sign_bit(negative)}, 0, false};
  return std::nullopt;
}

std::optional<Stored> store(const F80& v, unsigned bytes, uint16_t control) {
  const unsigned fraction_bits = bytes == 4 ? 23 : 52;
  const int bias = bytes == 4 ? 127 : 1023, max_exponent = 2 * bias;
  const unsigned sign_shift = bytes * 8 - 1;
  if (is_zero(v)) return Stored{uint64_t{v.negative()} << sign_shift, 0, false};
  if (!is_normal(v)) return std::nullopt;
  const int exponent = v.exponent() - kBias + bias;
  if (exponent < 1) return std::nullopt;  // a denormal or zero in the format
  const Rounded r = round(v.negative(), exponent, u128{v.significand} << 64, fraction_bits + 1,
                          rounding_of(control));
  if (r.exponent > max_exponent) return std::nullopt;  // overflow
  const uint64_t fraction = (r.significand << 1) >> (64 - fraction_bits);
  return Stored{uint64_t{v.negative()} << sign_shift |
                    static_cast<uint64_t>(r.exponent) << fraction_bits | fraction,
                r.inexact ? PE : uint16_t{0}, r.up};
}

}  // namespace p5::x87soft
