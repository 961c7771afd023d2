#include "timing/pipeline.h"

#include <algorithm>

namespace p5 {
namespace {

// Clocks of a pair by the cycle classes of its members (4.2; rows U, columns V).
constexpr uint8_t kPairClocks[3][3] = {{1, 2, 3}, {2, 2, 3}, {3, 4, 5}};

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
Pipeline::Pipeline(const MachineConfig& m) : m_(m), btb_(m), memory_(m) {}

void Pipeline::finish() {
  if (in_trace_) leave_trace();
  if (held_.active) {
    issue(held_, nullptr, PairVerdict{PairRule::NoNext}, nullptr, nullptr);
    held_.active = false;
  }
  tell_repeats();
  if (progress_untold_) tell_progress();
}

bool Pipeline::record(const TraceSlot& slot) {
  if (slot.memo->rep != RepPart::None) {
    recording_.clear();
    return false;
  }
  if (recording_.empty() || recording_.front().memo != slot.memo) {
    if (recording_.size() == kMaxTraceSlots) recording_.clear();
    recording_.push_back(slot);
    return false;
  }
  // The cycle is closed: every slot of it was fetched free at the current epoch, and each
  // memo is in it once.
  clear_trace();
  const uint64_t epoch = memory_.code_epoch();
  for (size_t i = 0; i < recording_.size(); ++i) {
    SlotMemo& memo = *recording_[i].memo;
    if (memo.free_fetch_epoch != epoch || memo.trace_index >= 0) {
      clear_trace();
      recording_.clear();
      return false;
    }
    memo.trace_index = static_cast<int32_t>(i);
    trace_.push_back(recording_[i]);
  }
  trace_epoch_ = epoch;
  recording_.clear();
  return true;
}

void Pipeline::clear_trace() {
  for (const TraceSlot& t : trace_) t.memo->trace_index = -1;
  trace_.clear();
}

void Pipeline::tell_repeats() {
  for (SlotMemo* memo : untold_memos_) {
    listener_->on_repeats(memo->record, memo->untold);
    memo->untold = 0;
    tell_charges(memo->charge);
  }
  untold_memos_.clear();
}

// Prediction and BTB update for the branch that ends a slot, or the misapplied-entry check
// for a slot without one (8.3, 8.5-8.7, 8.9-8.11). Returns the penalty clocks. Inline in
// issue, its only caller, for the common slot that neither ends in a branch nor hits.
inline uint16_t Pipeline::branch_penalty(const Held& last, bool in_v) {
  if (m_.perfect_btb || !state_.have_prev_slot) return 0;
  const Btb::Prediction p = btb_.lookup(state_.prev_u_addr);
  // While a misprediction flushes the pipeline the next branch cannot load its target.
  const bool predicted_taken = p.taken && !state_.prev_mispredicted;
  if (!last.insn->is_branch && !predicted_taken) return 0;  // most slots: nothing to resolve
  return resolve_branch(last, in_v, p, predicted_taken);
}

uint16_t Pipeline::resolve_branch(const Held& last, bool in_v, Btb::Prediction p,
                                  bool predicted_taken) {
  const Insn& in = *last.insn;
  if (!in.is_branch) {
    btb_.weaken(state_.prev_u_addr);
    state_.flush_reason = StallReason::Misapplied;
    state_.flush_culprit = &in;
    return m_.misapplied_penalty;
  }
  const bool taken = last.taken();
  const Addr target = last.next_eip;
  // A jump to the immediately following address never gets an entry and is therefore
  // always mispredicted (8.9).
  const bool to_next = taken && target == in.addr + in.length;
  const bool wrong = to_next || predicted_taken != taken || (taken && p.target != target);
  if (!to_next) btb_.update(state_.prev_u_addr, taken, target);
  if (!wrong) return 0;
  state_.flush_reason = StallReason::Mispredict;
  state_.flush_culprit = &in;
  if (!conditional(in)) return m_.other_mispredict;
  return in_v ? m_.jcc_mispredict_v : m_.jcc_mispredict_u;
}

void Pipeline::compute_slot(const Held& u, const Held* v, PairVerdict verdict, const Insn* next,
                            SlotMemo* memo) {
  if (!replay_slots_) memo = nullptr;
  if (memo && memo->untold) tell_repeats();
  // Its charge was of the slot as it was: the pair may be another now.
  if (memo) memo->charge.valid = false;
  // A memo changes: the trace may hold it.
  clear_trace();
  recording_.clear();
  const Insn& ui = *u.insn;
  const Insn* vi = v ? v->insn : nullptr;

  SlotRecord r;
  r.seq = seq_;
  r.u = &ui;
  r.v = vi;
  r.u_iteration = u.iteration;
  r.v_iteration = v ? v->iteration : u.iteration;
  r.verdict = verdict;
  r.next = next;
  r.rep = u.rep;
  const CarriedState before = state_;
  const uint64_t btb_before = btb_.version();
  // A REP's further iterations run from microcode: they neither decode nor fetch, compute
  // no address in D2 and look nothing up in the BTB, and they leave the carried state to
  // the instruction after the REP as its first iteration left it.
  const bool further = u.rep == RepPart::Further;

  Cycle start = now_;
  uint16_t agi = 0;
  if (!further && state_.flush) {
    // AGI is hidden by a flush, which refills D2 anyway.
    r.add_stall(state_.flush_reason, state_.flush, kNoGpr, state_.flush_culprit);
    start += state_.flush;
  } else if (!further && m_.agi) {
    RegSet uses = ui.agi_uses;
    if (vi) uses |= vi->agi_uses;
    const uint8_t agi_gpr = (uses & state_.prev_writes).first_gpr();
    if (agi_gpr != kNoGpr) {
      agi = m_.agi_clocks;
      r.add_stall(StallReason::Agi, agi, agi_gpr);
    }
  }
  // Prefix decode clocks, partly hidden by earlier multi-cycle work (7.2); prefix decode
  // and an AGI overlap (6.7).
  uint16_t prefix = further ? 0 : static_cast<uint16_t>(ui.decode_prefixes * m_.prefix_clocks);
  if (prefix && state_.shadow_slots_left > 0) {
    const uint16_t hidden = std::min(prefix, state_.shadow_credit);
    prefix = static_cast<uint16_t>(prefix - hidden);
    state_.shadow_credit = static_cast<uint16_t>(state_.shadow_credit - hidden);
  }
  const uint16_t front = std::max(agi, prefix);
  r.add_stall(StallReason::Prefix, static_cast<uint16_t>(front - agi));
  start += front;

  const uint16_t u_clocks = m_.single_clock_ex ? 1 : ex_clocks(ui, u.rep);
  const uint16_t v_clocks = vi ? (m_.single_clock_ex ? 1 : ex_clocks(*vi, RepPart::None)) : 0;
  const uint16_t slowest = std::max(u_clocks, v_clocks);
  uint16_t length = slowest;
  if (vi && !m_.single_clock_ex)
    length = std::max<uint16_t>(
        slowest, kPairClocks[static_cast<int>(ui.cycle_class)][static_cast<int>(vi->cycle_class)]);
  r.add_stall(StallReason::MultiCycle, static_cast<uint16_t>(slowest - 1));
  r.add_stall(StallReason::ImperfectPair, static_cast<uint16_t>(length - slowest));
  r.cycle = start;
  r.cycles = length;

  if (!further) state_.flush = branch_penalty(v ? *v : u, v != nullptr);
  const bool mispredicted = !further && state_.flush > 0 && state_.flush_reason == StallReason::Mispredict;
  r.mispredicted = mispredicted;
  r.accesses[0] = u.access_count();
  r.accesses[1] = v ? v->access_count() : 0;
  if (memo) memo->record = r;  // the slot without its memory stalls, which are not carried
  const uint32_t memory_clocks = charge_memory(u, v, start, r);
  emit(r);

  const Cycle begin = now_;
  now_ = start + length + memory_clocks;
  seq_ += vi ? 2 : 1;
  ++slots_;
  if (!further) {
    state_.prev_mispredicted = mispredicted;
    state_.prev_writes = ui.agi_writes;
    if (vi) state_.prev_writes |= vi->agi_writes;
    const uint16_t credit = static_cast<uint16_t>(length - 1 + agi);
    if (credit > 0) {
      state_.shadow_credit = credit;
      state_.shadow_slots_left = m_.prefix_shadow_slots;
    } else if (state_.shadow_slots_left > 0 && --state_.shadow_slots_left == 0) {
      state_.shadow_credit = 0;
    }
    state_.prev_u_addr = ui.addr;
    state_.have_prev_slot = true;
  }

  if (!memo) return;
  const Held& last = v ? *v : u;
  memo->valid = btb_.version() == btb_before;
  memo->before = before;
  memo->btb_version = btb_.set_version(before.prev_u_addr);
  memo->rep = u.rep;
  memo->last_taken = last.taken();
  memo->last_next_eip = last.next_eip;
  memo->start_offset = static_cast<uint32_t>(start - begin);
  memo->advance = static_cast<uint32_t>(start + length - begin);
  memo->free_fetch_epoch = 0;
  memo->after = state_;
}

uint32_t Pipeline::charge_memory(const Held& u, const Held* v, Cycle start, SlotRecord& r) {
  const auto fetch_u = u.rep == RepPart::Further ? MemoryHierarchy::FetchCost{}
                                                 : memory_.fetch(u.insn->addr, u.insn->length, start);
  uint32_t icache = fetch_u.icache, smc = fetch_u.smc;
  if (v) {
    const auto fetch_v = memory_.fetch(v->insn->addr, v->insn->length, start + icache + smc);
    icache += fetch_v.icache;
    smc += fetch_v.smc;
  }
  r.add_stall(StallReason::Icache, static_cast<uint16_t>(icache), kNoGpr, r.u);
  r.add_stall(StallReason::Smc, static_cast<uint16_t>(smc), kNoGpr, r.u);
  const uint32_t fetch = icache + smc;
  // U's accesses first, then V's: the pipes run in lockstep.
  Cycle t = start + fetch;
  const Held* members[2] = {&u, v};
  for (size_t k = 0; k < 2; ++k) {
    r.accesses[k] = r.l1_misses[k] = 0;
    if (!members[k]) continue;
    const Held& h = *members[k];
    uint32_t dcache = 0, write_buffer = 0, misaligned = 0;
    for (uint8_t i = 0; i < h.access_count(); ++i) {
      const auto d = memory_.data_access(h.access(i), t, h.wrote_code());
      dcache += d.dcache;
      write_buffer += d.write_buffer;
      misaligned += d.misaligned;
      if (!d.l1_hit) ++r.l1_misses[k];
      t += d.dcache + d.write_buffer + d.misaligned;
    }
    r.accesses[k] = h.access_count();
    r.add_stall(StallReason::Dcache, static_cast<uint16_t>(dcache), kNoGpr, h.insn);
    r.add_stall(StallReason::WriteBuffer, static_cast<uint16_t>(write_buffer), kNoGpr, h.insn);
    r.add_stall(StallReason::Misaligned, static_cast<uint16_t>(misaligned), kNoGpr, h.insn);
  }
  if (v ? bank_conflict(u.step->fx, v->step->fx) : rep_bank_conflict(u)) {
    r.add_stall(StallReason::Bank, m_.bank_conflict_clocks, kNoGpr, v ? r.v : r.u);
    t += m_.bank_conflict_clocks;
  }
  const uint32_t data = static_cast<uint32_t>(t - start) - fetch;
  r.cycle += fetch;
  r.cycles = static_cast<uint16_t>(r.cycles + data);
  return fetch + data;
}

uint32_t Pipeline::memory_in_bulk(const Held& u, const Held* v, SlotMemo& memo, bool fetch_free) {
  const Cycle start = now_ + memo.start_offset;
  ChargeMemo& c = memo.charge;
  SortedAccesses p;
  const bool plain = fetch_free && sort_accesses(u, v, p);
  const MemoryHierarchy::WriteQueue queue = plain ? memory_.write_queue(start) : MemoryHierarchy::WriteQueue{};
  if (plain && c.valid && c.misses == p.misses && c.bank_conflict == p.bank_conflict && c.before == queue) {
    memory_.count_free_accesses(p.free_reads(), p.free_writes);
    memory_.count_plain_write_misses(p.miss_count);
    memory_.set_write_queue(start, c.after);
    ++c.untold;
    return c.clocks;
  }
  tell_charges(c);
  SlotRecord& m = c.stalls;
  m.u = u.insn;
  m.v = v ? v->insn : nullptr;
  m.u_iteration = u.iteration;
  m.v_iteration = v ? v->iteration : u.iteration;
  m.stall_count = 0;
  m.cycle = 0;
  m.cycles = 0;
  c.clocks = charge_memory(u, v, start, m);
  c.untold = 1;
  c.valid = plain;
  if (plain) {
    c.misses = p.misses;
    c.bank_conflict = p.bank_conflict;
    c.before = queue;
    c.after = memory_.write_queue(start);
  }
  return c.clocks;
}

// The code cache dropped lines: their instructions lose their length marks, and the
// remembered pair verdicts, which assumed those marks, go too.
void Pipeline::forget_dropped_code() {
  tell_repeats();
  clear_trace();
  recording_.clear();
  for (Addr line : memory_.take_dropped_code_lines()) executed_.forget(line, m_.line_bytes);
  for (PairMemo& e : pair_memo_) e = PairMemo{};
}

}  // namespace p5
