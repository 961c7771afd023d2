#pragma once
#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "decode/insn.h"
#include "timing/issue_record.h"

namespace p5 {

// What defines an iteration and how the run ended, as the driver saw it: the views say
// which loop they measured.
struct IterationFacts {
  std::string rule;            // "the last backward branch", "region NAME", ...; empty: none
  std::optional<Addr> branch;  // the defining branch (loop mode)
  int branch_line = 0;
  std::string branch_text;
  uint32_t requested = 0;         // iterations asked for
  uint32_t warmup_requested = 0;  // warm-up asked for (or the default)
  std::string ended;  // how the code stopped before the requested iterations, else empty
};

// What the views show, derived from the slot stream alone (DESIGN.md rule 3).
// Steady-state figures exclude the warm-up iterations (rule 4: warm-up is subtraction).
// Memory is bounded by the options, not by the length of the run: the timeline by its
// iterations and clocks, the --pairs sample by a record budget.
class Analysis : public BulkSlotListener {
 public:
  static constexpr uint32_t kDefaultTimelineCycles = 100;
  static constexpr uint32_t kDefaultSampleRecords = 4096;
  static constexpr size_t kMaxVersions = 4096;  // rows of code that is not the file's
  struct Options {
    uint32_t iterations = 100;
    uint32_t warmup = 10;
    uint32_t timeline_iterations = 16;                  // records kept for --timeline
    uint32_t timeline_cycles = kDefaultTimelineCycles;  // ... that start EX before this clock
    uint32_t sample_records = kDefaultSampleRecords;    // the --pairs sample's budget
    bool bulk_counting = true;  // false: every slot is told one by one (bulk_from_iteration)
  };
  // statics: every instruction of the assembled file in address order.
  Analysis(const std::vector<Insn>& statics, Options options);

  void on_slot(const SlotRecord& s) override;
  // Past the kept iterations and the warm-up, with the pairs sample complete.
  uint32_t bulk_from_iteration() const override;
  void on_repeats(const SlotRecord& s, uint64_t times) override;
  void on_progress(uint32_t iteration, Cycle end) override { end_iteration_at(iteration, end); }
  void on_memory_stalls(const SlotRecord& s, uint64_t times) override;
  // The run is over and every iteration seen is complete (render: scanlines).
  void end_of_run();
  // The run is over after `complete` iterations (what ran after them is the exit tail, in
  // the whole-run figures only), the first `warmup` of them left out of the steady state.
  void end_of_run(uint32_t complete, uint32_t warmup);

  struct PerInstruction {
    uint64_t executed = 0;
    uint64_t in_u = 0;
    uint64_t in_v = 0;
    uint64_t alone = 0;                               // in U without a partner
    std::array<uint64_t, kPairRuleCount> refusals{};  // by PairRule, when alone
    uint64_t accesses = 0;                            // data accesses
    uint64_t l1_misses = 0;                           // of them, those that missed L1
    // Stall clocks this instruction caused (it is the stall's culprit), by reason.
    std::array<uint64_t, kStallReasonCount> caused{};
  };
  // A row of the instruction views: a static instruction of the file, or another version
  // of the code at an address that ran (written by the program, or loaded with --mem).
  struct Row {
    const Insn* insn;
    int static_index;  // the file's instruction at or around its address, -1 if none
    uint32_t version;  // 0: the file's code; 1, 2, ...: other code that ran there
  };

  const std::vector<Insn>& statics() const { return statics_; }
  // Rows in address order, versions of one address after the file's (final after end_of_run).
  const std::vector<Row>& rows() const { return rows_; }
  // The row of the code that ran as `in`; -1 when not in the file's code.
  int index_of(const Insn& in) const;
  const PerInstruction& per_instruction(int index) const {
    return per_insn_[static_cast<size_t>(index)];
  }
  const Options& options() const { return options_; }
  void set_facts(IterationFacts f) { facts_ = std::move(f); }
  const IterationFacts& facts() const { return facts_; }

  uint32_t iterations_done() const { return done_; }
  uint32_t warmup() const { return warmup_; }
  Cycle cycles() const { return total_end_; }
  // Whole run: every instruction issued, preamble and exit tail included.
  uint64_t instructions() const { return instructions_; }
  uint64_t paired_instructions() const { return paired_; }
  // At least one iteration after the warm-up: the steady figures exist.
  bool has_steady_state() const { return steady_iterations() > 0; }
  uint32_t steady_iterations() const { return done_ > warmup_ ? done_ - warmup_ : 0; }
  // Clocks per iteration after warm-up (without a steady state: the cold figure), and over
  // all iterations (preamble included).
  double ticks_per_iteration() const;
  double ticks_per_iteration_cold() const;
  // Stall cycles per steady-state iteration for one reason (without one: per iteration).
  double stalls_per_iteration(StallReason r) const;
  // Per steady iteration: instructions issued, and the share of them issued in a pair.
  double steady_instructions_per_iteration() const;
  double steady_pair_rate() const;

  const std::vector<IssueRecord>& timeline() const { return timeline_; }
  // The timeline stopped at its clock limit before its iterations were all kept.
  bool timeline_cut() const { return timeline_cut_; }
  // The records of the first steady-state iteration (or, in a shorter run, of the last
  // iteration that another followed, else the only one): the sample --pairs shows, at most
  // sample_records of them.
  const std::vector<IssueRecord>& last_iteration() const { return last_iteration_; }
  // More versions of the code ran than kMaxVersions: the last row of an address counts
  // those that came after.
  bool versions_capped() const { return versions_capped_; }
  // Records of the sample's iteration beyond the budget, not kept.
  uint64_t sample_dropped() const { return last_dropped_; }

 private:
  // Instructions, pairs and stall clocks of a stretch of the run.
  struct Counts {
    uint64_t instructions = 0, paired = 0;
    std::array<uint64_t, kStallReasonCount> stalls{};
    void add(const Counts& o);
  };
  // Iterations below this count apart, so that a shortened warm-up can be taken off.
  static constexpr uint32_t kEarlyIterations = 10;

  // Counts `times` slots like s, their figures into c.
  void count(const SlotRecord& s, uint64_t times, Counts& c);
  void count_stalls(const SlotRecord& s, uint64_t times, Counts& into);
  Counts& counts_of(uint32_t iteration);
  // For a bulk slot: its recorded iteration is an earlier one, unless it is the latest.
  Counts& bulk_counts(uint32_t iteration) { return iteration == latest_ ? latest_counts_ : later_; }
  PerInstruction* per_instruction_of(const Insn* in);  // null: none, or not in the file
  int row_for(const Insn& in);  // finds or adds the row of the code that ran as in
  // Stores the ends of the iterations before `iteration`, which starts at the last end seen.
  void start_iteration(uint32_t iteration);
  Cycle end_of(uint32_t iteration) const;  // of the ones kept (see early_end_)
  // Records that an iteration has run up to clock end. Slots come in issue order, so an
  // iteration's end is the end of its last slot: stored when the next iteration starts
  // (or the run ends), kept in total_end_ until then.
  void end_iteration_at(uint32_t iteration, Cycle end) {
    if (iteration != end_iteration_) [[unlikely]]
      start_iteration(iteration);
    total_end_ = end;
  }
  // Copies the slot's records into the timeline and the pairs sample while they still
  // take records.
  void keep(const SlotRecord& s);
  void keep(IssueRecord r);
  bool keeping(uint32_t iteration) const {
    return (iteration < options_.timeline_iterations && !timeline_cut_) || !sample_done_;
  }
  // The pointer of the row's own copy: the executor's may show other code later.
  const Insn* stable(const Insn* in) const;
  void sort_rows();

  const std::vector<Insn>& statics_;
  Options options_;
  IterationFacts facts_;
  // Row by offset from the first instruction's address (-1: none): the current code's.
  Addr first_addr_ = 0;
  std::vector<int> index_;
  std::vector<Row> rows_;
  std::deque<Insn> versions_;  // the rows' copies of code that is not the file's
  std::unordered_map<Addr, std::vector<int>> rows_at_;  // every row of an address with versions
  bool versions_capped_ = false;
  std::vector<PerInstruction> per_insn_;
  // End clocks of the iterations a figure may need: the first ones, the warm-up's last,
  // the one before the current, and the current (total_end_).
  std::array<Cycle, kEarlyIterations> early_end_{};
  Cycle warmup_end_ = 0, prev_end_ = 0;
  uint32_t end_iteration_ = UINT32_MAX;  // the iteration of the last slot, none yet
  Cycle total_end_ = 0;
  Cycle steady_start_ = 0,
        done_end_ = 0;  // the steady state's first clock, the last iteration's end
  uint32_t done_ = 0, warmup_ = 0;
  uint64_t instructions_ = 0;
  uint64_t paired_ = 0;
  // By iteration: the first ones each, the rest of the warm-up, the later ones, and the
  // latest (the exit tail until another iteration follows).
  std::array<Counts, kEarlyIterations> early_{};
  Counts warm_rest_, later_, latest_counts_, steady_;
  uint32_t latest_ = 0;
  std::vector<IssueRecord> timeline_;
  bool timeline_cut_ = false;
  std::vector<IssueRecord> current_iteration_;
  std::vector<IssueRecord> last_iteration_;
  uint64_t current_dropped_ = 0, last_dropped_ = 0;
  uint32_t current_iteration_number_ = 0;
  bool sample_done_ = false;
};

}  // namespace p5
