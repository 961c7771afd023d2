#pragma once
#include <array>
#include <cstdint>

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
    // Decoded instructions usually lie in order, sizeof(Insn) apart: u + 2v then gives
    // consecutive pairs consecutive entries. Any layout is correct, only slower.
    const uintptr_t h =
        (reinterpret_cast<uintptr_t>(&u) + 2 * reinterpret_cast<uintptr_t>(&v)) / sizeof(Insn);
    PairMemo& e = entries_[h % kSize];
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
    for (PairMemo& e : entries_) e = PairMemo{};
  }

 private:
  static constexpr size_t kSize = 256;  // direct-mapped; a loop has far fewer pairs
  std::array<PairMemo, kSize> entries_{};
};

}  // namespace p5
