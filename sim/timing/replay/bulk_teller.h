#pragma once
#include <cstdint>
#include <vector>

#include "timing/issue_record.h"
#include "timing/replay/slot_memo.h"

namespace p5 {

// Tells a bulk listener about the slots replayed in bulk: counts per memo, passed on as
// on_repeats before the memo changes, and the clock each iteration reached, passed on as
// on_progress when the next slot is told one by one or another iteration starts.
class BulkTeller {
 public:
  void set_listener(BulkSlotListener* l) { listener_ = l; }
  BulkSlotListener* listener() const { return listener_; }

  // A bulk replay of memo, whose U and V belong to these iterations, ending at clock end.
  void count(SlotMemo& memo, uint32_t u_iteration, uint32_t v_iteration, Cycle end) {
    if (memo.untold++ == 0) untold_memos_.push_back(&memo);
    if (u_iteration != progress_iteration_) [[unlikely]] {
      if (progress_untold_) tell_progress();
      progress_iteration_ = u_iteration;
    }
    if (v_iteration != u_iteration) [[unlikely]] {
      listener_->on_progress(u_iteration, end);
      progress_iteration_ = v_iteration;
    }
    progress_end_ = end;
    progress_untold_ = true;
  }
  // Before a slot is told one by one: the progress of the bulk ones before it.
  void before_slot() {
    if (progress_untold_) tell_progress();
  }
  // Passes the bulk replays counted so far, with their memory charges; the only way to
  // let a memo change, since its record is what they repeat.
  void tell_repeats();
  void finish() {
    tell_repeats();
    before_slot();
  }

 private:
  void tell_progress() {
    listener_->on_progress(progress_iteration_, progress_end_);
    progress_untold_ = false;
  }

  BulkSlotListener* listener_ = nullptr;
  std::vector<SlotMemo*> untold_memos_;  // those with bulk replays untold
  bool progress_untold_ = false;         // a bulk slot ended at progress_end_, not yet told
  uint32_t progress_iteration_ = 0;
  Cycle progress_end_ = 0;
};

}  // namespace p5
