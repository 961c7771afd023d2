#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "exec/executor.h"
#include "timing/replay/slot_memo.h"

namespace p5 {

// A loop's steady state as the cycle of slots it issues, each a bulk replay right after
// the one before. While the steps come as the cycle says, the pipeline issues each slot
// from its memo without the lookups: the memos' instructions and carried states were
// checked when the cycle was recorded, and the code epoch is checked on entry, so only
// the branch outcomes, the BTB set versions and the data accesses remain to be looked at.
struct TraceSlot {
  SlotMemo* memo;
  const Insn* u;
  const Insn* v;     // null when U issues alone
  const Insn* next;  // when alone: the refused candidate, the next slot's U
};

class SteadyTrace {
 public:
  // Adds a bulk slot to the recording of the bulk slots issued in a row; true when it
  // closes the cycle and the trace is made (every slot of it fetched free at `epoch`, each
  // memo in it once).
  bool record(const TraceSlot& slot, uint64_t epoch);
  // The bulk slots in a row end: the recording starts again.
  void stop_recording() { recording_.clear(); }
  // Forgets the cycle, before one of its memos changes.
  void clear();
  // Whether a slot that would change memo, which the trace holds, leaves it as it is and
  // is computed without a memo instead: a loop's entry issues its first slots from other
  // carried states than its steady ones, and keeping those from the memos keeps the trace
  // for the loop's next pass. Only kMaxSlots times between two walks, so that a trace
  // whose steady state does not come back is given up.
  bool keeps(const SlotMemo& memo) {
    return memo.valid && memo.trace_index >= 0 && kept_since_walk_++ < kMaxSlots;
  }
  // memo has a place in the trace, made at this code epoch.
  bool holds(const SlotMemo& memo, uint64_t epoch) const {
    return memo.trace_index >= 0 && epoch == epoch_;
  }
  uint64_t epoch() const { return epoch_; }
  size_t position_after(const SlotMemo& memo) const {
    return (static_cast<size_t>(memo.trace_index) + 1) % trace_.size();
  }
  const TraceSlot& at(size_t pos) const { return trace_[pos]; }

  // Walking the trace: at slot `pos`, its U step `u` (null until it arrives), every step of
  // `iteration`. The walk records nothing.
  void enter(size_t pos, uint32_t iteration, const Step* u) {
    pos_ = pos;
    iteration_ = iteration;
    u_ = u;
    walking_ = true;
    kept_since_walk_ = 0;
    recording_.clear();
  }
  bool walking() const { return walking_; }
  const TraceSlot& current() const { return trace_[pos_]; }
  uint32_t iteration() const { return iteration_; }
  const Step* u() const { return u_; }
  void set_u(const Step* u) { u_ = u; }
  // The current slot issued from its memo: the walk goes on to the next.
  void issued(const SlotMemo& memo) {
    last_issued_ = &memo;
    pos_ = pos_ + 1 == trace_.size() ? 0 : pos_ + 1;
  }
  // The last slot the walk issued, whose carried state the pipeline takes on leaving.
  const SlotMemo* last_issued() const { return last_issued_; }
  void leave() {
    walking_ = false;
    last_issued_ = nullptr;
    u_ = nullptr;
  }

 private:
  static constexpr size_t kMaxSlots = 64;
  std::vector<TraceSlot> trace_;      // the cycle, once found
  std::vector<TraceSlot> recording_;  // the bulk slots issued in a row, up to kMaxSlots
  uint64_t epoch_ = 0;                // the code epoch its fetches were all free at
  bool walking_ = false;
  size_t pos_ = 0;  // the slot the next steps are for
  const Step* u_ = nullptr;
  uint32_t iteration_ = 0;
  const SlotMemo* last_issued_ = nullptr;
  size_t kept_since_walk_ = 0;
};

}  // namespace p5
