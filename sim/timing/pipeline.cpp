#include "timing/pipeline.h"

#include <algorithm>

#include "timing/pairing.h"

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

void Pipeline::feed(const Step& s, uint32_t iteration) {
  if (held_.active && held_.insn == s.insn && held_.rep_continues) {
    ++held_.repeats;  // the next iteration of a REP string instruction
    held_.next_eip = s.fx.next_eip;
    held_.rep_continues = s.fx.rep_continues;
    return;
  }
  if (!held_.active) {
    held_ = hold(s, iteration);
    return;
  }
  const PairVerdict verdict = can_pair(*held_.insn, *s.insn, executed_.known(s.insn->addr), m_);
  if (verdict.paired() && !s.fx.rep_continues) {
    const Held v = hold(s, iteration);
    issue(held_, &v, verdict, nullptr);
    held_.active = false;
  } else {
    issue(held_, nullptr, verdict, s.insn);
    held_ = hold(s, iteration);
  }
}

void Pipeline::finish() {
  if (!held_.active) return;
  issue(held_, nullptr, PairVerdict{PairRule::NoNext}, nullptr);
  held_.active = false;
}

void Pipeline::emit(const IssueRecord& r) {
  for (IssueListener* l : listeners_) l->on_issue(r);
}

// Prediction and BTB update for the branch that ends a slot, or the misapplied-entry check
// for a slot without one (8.3, 8.5-8.7, 8.9-8.11). Returns the penalty clocks.
uint16_t Pipeline::branch_penalty(const Held& last, bool in_v) {
  if (m_.perfect_btb || !have_prev_slot_) return 0;
  const Insn& in = *last.insn;
  const Btb::Prediction p = btb_.lookup(prev_u_addr_);
  // While a misprediction flushes the pipeline the next branch cannot load its target.
  const bool predicted_taken = p.taken && !prev_mispredicted_;
  if (!in.is_branch) {
    if (!predicted_taken) return 0;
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
  ur.pipe = Pipe::U;
  ur.verdict = verdict;
  ur.next = next;
  ur.repeats = u.repeats;

  Cycle start = now_;
  if (flush_) {
    ur.add_stall(flush_reason_, flush_, kNoGpr, flush_culprit_);
    start += flush_;
  }
  // AGI: hidden by a flush, which refills D2 anyway.
  uint16_t agi = 0;
  uint8_t agi_gpr = kNoGpr;
  if (m_.agi && !flush_) {
    RegSet uses = ui.agi_uses;
    if (vi) uses |= vi->agi_uses;
    agi_gpr = (uses & prev_writes_).first_gpr();
    if (agi_gpr != kNoGpr) agi = m_.agi_clocks;
  }
  // Prefix decode clocks, partly hidden by earlier multi-cycle work (7.2); prefix decode
  // and an AGI overlap (6.7).
  uint16_t prefix = static_cast<uint16_t>(ui.decode_prefixes * m_.prefix_clocks);
  if (shadow_slots_left_ > 0) {
    const uint16_t hidden = std::min(prefix, shadow_credit_);
    prefix = static_cast<uint16_t>(prefix - hidden);
    shadow_credit_ = static_cast<uint16_t>(shadow_credit_ - hidden);
  }
  const uint16_t front = std::max(agi, prefix);
  ur.add_stall(StallReason::Agi, agi, agi_gpr);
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
  ur.mispredicted = flush_ > 0 && flush_reason_ == StallReason::Mispredict && !vi;

  IssueRecord vr;  // filled only for a pair
  if (vi) {
    vr.seq = seq_++;
    vr.insn = vi;
    vr.iteration = v->iteration;
    vr.cycle = start;
    vr.cycles = length;
    vr.pipe = Pipe::V;
    vr.partner = static_cast<int64_t>(ur.seq);
    vr.verdict = PairVerdict{PairRule::Paired};
    vr.mispredicted = flush_ > 0 && flush_reason_ == StallReason::Mispredict;
    ur.partner = static_cast<int64_t>(vr.seq);
  }
  emit(ur);
  if (vi) emit(vr);

  now_ = start + length;
  ++slots_;
  prev_mispredicted_ = flush_ > 0 && flush_reason_ == StallReason::Mispredict;
  prev_writes_ = ui.agi_writes;
  if (vi) prev_writes_ |= vi->agi_writes;
  const uint16_t credit = static_cast<uint16_t>(length - 1 + agi);
  if (credit > 0) {
    shadow_credit_ = credit;
    shadow_slots_left_ = m_.prefix_shadow_slots;
  } else if (shadow_slots_left_ > 0 && --shadow_slots_left_ == 0) {
    shadow_credit_ = 0;
  }
  executed_.mark(ui.addr);
  if (vi) executed_.mark(vi->addr);
  prev_u_addr_ = ui.addr;
  have_prev_slot_ = true;
}

}  // namespace p5
