#include "timing/stall_reason.h"

namespace p5 {

const StallReasonInfo& stall_info(StallReason r) {
  static constexpr StallReasonInfo kInfo[] = {
#define P5_STALL(name, where, glyph, key, legend) {glyph, key, legend, StallStage::where},
#include "timing/stall_reasons.def"
#undef P5_STALL
  };
  return kInfo[static_cast<int>(r)];
}

}  // namespace p5
