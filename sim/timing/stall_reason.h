#pragma once
#include <cstdint>
#include <string_view>

namespace p5 {

enum class StallReason : uint8_t {
#define P5_STALL(name, where, glyph, key, legend) name,
#include "timing/stall_reasons.def"
#undef P5_STALL
};
inline constexpr int kStallReasonCount = 0
#define P5_STALL(name, where, glyph, key, legend) +1
#include "timing/stall_reasons.def"
#undef P5_STALL
    ;

// Front stalls delay a slot's first EX clock; Ex stalls lengthen its EX stage.
enum class StallStage : uint8_t { Front, Ex };

struct StallReasonInfo {
  char glyph;
  std::string_view key;
  std::string_view legend;
  StallStage stage;
};
const StallReasonInfo& stall_info(StallReason r);
// The reasons the memory hierarchy adds (code fetch, fills, write buffers, banks, alignment).
constexpr bool is_memory_stall(StallReason r) {
  switch (r) {
    case StallReason::Icache: case StallReason::Smc: case StallReason::Dcache:
    case StallReason::WriteBuffer: case StallReason::Bank: case StallReason::Misaligned: return true;
    default: return false;
  }
}

}  // namespace p5
