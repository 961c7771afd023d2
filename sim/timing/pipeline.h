#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/machine_config.h"
#include "exec/executor.h"
#include "timing/btb.h"
#include "timing/executed_code.h"
#include "timing/issue_record.h"
#include "timing/pairing.h"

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
  // Inline: called once per executed instruction, and most calls only hold the step or
  // pair it with the held one.
  void feed(const Step& s, uint32_t iteration) {
    if (held_.active && held_.insn == s.insn && held_.rep_continues) {
      ++held_.repeats;  // the next iteration of a REP string instruction
      held_.next_eip = s.fx.next_eip;
      held_.rep_continues = s.fx.rep_continues;
      return;
    }
    if (!held_.active) {
      held_ = hold(s, iteration, false);
      return;
    }
    const PairLookup p = pair_verdict(*held_.insn, *s.insn);
    const PairVerdict verdict = p.verdict;
    const bool known = p.v_start_known;
    // The pair was remembered when the held instruction last issued, so it is marked.
    if (p.seen) held_.marked = true;
    if (verdict.paired() && !s.fx.rep_continues) {
      const Held v = hold(s, iteration, known);
      issue(held_, &v, verdict, nullptr);
      held_.active = false;
    } else {
      issue(held_, nullptr, verdict, s.insn);
      held_ = hold(s, iteration, known);
    }
  }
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
    // Its start is already marked executed: a mark is never lost, so issue need not set it.
    bool marked = false;
  };
  static Held hold(const Step& s, uint32_t iteration, bool marked) {
    return {s.insn, s.fx.next_eip, s.fx.branch_taken, s.fx.rep_continues, iteration, 1, true,
            marked};
  }
  // can_pair for a (U, V) pair of static instructions, remembered: the verdict depends
  // only on the two instructions, the machine and whether V's start is known, and that
  // only turns from false to true (marks are never lost), so a verdict found with it
  // true stays right and needs no new look at the executed code. A code cache model that
  // evicts marks has to clear this memo with them.
  struct PairMemo {
    const Insn* u = nullptr;
    const Insn* v = nullptr;
    bool v_start_known = false;
    PairVerdict verdict;
  };
  struct PairLookup {
    PairVerdict verdict;
    bool v_start_known;
    bool seen;  // the memo held this pair: U has issued before
  };
  PairLookup pair_verdict(const Insn& u, const Insn& v) {
    // Decoded instructions lie in order, sizeof(Insn) apart: u + 2v gives consecutive
    // pairs consecutive slots.
    const uintptr_t h =
        (reinterpret_cast<uintptr_t>(&u) + 2 * reinterpret_cast<uintptr_t>(&v)) / sizeof(Insn);
    PairMemo& e = pair_memo_[h % kPairMemoSize];
    const bool same = e.u == &u && e.v == &v;
    if (same && e.v_start_known) return {e.verdict, true, true};
    const bool known = executed_.known(v.addr);
    if (!same || known != e.v_start_known) e = {&u, &v, known, can_pair(u, v, known, m_)};
    return {e.verdict, known, same};
  }
  void issue(const Held& u, const Held* v, PairVerdict verdict, const Insn* next);
  void emit(const IssueRecord& r);
  uint16_t branch_penalty(const Held& last, bool in_v);
  // The part of branch_penalty for a slot that ends in a branch or was predicted taken.
  uint16_t resolve_branch(const Held& last, bool in_v, Btb::Prediction p, bool predicted_taken);

  MachineConfig m_;
  Btb btb_;
  ExecutedCode executed_;
  std::vector<IssueListener*> listeners_;
  Held held_;
  static constexpr size_t kPairMemoSize = 256;  // direct-mapped; a loop has far fewer pairs
  std::array<PairMemo, kPairMemoSize> pair_memo_{};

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
