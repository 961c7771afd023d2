#include "timing/branch_resolver.h"

namespace p5 {

uint16_t BranchResolver::resolve(CarriedState& s, const SlotMember& last, bool in_v,
                                 Btb::Prediction p, bool predicted_taken) {
  const Insn& in = *last.insn;
  if (!in.is_branch) {
    btb_.weaken(s.prev_u_addr);
    s.flush_reason = StallReason::Misapplied;
    s.flush_culprit = &in;
    return m_.misapplied_penalty;
  }
  const bool taken = last.taken();
  const Addr target = last.next_eip;
  // A jump to the immediately following address never gets an entry and is therefore
  // always mispredicted (8.9).
  const bool to_next = taken && target == in.addr + in.length;
  const bool wrong = to_next || predicted_taken != taken || (taken && p.target != target);
  if (!to_next) btb_.update(s.prev_u_addr, taken, target);
  if (!wrong) return 0;
  s.flush_reason = StallReason::Mispredict;
  s.flush_culprit = &in;
  if (!has_trait(in.op, OpTrait::CondBranch)) return m_.other_mispredict;
  return in_v ? m_.jcc_mispredict_v : m_.jcc_mispredict_u;
}

}  // namespace p5
