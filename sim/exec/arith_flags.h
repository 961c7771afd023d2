#pragma once
#include <array>
#include <cstdint>

#include "core/flags.h"
#include "decode/insn.h"

namespace p5 {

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

// Result and EFLAGS of the adder, the way ADD/ADC/SUB/SBB/CMP/NEG/INC/DEC define them.
struct ArithResult {
  uint32_t value;
  uint32_t flags;
};

// Without branches: with a and b masked to n bits, the carry (or borrow) is bit n of the
// 64-bit sum (or difference), OF is bit n-1 of the sign test, AF is bit 4 of a^b^r.
inline ArithResult add_with_flags(uint32_t a, uint32_t b, uint32_t carry, unsigned size) {
  static_assert(eflags::CF == 1 && eflags::AF == 0x10);
  const unsigned n = 8 * size;
  const uint32_t m = size_mask(size);
  a &= m;
  b &= m;
  const uint64_t wide = static_cast<uint64_t>(a) + b + carry;
  const uint32_t r = static_cast<uint32_t>(wide) & m;
  const uint32_t cf = static_cast<uint32_t>(wide >> n) & eflags::CF;
  const uint32_t of = (((a ^ r) & (b ^ r)) >> (n - 1)) * eflags::OF;
  return {r, zsp_flags(r, size) | cf | of | ((a ^ b ^ r) & eflags::AF)};
}

inline ArithResult sub_with_flags(uint32_t a, uint32_t b, uint32_t borrow, unsigned size) {
  const unsigned n = 8 * size;
  const uint32_t m = size_mask(size);
  a &= m;
  b &= m;
  const uint64_t wide = static_cast<uint64_t>(a) - b - borrow;
  const uint32_t r = static_cast<uint32_t>(wide) & m;
  const uint32_t cf = static_cast<uint32_t>(wide >> n) & eflags::CF;
  const uint32_t of = (((a ^ b) & (a ^ r)) >> (n - 1)) * eflags::OF;
  return {r, zsp_flags(r, size) | cf | of | ((a ^ b ^ r) & eflags::AF)};
}

// AND/OR/XOR/TEST: CF and OF cleared; AF is undefined and p5sim clears it.
inline uint32_t logic_flags(uint32_t r, unsigned size) { return zsp_flags(r, size); }

inline bool cond_holds(Cond c, uint32_t f) {
  using namespace eflags;
  const bool cf = f & CF, zf = f & ZF, sf = f & SF, of = f & OF, pf = f & PF;
  switch (c) {
    case Cond::O: return of;
    case Cond::NO: return !of;
    case Cond::B: return cf;
    case Cond::AE: return !cf;
    case Cond::E: return zf;
    case Cond::NE: return !zf;
    case Cond::BE: return cf || zf;
    case Cond::A: return !cf && !zf;
    case Cond::S: return sf;
    case Cond::NS: return !sf;
    case Cond::P: return pf;
    case Cond::NP: return !pf;
    case Cond::L: return sf != of;
    case Cond::GE: return sf == of;
    case Cond::LE: return zf || sf != of;
    case Cond::G: return !zf && sf == of;
    case Cond::None: return true;
  }
  return true;
}

}  // namespace p5
