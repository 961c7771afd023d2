#pragma once
#include <array>
#include <cstdint>

#include "core/machine_config.h"
#include "exec/executor.h"
#include "timing/bank.h"
#include "timing/branch_resolver.h"
#include "timing/carried_state.h"
#include "timing/executed_code.h"
#include "timing/issue_record.h"
#include "timing/memory_hierarchy.h"
#include "timing/pairing.h"
#include "timing/replay/bulk_teller.h"
#include "timing/replay/pair_memo.h"
#include "timing/replay/steady_trace.h"
#include "timing/slot_member.h"

namespace p5 {

// The only owner of the clock, and the orchestrator of the timing units: takes executed
// steps in program order, holds one back as the U candidate until the next shows whether
// it pairs (pairing.h), issues each slot and emits one SlotRecord per slot
// (P5-TIMING.md 1, 3, 16). A slot is timed by the slot rules (slot_rules.h) and charged by
// the memory hierarchy (memory_charge.h), or, when it repeats a remembered one, replayed
// (replay/): from its memo, in bulk for a bulk listener, or along the steady trace. Every
// way ends in advance().
class Pipeline {
 public:
  explicit Pipeline(const MachineConfig& m);

  // The one listener of the slots (none: nobody listens); a BulkSlotListener also takes
  // the steady state's slots in bulk.
  void set_listener(SlotListener* l);
  // Off: no slot is remembered, so every slot is computed from the rules (see SlotMemo).
  void set_replay_slots(bool on) { replay_slots_ = on; }
  // The step to execute into before the next feed: the pipeline holds the last one back
  // as the U candidate, so it may not be overwritten (it is not copied).
  Step& next_step() { return held_.step == &steps_[0] ? steps_[1] : steps_[0]; }
  // Takes the step filled through next_step(). Inline: called once per executed
  // instruction, and in a loop's steady state most steps only follow the trace.
  void feed(const Step& s, uint32_t iteration) {
    if (trace_.walking() && feed_trace(s, iteration)) [[likely]]
      return;
    feed_slot(s, iteration);
  }
  // Issues the held step, if any.
  void finish();

  // Clocks so far: the end of the last issued slot plus any branch penalty pending.
  const Cycle& now() const { return now_; }
  uint64_t slots() const { return slots_; }
  const MemoryHierarchy& memory() const { return memory_; }

 private:
  // feed off the trace: holds the step, or issues the held one (alone or paired with it).
  // Out of line, so that the trace's path stays small where the caller's loop inlines it.
  [[gnu::noinline]] void feed_slot(const Step& s, uint32_t iteration);
  // Issues the held U alone or with v as its V; memo, when given, is the slot this pair
  // of instructions last issued as.
  void issue(const SlotMember& u, const SlotMember* v, PairVerdict verdict, const Insn* next,
             SlotMemo* memo) {
    trace_.stop_recording();  // the bulk slots in a row end here
    if (!u.marked) executed_.mark(u.insn->addr);
    if (v && !v->marked) executed_.mark(v->insn->addr);
    if (memo && memo->matches(state_, branches_, u, v ? *v : u))
      replay(u, v, *memo);
    else
      compute_slot(u, v, verdict, next, memo);
    slot_done();
  }
  // Issues a slot from the rules, and remembers it in memo when given.
  void compute_slot(const SlotMember& u, const SlotMember* v, PairVerdict verdict, const Insn* next,
                    SlotMemo* memo);
  // Issues a slot as its memo says, emitting the memo's record, plus the memory charge.
  void replay(const SlotMember& u, const SlotMember* v, SlotMemo& memo) {
    SlotRecord& r = memo.record;
    r.seq = seq_;
    r.u_iteration = u.iteration;
    r.v_iteration = v ? v->iteration : u.iteration;
    r.start = now_ + memo.start_offset;
    uint32_t memory_clocks = 0;
    if (memo.fetches_free(memory_, u, v) && data_free(u, v)) [[likely]]
      emit(r);
    else
      memory_clocks = emit_with_memory(u, v, r);
    advance(v != nullptr, now_ + memo.advance + memory_clocks, &memo.after);
  }
  // The common slot's data: its accesses free (they are then counted) and no bank
  // conflict, so that with free fetches the memory model charges it nothing.
  bool data_free(const SlotMember& u, const SlotMember* v) {
    return !rep_bank_conflict(u) && count_if_free(memory_, u.step->fx, v ? &v->step->fx : nullptr);
  }
  // Emits a memo's record with the memory stalls, then takes them out again, which costs
  // less than a copy of the record: they are not carried. The record holds no memory
  // stall (it is kept before the charge), so the charge only appends entries. Returns the
  // memory clocks.
  uint32_t emit_with_memory(const SlotMember& u, const SlotMember* v, SlotRecord& r);
  // The common slot of a loop's steady state: marked, remembered and taken by the
  // listener in bulk. Issued as its memo says, without a record, plus what the memory
  // model charges; false when any of that fails, and issue decides.
  bool replay_in_bulk(const SlotMember& u, const SlotMember* v, SlotMemo& memo) {
    const SlotMember& last = v ? *v : u;
    if (u.iteration < bulk_from_ || !u.marked || (v && !v->marked) ||
        !memo.matches(state_, branches_, u, last))
      return false;
    Cycle end = now_ + memo.advance;  // the memo's clocks hold no memory stalls
    const bool fetch_free = memo.fetches_free(memory_, u, v);
    if (!fetch_free || !data_free(u, v)) [[unlikely]]
      end += memo.charge.charge(memory_, m_, teller_.listener(), u, v, now_ + memo.start_offset,
                                fetch_free);
    teller_.count(memo, u.iteration, last.iteration, end);
    advance(v != nullptr, end, &memo.after);
    slot_done();
    return true;
  }
  // The end of every issued slot, however it was issued: its clocks, its instructions,
  // and the state it carries to the next (null: already carried by the rules, or carried
  // by the trace when it is left).
  void advance(bool paired, Cycle end, const CarriedState* after) {
    seq_ += paired ? 2 : 1;
    now_ = end;
    ++slots_;
    if (after) state_ = *after;
  }
  void emit(const SlotRecord& r) {
    if (!listener_) return;
    teller_.before_slot();
    listener_->on_slot(r);
  }
  // The only way a memo may change: the listener first has the repeats of its record, its
  // remembered charge (of the slot as it was) goes, and the trace too when it holds it.
  void before_memo_changes(SlotMemo* memo) {
    if (memo) {
      if (memo->untold) teller_.tell_repeats();
      memo->charge.valid = false;
      if (memo->trace_index >= 0) trace_.clear();
    }
    trace_.stop_recording();
  }
  // After every slot, once it is done with its memo: forgetting dropped code clears every
  // memo (the slot's own included), and the next slot's verdict must see the lost marks.
  void slot_done() {
    if (memory_.code_lines_dropped()) [[unlikely]]
      forget_dropped_code();
  }
  void forget_dropped_code();

  // After a bulk replay of memo: enters the trace at the next slot when the memo is in it,
  // or closes the cycle with it (s is the step fed last, the next U when the slot was alone).
  bool enter_trace_after(SlotMemo& memo, const TraceSlot& slot, const Step& s, uint32_t iteration);
  // Takes a step in the trace; false when the trace does not go on with it (the trace is
  // then left, and feed takes the step as usual).
  bool feed_trace(const Step& s, uint32_t iteration) {
    const TraceSlot& t = trace_.current();
    if (iteration == trace_.iteration() && !s.fx.rep_continues) [[likely]] {
      if (!trace_.u()) {
        if (s.insn == t.u) [[likely]] {
          trace_.set_u(&s);
          held_.step = &s;
          return true;
        }
      } else if (s.insn == (t.v ? t.v : t.next)) [[likely]] {
        const TraceIssue done = issue_trace_slot(t, *trace_.u(), t.v ? &s : nullptr);
        if (done != TraceIssue::Refused) [[likely]] {
          trace_.set_u(t.v ? nullptr : &s);
          held_.step = &s;
          if (done == TraceIssue::Leaves) [[unlikely]] {
            leave_trace();
            slot_done();
          }
          return true;
        }
      }
    }
    leave_trace();
    return false;
  }
  enum class TraceIssue : uint8_t { Stays, Leaves, Refused };
  // Issues the trace's current slot from its memo; Refused (before any change) when the
  // last member's branch went otherwise or the BTB's prediction for the slot may have
  // changed, Leaves when the memory model changed the code cache's lines.
  TraceIssue issue_trace_slot(const TraceSlot& t, const Step& u, const Step* v) {
    SlotMemo& memo = *t.memo;
    const Step& last = v ? *v : u;
    if (!memo.exits_as(last.fx.branch_taken, last.fx.next_eip) || !memo.predicted_alike(branches_))
        [[unlikely]]
      return TraceIssue::Refused;
    Cycle end = now_ + memo.advance;
    TraceIssue done = TraceIssue::Stays;
    if (!count_if_free(memory_, u.fx, v ? &v->fx : nullptr)) [[unlikely]] {
      end += charge_trace_slot(memo, u, v);
      if (MemoryReplay::code_epoch(memory_) != trace_.epoch() || memory_.code_lines_dropped())
        done = TraceIssue::Leaves;
    }
    teller_.count(memo, trace_.iteration(), trace_.iteration(), end);
    advance(v != nullptr, end, nullptr);
    trace_.issued(memo);
    return done;
  }
  uint32_t charge_trace_slot(SlotMemo& memo, const Step& u, const Step* v);
  // Back to issuing slot by slot: the carried state of the last slot issued, and the U
  // that arrived, held.
  void leave_trace();

  MachineConfig m_;
  BranchResolver branches_;
  ExecutedCode executed_;
  MemoryHierarchy memory_;
  SlotListener* listener_ = nullptr;
  BulkTeller teller_;
  uint32_t bulk_from_ = UINT32_MAX;  // the listener's first bulk iteration
  bool replay_slots_ = true;
  SlotMember held_;
  std::array<Step, 2> steps_;  // next_step's buffers
  SteadyTrace trace_;
  PairMemoTable pair_memo_;

  Cycle now_ = 0;
  uint64_t seq_ = 0;
  uint64_t slots_ = 0;
  CarriedState state_;
};

}  // namespace p5
