#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "decode/insn.h"
#include "timing/issue_record.h"

namespace p5 {

// What the views show, derived from the slot stream alone (DESIGN.md rule 3).
// Steady-state figures exclude the warm-up iterations (rule 4: warm-up is subtraction).
class Analysis : public SlotListener {
 public:
  struct Options {
    uint32_t iterations = 100;
    uint32_t warmup = 10;
    uint32_t timeline_iterations = 16;  // records kept for --timeline and --json
  };
  // statics: every instruction of the assembled file in address order.
  Analysis(const std::vector<Insn>& statics, Options options);

  void on_slot(const SlotRecord& s) override;
  // Past the kept iterations and the warm-up, with the pairs sample complete.
  uint32_t bulk_from_iteration() const override;
  void on_repeats(const SlotRecord& s, uint64_t times) override;
  void on_progress(uint32_t iteration, Cycle end) override { end_iteration_at(iteration, end); }
  void on_memory_stalls(const SlotRecord& s, uint64_t times) override;
  // The run is over.
  void end_of_run();

  struct PerInstruction {
    uint64_t executed = 0;
    uint64_t in_u = 0;
    uint64_t in_v = 0;
    uint64_t alone = 0;  // in U without a partner
    std::array<uint64_t, 16> refusals{};  // by PairRule, when alone
    uint64_t accesses = 0;   // data accesses
    uint64_t l1_misses = 0;  // of them, those that missed L1
    // Stall clocks this instruction caused (it is the stall's culprit), by reason.
    std::array<uint64_t, kStallReasonCount> caused{};
  };

  const std::vector<Insn>& statics() const { return statics_; }
  int index_of(Addr a) const;  // -1 when not a static instruction of the file
  const PerInstruction& per_instruction(int index) const { return per_insn_[static_cast<size_t>(index)]; }
  const Options& options() const { return options_; }

  uint32_t iterations_done() const { return static_cast<uint32_t>(iteration_end_.size()); }
  Cycle cycles() const { return total_end_; }
  uint64_t instructions() const { return instructions_; }
  uint64_t paired_instructions() const { return paired_; }
  // Clocks per iteration after warm-up, and over all iterations (preamble included).
  double ticks_per_iteration() const;
  double ticks_per_iteration_cold() const;
  // Stall cycles per steady-state iteration for one reason.
  double stalls_per_iteration(StallReason r) const;
  uint32_t steady_iterations() const;

  const std::vector<IssueRecord>& timeline() const { return timeline_; }
  // The records of the first steady-state iteration (or, in a shorter run, of the last
  // iteration that another followed, else the only one): the sample --pairs shows.
  const std::vector<IssueRecord>& last_iteration() const { return last_iteration_; }

 private:
  // Counts `times` slots like s; their stalls are steady ones when `steady`.
  void count(const SlotRecord& s, uint64_t times, bool steady);
  void count_stalls(const SlotRecord& s, uint64_t times, bool steady);
  PerInstruction* per_instruction_of(const Insn* in);  // null: none, or not in the file
  // Makes room for iteration's end clock, a new iteration starting at the last end seen.
  void start_iteration(uint32_t iteration);
  // Records that an iteration has run up to clock end. Slots come in issue order, so an
  // iteration's end is the end of its last slot: stored when the next iteration starts
  // (or the run ends), kept in total_end_ until then.
  void end_iteration_at(uint32_t iteration, Cycle end) {
    if (iteration != end_iteration_) [[unlikely]] start_iteration(iteration);
    total_end_ = end;
  }
  // Copies the slot's records into the timeline and the pairs sample while they still
  // take records.
  void keep(const SlotRecord& s);
  void keep(const IssueRecord& r);
  bool keeping(uint32_t iteration) const {
    return iteration < options_.timeline_iterations || !sample_done_;
  }

  const std::vector<Insn>& statics_;
  Options options_;
  // Static index by offset from the first instruction's address (-1: none), so that the
  // per-record lookup is an array access.
  Addr first_addr_ = 0;
  std::vector<int> index_;
  std::vector<PerInstruction> per_insn_;
  std::vector<Cycle> iteration_end_;  // end clock of each iteration seen
  uint32_t end_iteration_ = UINT32_MAX;  // the iteration of the last slot, none yet
  Cycle total_end_ = 0;
  uint64_t instructions_ = 0;
  uint64_t paired_ = 0;
  std::array<uint64_t, kStallReasonCount> stalls_total_{};
  std::array<uint64_t, kStallReasonCount> stalls_steady_{};
  std::vector<IssueRecord> timeline_;
  std::vector<IssueRecord> current_iteration_;
  std::vector<IssueRecord> last_iteration_;
  uint32_t current_iteration_number_ = 0;
  bool sample_done_ = false;
};

}  // namespace p5
