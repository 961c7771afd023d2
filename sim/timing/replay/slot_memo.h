#pragma once
#include <cstdint>

#include "timing/branch_resolver.h"
#include "timing/carried_state.h"
#include "timing/issue_record.h"
#include "timing/replay/charge_memo.h"
#include "timing/slot_member.h"

namespace p5 {

// A slot as it last issued: the same instructions from the same carried state, with the
// same branch outcome and an unchanged prediction, issue the same way again. A loop's
// steady state is made of such repeats, so the pipeline replays them instead of
// recomputing. A slot looks up the BTB once, at the carried key (prev_u_addr), so the
// version of that key's set stands for the prediction: a change elsewhere in the BTB
// (another loop branch's state) leaves the memo good. Slots that change the BTB are not
// remembered: their replay would skip the change.
//
// What a walk of the steady trace reads of every slot comes first, with before's BTB key,
// in one cache line: a loop's memos are many times the size of that part.
struct alignas(64) SlotMemo {
  bool valid = false;
  bool last_taken = false;      // how the slot's last instruction went
  RepPart rep = RepPart::None;  // of U
  int32_t trace_index = -1;     // its place in the steady trace, if it is in it
  Addr last_next_eip = 0;
  uint32_t start_offset = 0;      // of the slot's first clock from the clock before it
  uint32_t advance = 0;           // clocks the slot adds, its stalls included
  uint64_t btb_version = 0;       // of the BTB set of before.prev_u_addr
  uint64_t untold = 0;            // bulk replays not yet passed to the listener
  uint64_t free_fetch_epoch = 0;  // the code epoch its fetches were last found free at
  CarriedState before;            // prev_u_addr first
  CarriedState after;
  SlotRecord record;  // seq, iterations, start and accesses are set at each replay
  ChargeMemo charge;  // of its bulk replays

  // The one test of whether the slot of u (ending in last) issues as remembered, from the
  // carried state s: cheap fields first, the carried state's bytes last.
  bool matches(const CarriedState& s, const BranchResolver& branches, const SlotMember& u,
               const SlotMember& last) const {
    return valid && rep == u.rep && exits_as(last.taken(), last.next_eip) &&
           predicted_alike(branches) && before.same_as(s);
  }
  // Whether the BTB predicts for the slot as it did when it was remembered.
  bool predicted_alike(const BranchResolver& branches) const {
    return btb_version == branches.set_version(before.prev_u_addr);
  }
  // Whether the slot's last instruction went as remembered. Bitwise, not &&: the compiler
  // would otherwise read an Effects' branch_taken and next_eip as one 8-byte load, which
  // the executor's separate narrower stores to them cannot forward, a stall of about a
  // dozen clocks on every replayed slot.
  bool exits_as(bool taken, Addr next_eip) const {
    return ((static_cast<uint32_t>(taken != last_taken)) | (next_eip ^ last_next_eip)) == 0;
  }
  // Whether the fetches of u and v cost nothing: found free at the current code epoch
  // before, or looked up now. A REP's further iterations fetch nothing (microcode).
  bool fetches_free(const MemoryHierarchy& h, const SlotMember& u, const SlotMember* v) {
    if (u.rep == RepPart::Further) return true;
    const uint64_t epoch = MemoryReplay::code_epoch(h);
    if (free_fetch_epoch == epoch) return true;
    if (!MemoryReplay::free_fetch(h, u.insn->addr, u.insn->length)) return false;
    if (v && !MemoryReplay::free_fetch(h, v->insn->addr, v->insn->length)) return false;
    free_fetch_epoch = epoch;
    return true;
  }
  // Remembers the slot just computed: it started start_offset clocks after the clock
  // before it and added `advance`, from `from` to `to`; it is valid only if the BTB did
  // not change.
  void remember(const CarriedState& from, const CarriedState& to, const BranchResolver& branches,
                bool btb_unchanged, const SlotMember& u, const SlotMember& last, uint32_t start,
                uint32_t clocks) {
    valid = btb_unchanged;
    before = from;
    btb_version = branches.set_version(from.prev_u_addr);
    rep = u.rep;
    last_taken = last.taken();
    last_next_eip = last.next_eip;
    start_offset = start;
    advance = clocks;
    free_fetch_epoch = 0;
    after = to;
  }
};

}  // namespace p5
