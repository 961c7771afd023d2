#pragma once
#include <array>
#include <cstdint>

#include "core/flags.h"
#include "core/reg.h"
#include "core/types.h"

namespace p5 {

// The architectural state user code can see in 32-bit flat mode.
constexpr unsigned lane_shift(Lane l) { return l == Lane::High8 ? 8 : 0; }
constexpr uint32_t lane_mask(Lane l) {
  return l == Lane::Dword ? 0xFFFFFFFFu : l == Lane::Word ? 0xFFFFu : 0xFFu;
}

struct CpuState {
  std::array<uint32_t, kGprCount> gpr{};
  Addr eip = 0;
  uint32_t eflags = eflags::kReserved1 | eflags::IF;

  // Lane access without branches: AH is bits 8-15, every other lane starts at bit 0.
  uint32_t get(RegRef r) const { return (gpr[r.gpr] >> lane_shift(r.lane)) & lane_mask(r.lane); }
  void set(RegRef r, uint32_t value) {
    const unsigned shift = lane_shift(r.lane);
    const uint32_t mask = lane_mask(r.lane) << shift;
    uint32_t& v = gpr[r.gpr];
    v = (v & ~mask) | ((value << shift) & mask);
  }
  uint32_t& reg(Gpr g) { return gpr[static_cast<size_t>(g)]; }
  uint32_t reg(Gpr g) const { return gpr[static_cast<size_t>(g)]; }
  bool flag(uint32_t bit) const { return (eflags & bit) != 0; }
};

}  // namespace p5
