// The software x87 arithmetic (exec/x87_soft.h) against the host's x87, which computes
// the same operation on the same operands: every result the software gives must be the
// host's to the bit, with the same flags and C1, at every precision and rounding control;
// and every case whose operands and result are ordinary must get a software result, so
// that the comparison cannot pass by the software declining.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "exec/x87_host.h"
#include "exec/x87_soft.h"

namespace p5::test {
namespace {

using x87::C1;
using x87::kExceptions;

// Operands that meet each other: exponents near a shared centre (so that sums cancel and
// align in every way), significands with runs of trailing zeros (exact results and ties)
// or of leading ones (roundings that carry into the exponent),
// the range's ends, and now and then a zero, denormal, unnormal, infinity or NaN.
class Operands {
 public:
  F80 next() {
    const unsigned pick = draw(64);
    const uint16_t sign = draw(2) ? 0x8000 : 0;
    if (pick == 0) return {0, sign};
    if (pick == 1) return {bits() >> 1 >> draw(63), sign};  // denormal
    if (pick == 2) return {bits() >> 1, static_cast<uint16_t>(sign | (1 + draw(0x7FFD)))};
    if (pick == 3)
      return {uint64_t{1} << 63 | (draw(2) ? bits() >> 2 : 0), uint16_t(sign | 0x7FFF)};
    const unsigned zeros = draw(4) ? draw(64) : 0;
    uint64_t significand = (uint64_t{1} << 63) | (bits() >> 1);
    significand = zeros >= 63 ? uint64_t{1} << 63 : significand >> zeros << zeros;
    if (pick == 5) significand = ~uint64_t{0} << draw(64);  // 1.11...1: rounding carries out
    int exponent = draw(16) ? centre_ + static_cast<int>(draw(140)) - 70 : 1 + draw(0x7FFD);
    if (pick == 4) exponent = draw(2) ? 1 + draw(40) : 0x7FFE - draw(40);
    exponent = std::clamp(exponent, 1, 0x7FFE);
    return {significand, static_cast<uint16_t>(sign | exponent)};
  }
  void new_centre() { centre_ = 1 + static_cast<int>(draw(0x7FFD)); }
  uint16_t control() {  // all exceptions masked; any precision and rounding control
    return static_cast<uint16_t>(kExceptions | 0x40 | draw(4) << 8 | draw(4) << 10);
  }

 private:
  unsigned draw(unsigned n) { return static_cast<unsigned>(rng_() % n); }
  uint64_t bits() { return rng_(); }
  std::mt19937_64 rng_{20261224};
  int centre_ = 16383;
};

bool ordinary(const F80& v) {
  return (v.exponent() == 0 && v.significand == 0) ||
         (v.exponent() != 0 && v.exponent() != 0x7FFF && v.significand >> 63);
}

struct Host {
  F80 value;
  uint16_t raised, c1;
};
Host host_binary(uint8_t modrm, const F80& a, const F80& b, uint16_t control) {
  x87host::Call call;
  call.control = control;
  call.in[0] = a;  // ST(0)
  call.in[1] = b;  // ST(1)
  x87host::run(0xD8, modrm, call, 0);
  return {call.out[0], call.raised, static_cast<uint16_t>(call.status & C1)};
}

constexpr int kCases = 200'000;

void check_binary(const char* name, uint8_t modrm,
                  std::optional<x87soft::Result> (*soft)(const F80&, const F80&, uint16_t)) {
  Operands gen;
  int handled = 0, must = 0;
  for (int i = 0; i < kCases; ++i) {
    if (i % 64 == 0) gen.new_centre();
    const F80 a = gen.next(), b = gen.next();
    const uint16_t control = gen.control();
    const Host h = host_binary(modrm, a, b, control);
    const std::optional<x87soft::Result> s = soft(a, b, control);
    const auto where = [&] {
      return testing::Message() << name << " " << std::hex << a.sign_exponent << ":"
                                << a.significand << ", " << b.sign_exponent << ":" << b.significand
                                << " control " << control;
    };
    if (s) {
      ++handled;
      ASSERT_EQ(s->value, h.value)
          << where() << " host " << h.value.sign_exponent << ":" << h.value.significand << " soft "
          << s->value.sign_exponent << ":" << s->value.significand;
      ASSERT_EQ(s->raised, h.raised) << where();
      ASSERT_EQ(s->rounded_up ? C1 : 0, h.c1) << where();
    }
    const bool plain_result = h.value.exponent() >= 2 && h.value.exponent() <= 0x7FFE;
    const bool zero_result = h.value.exponent() == 0 && h.value.significand == 0;
    const bool both_zero = a.exponent() == 0 && b.exponent() == 0;
    if (ordinary(a) && ordinary(b) && (control >> 8 & 3) != 1 && (h.raised & ~x87::PE) == 0 &&
        (plain_result || (zero_result && !(both_zero && modrm != 0xC9)))) {
      ++must;
      ASSERT_TRUE(s.has_value()) << where() << " is ordinary: the software must compute it";
    }
  }
  EXPECT_GT(must, kCases / 3) << name;  // a good share of the cases are ordinary ones
  EXPECT_GE(handled, must);
}

TEST(X87Soft, AddIsTheHosts) { check_binary("fadd", 0xC1, x87soft::add); }
TEST(X87Soft, SubtractIsTheHosts) { check_binary("fsub", 0xE1, x87soft::subtract); }
TEST(X87Soft, MultiplyIsTheHosts) { check_binary("fmul", 0xC9, x87soft::multiply); }

TEST(X87Soft, StoreToM32AndM64IsTheHosts) {
  for (const unsigned bytes : {4u, 8u}) {
    Operands gen;
    int must = 0;
    const unsigned fraction_bits = bytes == 4 ? 23 : 52, max_exponent = bytes == 4 ? 255 : 2047;
    for (int i = 0; i < kCases; ++i) {
      gen.new_centre();
      F80 v = gen.next();
      // Half of them near the format's own range, where they round, overflow and go tiny.
      if (i % 2 && v.exponent() != 0 && v.exponent() != 0x7FFF) {
        const int bias = bytes == 4 ? 127 : 1023;
        const int e =
            16383 - bias + static_cast<int>(static_cast<unsigned>(i) % (2 * bias + 8)) - 4;
        v.sign_exponent = static_cast<uint16_t>((v.sign_exponent & 0x8000) | std::max(e, 1));
      }
      const uint16_t control = gen.control();
      x87host::Call call;
      call.control = control;
      call.in[0] = v;
      x87host::run(bytes == 4 ? 0xD9 : 0xDD, 0x1F, call, 0);  // FSTP [rdi]
      uint64_t host = 0;
      std::memcpy(&host, call.memory, bytes);
      const std::optional<x87soft::Stored> s = x87soft::store(v, bytes, control);
      const auto where = [&] {
        return testing::Message() << bytes << " bytes " << std::hex << v.sign_exponent << ":"
                                  << v.significand << " control " << control;
      };
      if (s) {
        ASSERT_EQ(s->bits, host) << where();
        ASSERT_EQ(s->raised, call.raised) << where();
        ASSERT_EQ(s->rounded_up ? C1 : 0, call.status & C1) << where();
      }
      const unsigned exponent = static_cast<unsigned>(host >> fraction_bits) & max_exponent;
      const bool plain = (exponent >= 2 && exponent < max_exponent) || (host << 1) == 0;
      if (ordinary(v) && plain && (call.raised & ~x87::PE) == 0) {
        ++must;
        ASSERT_TRUE(s.has_value()) << where() << " is ordinary: the software must store it";
      }
    }
    EXPECT_GT(must, kCases / 3) << bytes;
  }
}

TEST(X87Soft, LoadOfM32AndM64IsTheHosts) {
  std::mt19937_64 rng(7);
  for (const unsigned bytes : {4u, 8u}) {
    for (int i = 0; i < kCases; ++i) {
      uint64_t bits = rng();
      if (bytes == 4) bits &= 0xFFFFFFFF;
      if (i % 4 == 0) bits &= bytes == 4 ? 0x807FFFFFu : 0x800FFFFFFFFFFFFFull;  // denormals
      if (i % 4 == 1) bits |= bytes == 4 ? 0x7F800000u : 0x7FF0000000000000ull;  // inf, NaN
      x87host::Call call;
      call.control = x87::kInitialControl;
      std::memcpy(call.memory, &bits, 8);
      x87host::run(bytes == 4 ? 0xD9 : 0xDD, 0x07, call, 0);  // FLD [rdi]
      uint16_t raised = 0;
      const F80 v =
          bytes == 4 ? x87soft::extended<4>(bits, raised) : x87soft::extended<8>(bits, raised);
      ASSERT_EQ(v, call.out[0]) << bytes << " bytes " << std::hex << bits;
      ASSERT_EQ(raised, call.raised) << bytes << " bytes " << std::hex << bits;
    }
  }
}

}  // namespace
}  // namespace p5::test
