#include "timing/pipeline.h"

#include <algorithm>

namespace p5 {
namespace {

// Clocks of a pair by the cycle classes of its members (4.2; rows U, columns V).
constexpr uint8_t kPairClocks[3][3] = {{1, 2, 3}, {2, 2, 3}, {3, 4, 5}};

uint16_t clocks_of(const Insn& in, uint32_t repeats) {
  return static_cast<uint16_t>(in.clocks + (in.clocks_per_repeat ? in.clocks_per_repeat * repeats : 0));
}

bool conditional(const Insn& in) {
  switch (in.op) {
    case Op::Jcc: case Op::Loop: case Op::Loope: case Op::Loopne: case Op::Jecxz: return true;
    default: return false;
  }
}

}  // namespace

// Executed code is tracked per byte, not per code-cache line: the length marks that let
// D1 find the start of a V candidate exist only for instructions that have executed
// before, so on a first run nothing pairs after a multi-byte instruction even within a
// line that has started executing (3.13).
Pipeline::Pipeline(const MachineConfig& m) : m_(m), btb_(m) {}

void Pipeline::finish() {
  if (!held_.active) return;
  issue(held_, nullptr, PairVerdict{PairRule::NoNext}, nullptr);
  held_.active = false;
}

void Pipeline::emit(const IssueRecord& r) {
  for (IssueListener* l : listeners_) l->on_issue(r);
}

// Prediction and BTB update for the branch that ends a slot, or the misapplied-entry check
// for a slot without one (8.3, 8.5-8.7, 8.9-8.11). Returns the penalty clocks. Inline in
// issue, its only caller, for the common slot that neither ends in a branch nor hits.
inline uint16_t Pipeline::branch_penalty(const Held& last, bool in_v) {
  if (m_.perfect_btb || !have_prev_slot_) return 0;
  const Btb::Prediction p = btb_.lookup(prev_u_addr_);
  // While a misprediction flushes the pipeline the next branch cannot load its target.
  const bool predicted_taken = p.taken && !prev_mispredicted_;
  if (!last.insn->is_branch && !predicted_taken) return 0;  // most slots: nothing to resolve
  return resolve_branch(last, in_v, p, predicted_taken);
}

uint16_t Pipeline::resolve_branch(const Held& last, bool in_v, Btb::Prediction p,
                                  bool predicted_taken) {
  const Insn& in = *last.insn;
  if (!in.is_branch) {
    btb_.weaken(prev_u_addr_);
    flush_reason_ = StallReason::Misapplied;
    flush_culprit_ = &in;
    return m_.misapplied_penalty;
  }
  const bool taken = last.taken;
  const Addr target = last.next_eip;
  // A jump to the immediately following address never gets an entry and is therefore
  // always mispredicted (8.9).
  const bool to_next = taken && target == in.addr + in.length;
  const bool wrong = to_next || predicted_taken != taken || (taken && p.target != target);
  if (!to_next) btb_.update(prev_u_addr_, taken, target);
  if (!wrong) return 0;
  flush_reason_ = StallReason::Mispredict;
  flush_culprit_ = &in;
  if (!conditional(in)) return m_.other_mispredict;
  return in_v ? m_.jcc_mispredict_v : m_.jcc_mispredict_u;
}

void Pipeline::issue(const Held& u, const Held* v, PairVerdict verdict, const Insn* next) {
  const Insn& ui = *u.insn;
  const Insn* vi = v ? v->insn : nullptr;
  IssueRecord ur;
  ur.seq = seq_++;
  ur.insn = &ui;
  ur.iteration = u.iteration;
  ur.verdict = verdict;
  ur.next = next;
  ur.repeats = u.repeats;

  Cycle start = now_;
  uint16_t agi = 0;
  if (flush_) [[unlikely]] {
    // AGI is hidden by a flush, which refills D2 anyway.
    ur.add_stall(flush_reason_, flush_, kNoGpr, flush_culprit_);
    start += flush_;
  } else if (m_.agi) {
    RegSet uses = ui.agi_uses;
    if (vi) uses |= vi->agi_uses;
    const uint8_t agi_gpr = (uses & prev_writes_).first_gpr();
    if (agi_gpr != kNoGpr) {
      agi = m_.agi_clocks;
      ur.add_stall(StallReason::Agi, agi, agi_gpr);
    }
  }
  // Prefix decode clocks, partly hidden by earlier multi-cycle work (7.2); prefix decode
  // and an AGI overlap (6.7).
  uint16_t prefix = static_cast<uint16_t>(ui.decode_prefixes * m_.prefix_clocks);
  if (prefix && shadow_slots_left_ > 0) {
    const uint16_t hidden = std::min(prefix, shadow_credit_);
    prefix = static_cast<uint16_t>(prefix - hidden);
    shadow_credit_ = static_cast<uint16_t>(shadow_credit_ - hidden);
  }
  const uint16_t front = std::max(agi, prefix);
  ur.add_stall(StallReason::Prefix, static_cast<uint16_t>(front - agi));
  start += front;

  const uint16_t u_clocks = clocks_of(ui, u.repeats);
  const uint16_t v_clocks = vi ? clocks_of(*vi, 1) : 0;
  const uint16_t slowest = std::max(u_clocks, v_clocks);
  uint16_t length = slowest;
  if (vi)
    length = std::max<uint16_t>(
        slowest, kPairClocks[static_cast<int>(ui.cycle_class)][static_cast<int>(vi->cycle_class)]);
  ur.add_stall(StallReason::MultiCycle, static_cast<uint16_t>(slowest - 1));
  ur.add_stall(StallReason::ImperfectPair, static_cast<uint16_t>(length - slowest));
  ur.cycle = start;
  ur.cycles = length;

  flush_ = branch_penalty(v ? *v : u, v != nullptr);
  const bool mispredicted = flush_ > 0 && flush_reason_ == StallReason::Mispredict;
  if (vi) {
    IssueRecord vr;
    vr.seq = seq_++;
    vr.insn = vi;
    vr.iteration = v->iteration;
    vr.cycle = start;
    vr.cycles = length;
    vr.pipe = Pipe::V;
    vr.partner = static_cast<int64_t>(ur.seq);
    vr.verdict = PairVerdict{PairRule::Paired};
    vr.mispredicted = mispredicted;
    ur.partner = static_cast<int64_t>(vr.seq);
    emit(ur);
    emit(vr);
  } else {
    ur.mispredicted = mispredicted;
    emit(ur);
  }

  now_ = start + length;
  ++slots_;
  prev_mispredicted_ = mispredicted;
  prev_writes_ = ui.agi_writes;
  if (vi) prev_writes_ |= vi->agi_writes;
  const uint16_t credit = static_cast<uint16_t>(length - 1 + agi);
  if (credit > 0) {
    shadow_credit_ = credit;
    shadow_slots_left_ = m_.prefix_shadow_slots;
  } else if (shadow_slots_left_ > 0 && --shadow_slots_left_ == 0) {
    shadow_credit_ = 0;
  }
  if (!u.marked) executed_.mark(ui.addr);
  if (vi && !v->marked) executed_.mark(vi->addr);
  prev_u_addr_ = ui.addr;
  have_prev_slot_ = true;
}

}  // namespace p5
