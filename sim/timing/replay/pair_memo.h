#pragma once
#include <array>
#include <cstdint>
#include <deque>

#include "core/machine_config.h"
#include "timing/executed_code.h"
#include "timing/pairing.h"
#include "timing/replay/slot_memo.h"

namespace p5 {

// can_pair for a (U, V) pair of static instructions, remembered: the verdict depends
// only on the two instructions, the machine and whether V's start is known.
// That only turns from false to true while the code cache keeps its lines, so a verdict
// found with it true stays right without a new look at the executed code. When the code
// cache drops lines, the pipeline forgets them all (forget_all). An entry also holds the
// slot that U issued with this candidate.
struct PairMemo {
  const Insn* u = nullptr;
  const Insn* v = nullptr;
  bool v_start_known = false;
  bool seen = false;  // set by the lookup: U has issued before with this candidate
  PairVerdict verdict;
  SlotMemo slot;
};

class PairMemoTable {
 public:
  PairMemo& lookup(const Insn& u, const Insn& v, ExecutedCode& executed, const MachineConfig& m) {
    PairMemo& e = entry_for(u, v);
    const bool same = e.u == &u && e.v == &v;
    e.seen = same;
    if (same && e.v_start_known) return e;
    const bool known = executed.known(v.addr);
    if (!same || known != e.v_start_known) {
      e.u = &u;
      e.v = &v;
      e.v_start_known = known;
      e.verdict = can_pair(u, v, known, m);
      e.slot.valid = false;
    }
    return e;
  }
  void forget_all() {
    sets_.fill({});
    used_ = 0;
  }

 private:
  // Sets by U's address, so that the instructions of a loop under kSets bytes never
  // compete; two ways, for the two candidates a branch's U meets (taken and not).
  static constexpr size_t kSets = 1024;
  struct Set {
    std::array<PairMemo*, 2> ways{};
    uint8_t victim = 0;  // the way not used last
  };
  // The entry holding (u, v), or the one to take for it: an unused way, else the way not
  // used last.
  PairMemo& entry_for(const Insn& u, const Insn& v) {
    Set& set = sets_[u.addr % kSets];
    for (uint8_t w = 0; w < 2; ++w) {
      PairMemo* e = set.ways[w];
      if (!e || (e->u == &u && e->v == &v)) {
        if (!e) e = set.ways[w] = fresh_entry();
        set.victim = w ^ 1;
        return *e;
      }
    }
    PairMemo& e = *set.ways[set.victim];
    set.victim ^= 1;
    return e;
  }
  // Entries live in the pool, which only grows, so that a memo stays where it is while the
  // steady trace or the bulk teller points at it; forget_all hands them out again.
  PairMemo* fresh_entry() {
    if (used_ == pool_.size()) pool_.emplace_back();
    PairMemo* e = &pool_[used_++];
    *e = PairMemo{};
    return e;
  }
  std::array<Set, kSets> sets_{};
  std::deque<PairMemo> pool_;
  size_t used_ = 0;
};

}  // namespace p5
