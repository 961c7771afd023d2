#pragma once
#include <cstdint>

namespace p5 {

// EFLAGS bit positions of the flags user code can see.
namespace eflags {
inline constexpr uint32_t CF = 1u << 0;
inline constexpr uint32_t PF = 1u << 2;
inline constexpr uint32_t AF = 1u << 4;
inline constexpr uint32_t ZF = 1u << 6;
inline constexpr uint32_t SF = 1u << 7;
inline constexpr uint32_t TF = 1u << 8;
inline constexpr uint32_t IF = 1u << 9;
inline constexpr uint32_t DF = 1u << 10;
inline constexpr uint32_t OF = 1u << 11;
inline constexpr uint32_t kReserved1 = 1u << 1;  // always reads as 1
inline constexpr uint32_t kArith = CF | PF | AF | ZF | SF | OF;
// What POPF/SAHF may change in user code; IF/IOPL are not ours to set at CPL 3.
inline constexpr uint32_t kUserWritable = kArith | DF;
}  // namespace eflags

// A set of flags as EFLAGS bits, so that masks apply directly to the register.
class FlagSet {
 public:
  constexpr FlagSet() = default;
  constexpr explicit FlagSet(uint32_t bits) : bits_(bits) {}
  constexpr FlagSet operator|(FlagSet o) const { return FlagSet(bits_ | o.bits_); }
  constexpr FlagSet operator&(FlagSet o) const { return FlagSet(bits_ & o.bits_); }
  constexpr FlagSet without(FlagSet o) const { return FlagSet(bits_ & ~o.bits_); }
  constexpr FlagSet& operator|=(FlagSet o) {
    bits_ |= o.bits_;
    return *this;
  }
  constexpr bool empty() const { return bits_ == 0; }
  constexpr bool intersects(FlagSet o) const { return (bits_ & o.bits_) != 0; }
  constexpr uint32_t bits() const { return bits_; }
  friend constexpr bool operator==(FlagSet, FlagSet) = default;

 private:
  uint32_t bits_ = 0;
};

}  // namespace p5
