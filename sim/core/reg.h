#pragma once
#include <cstdint>
#include <string_view>

namespace p5 {

// The eight general-purpose registers in encoding order.
enum class Gpr : uint8_t { Eax, Ecx, Edx, Ebx, Esp, Ebp, Esi, Edi };
inline constexpr int kGprCount = 8;
inline constexpr uint8_t kNoGpr = 0xFF;

// Which bytes of a GPR an instruction names: AL, AH, AX or EAX for EAX.
enum class Lane : uint8_t { Low8, High8, Word, Dword };

// The lane an operand of `bytes` bytes (1, 2 or 4) names: AL, AX, EAX.
constexpr Lane lane_for_size(unsigned bytes) {
  return bytes == 1 ? Lane::Low8 : bytes == 2 ? Lane::Word : Lane::Dword;
}

// A register as an instruction names it: which GPR and which bytes of it.
struct RegRef {
  uint8_t gpr = kNoGpr;  // Gpr index, kNoGpr when absent
  Lane lane = Lane::Dword;

  constexpr bool valid() const { return gpr != kNoGpr; }
  constexpr unsigned size() const { return lane == Lane::Dword ? 4 : lane == Lane::Word ? 2 : 1; }
  friend constexpr bool operator==(RegRef, RegRef) = default;
};

constexpr RegRef reg32(Gpr g) { return {static_cast<uint8_t>(g), Lane::Dword}; }

// Name as NASM spells it ("eax", "ah", "si").
std::string_view reg_name(RegRef r);
std::string_view gpr_name(uint8_t gpr);

// A set of register lanes: three bits per GPR (L, H, U), so AL and AH are distinct while
// both overlap AX and EAX. The timing model decides whether partial overlap counts.
class RegSet {
 public:
  constexpr RegSet() = default;
  static constexpr RegSet of(RegRef r) {
    if (!r.valid()) return {};
    uint32_t lanes = 0;
    switch (r.lane) {
      case Lane::Low8: lanes = 1; break;
      case Lane::High8: lanes = 2; break;
      case Lane::Word: lanes = 3; break;
      case Lane::Dword: lanes = 7; break;
    }
    return RegSet(lanes << (3 * r.gpr));
  }
  static constexpr RegSet all() { return RegSet(0xFFFFFF); }

  constexpr RegSet operator|(RegSet o) const { return RegSet(bits_ | o.bits_); }
  constexpr RegSet operator&(RegSet o) const { return RegSet(bits_ & o.bits_); }
  constexpr RegSet& operator|=(RegSet o) {
    bits_ |= o.bits_;
    return *this;
  }
  constexpr RegSet without(RegSet o) const { return RegSet(bits_ & ~o.bits_); }
  constexpr bool empty() const { return bits_ == 0; }
  constexpr bool intersects(RegSet o) const { return (bits_ & o.bits_) != 0; }
  constexpr bool has_gpr(uint8_t gpr) const { return (bits_ >> (3 * gpr)) & 7; }
  // Every lane of each GPR touched: the view of "partial registers count as whole".
  constexpr RegSet whole() const {
    constexpr uint32_t kLowLane = 0x249249;  // bit 0 of each 3-bit group
    const uint32_t any = (bits_ | bits_ >> 1 | bits_ >> 2) & kLowLane;
    return RegSet(any * 7);
  }
  // The lowest-numbered GPR in the set, or kNoGpr.
  constexpr uint8_t first_gpr() const {
    return bits_ ? static_cast<uint8_t>(__builtin_ctz(bits_) / 3) : kNoGpr;
  }
  constexpr uint32_t bits() const { return bits_; }
  friend constexpr bool operator==(RegSet, RegSet) = default;

 private:
  constexpr explicit RegSet(uint32_t bits) : bits_(bits) {}
  uint32_t bits_ = 0;
};

}  // namespace p5
