// Shifts and rotates, SHLD/SHRD. Counts are masked to 5 bits; a zero count changes
// nothing, flags included. OF is defined only for 1-bit counts, CF only for counts up to
// the operand width: the step reports the rest as undefined.
#include "exec/arith_flags.h"
#include "exec/context.h"
#include "exec/handlers.h"
#include "exec/operand_access.h"

namespace p5 {
namespace {

using namespace eflags;

struct Shifted {
  uint32_t value;
  bool cf;
  bool of;
};

void finish(Context& c, unsigned count, const Shifted& s, bool sets_zsp) {
  const unsigned size = c.in.op_size;
  c.write(0, s.value);
  uint32_t mask = CF | OF, f = (s.cf ? CF : 0) | (s.of ? OF : 0);
  if (sets_zsp) {
    mask |= ZF | SF | PF | AF;
    f |= zsp_flags(s.value, size);
  }
  c.set_flags(mask, f);
  if (count != 1) c.fx.undefined_flags |= FlagSet(OF);
  if (count > 8 * size) c.fx.undefined_flags |= FlagSet(CF);
}

bool msb(uint32_t v, unsigned size) { return (v & sign_bit(size)) != 0; }

enum class Kind { Shl, Shr, Sar };

template <Kind kKind>
void shift(Context& c) {
  const unsigned size = c.in.op_size, n = 8 * size;
  const uint32_t a = c.read(0), count = c.read(1) & 31;
  if (count == 0 || !c.ok()) return;
  Shifted s{};
  switch (kKind) {
    case Kind::Shl:
      s.value = (a << count) & size_mask(size);
      s.cf = count <= n && ((a >> (n - count)) & 1);
      s.of = msb(s.value, size) != s.cf;
      break;
    case Kind::Shr:
      s.value = a >> count;
      s.cf = count <= n && ((a >> (count - 1)) & 1);
      s.of = msb(a, size);
      break;
    case Kind::Sar: {
      const int32_t sa = sign_extend(a, size);
      s.value = static_cast<uint32_t>(sa >> count) & size_mask(size);
      s.cf = (sa >> (count - 1)) & 1;
      s.of = false;
      break;
    }
  }
  finish(c, count, s, true);
}

template <bool kLeft>
void rotate(Context& c) {
  const unsigned size = c.in.op_size, n = 8 * size;
  const uint32_t a = c.read(0), count = c.read(1) & 31;
  if (count == 0 || !c.ok()) return;
  const unsigned k = count % n;
  const uint32_t m = size_mask(size);
  Shifted s{};
  if (kLeft) {
    s.value = k ? ((a << k) | (a >> (n - k))) & m : a;
    s.cf = s.value & 1;
    s.of = msb(s.value, size) != s.cf;
  } else {
    s.value = k ? ((a >> k) | (a << (n - k))) & m : a;
    s.cf = msb(s.value, size);
    s.of = msb(s.value, size) != (((s.value >> (n - 2)) & 1) != 0);
  }
  finish(c, count, s, false);
}

// RCL/RCR rotate through CF: a rotation by width+1 is the identity.
template <bool kLeft>
void rotate_through_carry(Context& c) {
  const unsigned size = c.in.op_size, n = 8 * size;
  const uint32_t count = c.read(1) & 31;
  const unsigned k = n == 32 ? count : count % (n + 1);
  uint32_t a = c.read(0);
  if (k == 0 || !c.ok()) return;
  const uint32_t m = size_mask(size);
  bool cf = c.cpu.flag(CF);
  for (unsigned i = 0; i < k; ++i) {
    bool out = kLeft ? msb(a, size) : (a & 1);
    a = kLeft ? ((a << 1) | (cf ? 1 : 0)) & m : (a >> 1) | (cf ? sign_bit(size) : 0);
    cf = out;
  }
  Shifted s{a, cf, false};
  s.of = kLeft ? msb(a, size) != cf : msb(a, size) != (((a >> (n - 2)) & 1) != 0);
  finish(c, count, s, false);
}

// Counts above 16 on 16-bit operands give undefined results; p5sim computes them as if
// the operands were concatenated (as 32-bit SHLD/SHRD do).
template <bool kLeft>
void double_shift(Context& c) {
  const unsigned size = c.in.op_size, n = 8 * size;
  const uint32_t a = c.read(0), b = c.read(1), count = c.read(2) & 31;
  if (count == 0 || !c.ok()) return;
  const uint64_t joined =
      kLeft ? (static_cast<uint64_t>(a) << n) | b : (static_cast<uint64_t>(b) << n) | a;
  Shifted s{};
  if (kLeft) {
    s.value = static_cast<uint32_t>((joined << count) >> n) & size_mask(size);
    s.cf = (joined >> (2 * n - count)) & 1;
  } else {
    s.value = static_cast<uint32_t>(joined >> count) & size_mask(size);
    s.cf = (joined >> (count - 1)) & 1;
  }
  s.of = msb(s.value, size) != msb(a, size);
  finish(c, count, s, true);
}

}  // namespace

void exec_Shl(Context& c) { shift<Kind::Shl>(c); }
void exec_Shr(Context& c) { shift<Kind::Shr>(c); }
void exec_Sar(Context& c) { shift<Kind::Sar>(c); }
void exec_Rol(Context& c) { rotate<true>(c); }
void exec_Ror(Context& c) { rotate<false>(c); }
void exec_Rcl(Context& c) { rotate_through_carry<true>(c); }
void exec_Rcr(Context& c) { rotate_through_carry<false>(c); }
void exec_Shld(Context& c) { double_shift<true>(c); }
void exec_Shrd(Context& c) { double_shift<false>(c); }

}  // namespace p5
