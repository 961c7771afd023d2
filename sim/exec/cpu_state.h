#pragma once
#include <array>
#include <cstdint>

#include "core/flags.h"
#include "core/reg.h"
#include "core/types.h"

namespace p5 {

// The architectural state user code can see in 32-bit flat mode.
struct CpuState {
  std::array<uint32_t, kGprCount> gpr{};
  Addr eip = 0;
  uint32_t eflags = eflags::kReserved1 | eflags::IF;

  uint32_t get(RegRef r) const {
    uint32_t v = gpr[r.gpr];
    switch (r.lane) {
      case Lane::Low8: return v & 0xFF;
      case Lane::High8: return (v >> 8) & 0xFF;
      case Lane::Word: return v & 0xFFFF;
      case Lane::Dword: return v;
    }
    return v;
  }
  void set(RegRef r, uint32_t value) {
    uint32_t& v = gpr[r.gpr];
    switch (r.lane) {
      case Lane::Low8: v = (v & ~0xFFu) | (value & 0xFF); break;
      case Lane::High8: v = (v & ~0xFF00u) | ((value & 0xFF) << 8); break;
      case Lane::Word: v = (v & ~0xFFFFu) | (value & 0xFFFF); break;
      case Lane::Dword: v = value; break;
    }
  }
  uint32_t& reg(Gpr g) { return gpr[static_cast<size_t>(g)]; }
  uint32_t reg(Gpr g) const { return gpr[static_cast<size_t>(g)]; }
  bool flag(uint32_t bit) const { return (eflags & bit) != 0; }
};

}  // namespace p5
