#pragma once
#include <vector>

#include "core/machine_config.h"
#include "exec/executor.h"
#include "timing/btb.h"
#include "timing/executed_code.h"
#include "timing/issue_record.h"

namespace p5 {

// The only owner of the clock. Takes executed steps in program order, decides pairing,
// charges AGI, prefix decode, multi-cycle and branch penalties, and emits one IssueRecord
// per dynamic instruction (P5-TIMING.md 1, 3, 4.1-4.2, 6, 7, 8, 16). Holds one step back:
// the U candidate waits for the next step to see whether it pairs.
// Does not model yet: caches, write buffers, bank conflicts, misalignment, the FPU.
class Pipeline {
 public:
  explicit Pipeline(const MachineConfig& m);

  void add_listener(IssueListener* l) { listeners_.push_back(l); }
  void feed(const Step& s, uint32_t iteration);
  // Issues the held step, if any.
  void finish();

  // Clocks so far: the end of the last issued slot plus any branch penalty pending.
  const Cycle& now() const { return now_; }
  uint64_t slots() const { return slots_; }

 private:
  // What the pipeline keeps of a step: the U candidate waiting for its successor.
  struct Held {
    const Insn* insn = nullptr;
    Addr next_eip = 0;
    bool taken = false;
    bool rep_continues = false;
    uint32_t iteration = 0;
    uint32_t repeats = 1;
    bool active = false;
  };
  static Held hold(const Step& s, uint32_t iteration) {
    return {s.insn, s.fx.next_eip, s.fx.branch_taken, s.fx.rep_continues, iteration, 1, true};
  }
  void issue(const Held& u, const Held* v, PairVerdict verdict, const Insn* next);
  void emit(const IssueRecord& r);
  uint16_t branch_penalty(const Held& last, bool in_v);

  MachineConfig m_;
  Btb btb_;
  ExecutedCode executed_;
  std::vector<IssueListener*> listeners_;
  Held held_;

  Cycle now_ = 0;
  uint64_t seq_ = 0;
  uint64_t slots_ = 0;
  // State carried from the previous slot.
  bool have_prev_slot_ = false;
  Addr prev_u_addr_ = 0;       // BTB key for this slot (8.5)
  RegSet prev_writes_;         // AGI producers (6.1)
  uint16_t flush_ = 0;         // penalty clocks before this slot starts
  StallReason flush_reason_ = StallReason::Mispredict;
  const Insn* flush_culprit_ = nullptr;
  bool prev_mispredicted_ = false;  // for the consecutive-branch rule (8.6)
  uint16_t shadow_credit_ = 0;      // clocks that can hide prefix decode (7.2)
  uint8_t shadow_slots_left_ = 0;
};

}  // namespace p5
