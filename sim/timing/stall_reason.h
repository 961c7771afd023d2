#pragma once
#include <cstdint>
#include <string_view>

namespace p5 {

enum class StallReason : uint8_t {
#define P5_STALL(name, glyph, key, legend) name,
#include "timing/stall_reasons.def"
#undef P5_STALL
};
inline constexpr int kStallReasonCount = 0
#define P5_STALL(name, glyph, key, legend) +1
#include "timing/stall_reasons.def"
#undef P5_STALL
    ;

struct StallReasonInfo {
  char glyph;
  std::string_view key;
  std::string_view legend;
};
const StallReasonInfo& stall_info(StallReason r);

}  // namespace p5
