#pragma once
#include "exec/context.h"

namespace p5 {

// Result and EFLAGS of the adder, the way ADD/ADC/SUB/SBB/CMP/NEG/INC/DEC define them.
struct ArithResult {
  uint32_t value;
  uint32_t flags;
};

inline ArithResult add_with_flags(uint32_t a, uint32_t b, uint32_t carry, unsigned size) {
  const uint32_t m = size_mask(size);
  a &= m;
  b &= m;
  const uint64_t wide = static_cast<uint64_t>(a) + b + carry;
  const uint32_t r = static_cast<uint32_t>(wide) & m;
  uint32_t f = zsp_flags(r, size);
  if (wide > m) f |= eflags::CF;
  if ((a ^ r) & (b ^ r) & sign_bit(size)) f |= eflags::OF;
  if ((a ^ b ^ r) & 0x10) f |= eflags::AF;
  return {r, f};
}

inline ArithResult sub_with_flags(uint32_t a, uint32_t b, uint32_t borrow, unsigned size) {
  const uint32_t m = size_mask(size);
  a &= m;
  b &= m;
  const uint32_t r = (a - b - borrow) & m;
  uint32_t f = zsp_flags(r, size);
  if (static_cast<uint64_t>(a) < static_cast<uint64_t>(b) + borrow) f |= eflags::CF;
  if ((a ^ b) & (a ^ r) & sign_bit(size)) f |= eflags::OF;
  if ((a ^ b ^ r) & 0x10) f |= eflags::AF;
  return {r, f};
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
