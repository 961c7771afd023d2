#include "timing/pipeline.h"

#include <algorithm>

#include "timing/fp_rules.h"
#include "timing/memory_charge.h"
#include "timing/slot_rules.h"

namespace p5 {

Pipeline::Pipeline(const MachineConfig& m) : m_(m), branches_(m), memory_(m) {}

void Pipeline::set_listener(SlotListener* l) {
  listener_ = l;
  auto* bulk = dynamic_cast<BulkSlotListener*>(l);
  teller_.set_listener(bulk);
  bulk_from_ = bulk ? bulk->bulk_from_iteration() : UINT32_MAX;
}

void Pipeline::feed_slot(const Step& s, uint32_t iteration) {
  if (!held_.active) {
    held_.take(s, iteration, false, rep_part_of(s));
    return;
  }
  PairMemo& e = pair_memo_.lookup(*held_.insn, *s.insn, executed_, m_);
  // The pair was remembered when the held instruction last issued, so it is marked.
  if (e.seen) held_.marked = true;
  if (e.verdict.paired() && !s.fx.rep_continues) {
    SlotMember v;
    v.take(s, iteration, e.v_start_known, RepPart::None);  // a REP never pairs
    held_.active = false;
    if (!replay_in_bulk(held_, &v, e.slot))
      issue(held_, &v, e.verdict, nullptr, &e.slot);
    else
      enter_trace_after(e.slot, {&e.slot, held_.insn, s.insn, nullptr}, s, iteration);
    return;
  }
  // A REP candidate that would pair waits instead: that slot is not the memo's.
  SlotMemo* memo = e.verdict.paired() ? nullptr : &e.slot;
  // The held REP's next iteration: the same instruction again, marked by the first.
  const bool further = held_.rep_continues && held_.insn == s.insn;
  if (!memo || !replay_in_bulk(held_, nullptr, *memo)) {
    issue(held_, nullptr, e.verdict, s.insn, memo);
  } else if (!further &&
             enter_trace_after(*memo, {memo, held_.insn, nullptr, s.insn}, s, iteration)) {
    held_.active = false;
    return;
  }
  held_.take(s, iteration, further || e.v_start_known, further ? RepPart::Further : rep_part_of(s));
}

void Pipeline::finish() {
  if (trace_.walking()) leave_trace();
  if (held_.active) {
    issue(held_, nullptr, PairVerdict{PairRule::NoNext}, nullptr, nullptr);
    held_.active = false;
  }
  teller_.finish();
}

void Pipeline::compute_slot(const SlotMember& u, const SlotMember* v, PairVerdict verdict,
                            const Insn* next, SlotMemo* memo) {
  if (!replay_slots_ || (memo && trace_.keeps(*memo))) memo = nullptr;
  before_memo_changes(memo);
  SlotRecord r;
  r.seq = seq_;
  r.u = u.insn;
  r.v = v ? v->insn : nullptr;
  r.u_iteration = u.iteration;
  r.v_iteration = v ? v->iteration : u.iteration;
  r.verdict = verdict;
  r.next = next;
  r.rep = u.rep;
  const CarriedState before = state_;
  const uint64_t btb_before = branches_.version();
  const Cycle begin = now_;
  const SlotTiming t = time_slot(u, v, now_, state_, branches_, m_, r);
  if (memo) memo->record = r;  // the slot without its memory stalls, which are not carried
  const uint32_t memory_clocks = charge_slot_memory(memory_, m_, u, v, t.start, r);
  emit(r);
  advance(v != nullptr, t.start + t.length + memory_clocks, nullptr);
  // A slot that loads the FP control word is not remembered: its precision is the step's.
  const bool replayable = branches_.version() == btb_before && !sets_fp_precision(*u.insn);
  if (memo)
    memo->remember(before, state_, branches_, replayable, u, v ? *v : u,
                   static_cast<uint32_t>(t.start - begin),
                   static_cast<uint32_t>(t.start + t.length - begin));
}

uint32_t Pipeline::emit_with_memory(const SlotMember& u, const SlotMember* v, SlotRecord& r) {
  const uint16_t ex_clocks = r.ex_clocks;
  const uint8_t stall_count = r.stall_count;
  const uint32_t clocks = charge_slot_memory(memory_, m_, u, v, r.start, r);
  emit(r);
  r.ex_clocks = ex_clocks;
  std::fill(r.stalls.begin() + stall_count, r.stalls.begin() + r.stall_count, StallEntry{});
  r.stall_count = stall_count;
  r.l1_misses[0] = r.l1_misses[1] = 0;
  return clocks;
}

// The code cache dropped lines: their instructions lose their length marks, and the
// remembered pair verdicts, which assumed those marks, go too.
void Pipeline::forget_dropped_code() {
  teller_.tell_repeats();
  trace_.clear();
  trace_.stop_recording();
  for (Addr line : memory_.take_dropped_code_lines()) executed_.forget(line, m_.line_bytes);
  pair_memo_.forget_all();
}

bool Pipeline::enter_trace_after(SlotMemo& memo, const TraceSlot& slot, const Step& s,
                                 uint32_t iteration) {
  const uint64_t epoch = MemoryReplay::code_epoch(memory_);
  if (!trace_.holds(memo, epoch) && !trace_.record(slot, epoch)) return false;
  const size_t pos = trace_.position_after(memo);
  if (slot.next && (s.fx.rep_continues || trace_.at(pos).u != s.insn)) return false;
  trace_.enter(pos, iteration, slot.next ? &s : nullptr);
  held_.step = &s;  // next_step's other buffer is then free
  return true;
}

uint32_t Pipeline::charge_trace_slot(SlotMemo& memo, const Step& u, const Step* v) {
  SlotMember hu, hv;
  hu.take(u, trace_.iteration(), true, RepPart::None);  // a trace holds no REP
  if (v) hv.take(*v, trace_.iteration(), true, RepPart::None);
  // The trace's fetches are free.
  return memo.charge.charge(memory_, m_, teller_.listener(), hu, v ? &hv : nullptr,
                            now_ + memo.start_offset, true);
}

void Pipeline::leave_trace() {
  if (const SlotMemo* last = trace_.last_issued()) state_ = last->after;
  const Step* u = trace_.u();
  const uint32_t iteration = trace_.iteration();
  trace_.leave();
  if (u) held_.take(*u, iteration, true, rep_part_of(*u));
}

}  // namespace p5
