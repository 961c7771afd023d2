#pragma once
#include "exec/context.h"

namespace p5 {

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
