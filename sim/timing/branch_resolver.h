#pragma once
#include <cstdint>

#include "core/machine_config.h"
#include "timing/btb.h"
#include "timing/carried_state.h"
#include "timing/slot_member.h"

namespace p5 {

// Models: how the branch that ends a slot resolves (P5-TIMING.md 8.3, 8.5-8.7, 8.9-8.11):
// the BTB lookup at the carried key (the U address of the slot before), the update of the
// entry, the mispredict penalties (a Jcc or LOOP-family branch: 3 clocks in U, 4 in V;
// other branches 4), the misapplied entry that predicts a jump where there is none, the
// jump to the next address that never gets an entry, and a misprediction's flush keeping
// the next branch from loading its target (8.6). The penalty becomes the carried flush
// that delays the next slot.
// Does not model: the BTB's tight-loop forwarding (8.4), the Pentium MMX's predictor (8, PMMX).
class BranchResolver {
 public:
  explicit BranchResolver(const MachineConfig& m) : m_(m), btb_(m) {}

  // The penalty clocks the slot whose last member is `last` (in V when in_v) leaves for
  // the next slot; sets the flush's reason and culprit in s when there is one. Inline, for
  // the common slot that neither ends in a branch nor hits.
  uint16_t penalty(CarriedState& s, const SlotMember& last, bool in_v) {
    if (m_.perfect_btb || !s.have_prev_slot) return 0;
    const Btb::Prediction p = btb_.lookup(s.prev_u_addr);
    // While a misprediction flushes the pipeline the next branch cannot load its target.
    const bool predicted_taken = p.taken && !s.prev_mispredicted;
    if (!last.insn->is_branch && !predicted_taken) return 0;  // most slots: nothing to resolve
    return resolve(s, last, in_v, p, predicted_taken);
  }
  // Equal versions mean an equal BTB; equal set versions an equal prediction for the key.
  uint64_t version() const { return btb_.version(); }
  uint64_t set_version(Addr key) const { return btb_.set_version(key); }

 private:
  uint16_t resolve(CarriedState& s, const SlotMember& last, bool in_v, Btb::Prediction p,
                   bool predicted_taken);

  MachineConfig m_;
  Btb btb_;
};

}  // namespace p5
