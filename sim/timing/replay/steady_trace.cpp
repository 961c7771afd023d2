#include "timing/replay/steady_trace.h"

namespace p5 {

bool SteadyTrace::record(const TraceSlot& slot, uint64_t epoch) {
  if (slot.memo->rep != RepPart::None) {
    recording_.clear();
    return false;
  }
  if (recording_.empty() || recording_.front().memo != slot.memo) {
    if (recording_.size() == kMaxSlots) recording_.clear();
    recording_.push_back(slot);
    return false;
  }
  // The cycle is closed.
  clear();
  for (size_t i = 0; i < recording_.size(); ++i) {
    SlotMemo& memo = *recording_[i].memo;
    if (memo.free_fetch_epoch != epoch || memo.trace_index >= 0) {
      clear();
      recording_.clear();
      return false;
    }
    memo.trace_index = static_cast<int32_t>(i);
    trace_.push_back(recording_[i]);
  }
  epoch_ = epoch;
  recording_.clear();
  return true;
}

void SteadyTrace::clear() {
  for (const TraceSlot& t : trace_) t.memo->trace_index = -1;
  trace_.clear();
}

}  // namespace p5
