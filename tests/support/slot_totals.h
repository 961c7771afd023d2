#pragma once
#include <array>
#include <cstdint>

#include "timing/issue_record.h"

namespace p5::test {

// Sums what the views would count of the slots, slot by slot and in bulk alike: two runs
// whose totals are equal gave every view the same figures. Takes slots in bulk from
// `bulk_from` on (never, by default: every slot one by one).
class SlotTotals : public BulkSlotListener {
 public:
  explicit SlotTotals(uint32_t bulk_from = UINT32_MAX) : bulk_from_(bulk_from) {}
  void on_slot(const SlotRecord& s) override { count(s, 1); }
  uint32_t bulk_from_iteration() const override { return bulk_from_; }
  void on_repeats(const SlotRecord& s, uint64_t times) override {
    count(s, times);
    bulk_ += times;
  }
  void on_progress(uint32_t, Cycle) override {}  // the clock is compared on its own
  void on_memory_stalls(const SlotRecord& s, uint64_t times) override { stalls(s, times); }

  bool same_as(const SlotTotals& o) const {
    return slots_ == o.slots_ && paired_ == o.paired_ && mispredicted_ == o.mispredicted_ &&
           by_reason_ == o.by_reason_ && l1_misses_ == o.l1_misses_;
  }
  uint64_t slots() const { return slots_; }
  uint64_t bulk_slots() const { return bulk_; }  // of them, those counted in bulk

 private:
  void count(const SlotRecord& s, uint64_t times) {
    slots_ += times;
    paired_ += s.v ? times : 0;
    mispredicted_ += s.mispredicted ? times : 0;
    stalls(s, times);
  }
  // Memory stalls and L1 misses come with a slot, or apart for bulk ones.
  void stalls(const SlotRecord& s, uint64_t times) {
    for (int i = 0; i < s.stall_count; ++i) {
      const StallEntry& e = s.stalls[static_cast<size_t>(i)];
      by_reason_[static_cast<size_t>(e.reason)] += e.clocks * times;
    }
    l1_misses_ += (s.l1_misses[0] + s.l1_misses[1]) * times;
  }
  uint32_t bulk_from_;
  uint64_t slots_ = 0, paired_ = 0, mispredicted_ = 0, bulk_ = 0, l1_misses_ = 0;
  std::array<uint64_t, kStallReasonCount> by_reason_{};
};

}  // namespace p5::test
