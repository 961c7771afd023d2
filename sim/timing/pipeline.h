#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "core/machine_config.h"
#include "exec/executor.h"
#include "timing/btb.h"
#include "timing/executed_code.h"
#include "timing/issue_record.h"
#include "timing/memory_hierarchy.h"
#include "timing/pairing.h"

namespace p5 {

// The only owner of the clock. Takes executed steps in program order, decides pairing,
// charges AGI, prefix decode, multi-cycle and branch penalties, and emits one SlotRecord
// per issue slot (P5-TIMING.md 1, 3, 4.1-4.2, 6, 7, 8, 16). Holds one step back:
// the U candidate waits for the next step to see whether it pairs.
// The memory hierarchy (memory_hierarchy.h) adds fetch clocks before a slot and data
// clocks to it. Does not model: the FPU.
class Pipeline {
 public:
  explicit Pipeline(const MachineConfig& m);

  // The one listener of the slots (none: nobody listens).
  void set_listener(SlotListener* l) {
    listener_ = l;
    bulk_from_ = l ? l->bulk_from_iteration() : UINT32_MAX;
  }
  // Off: no slot is remembered, so every slot is computed from the rules (see SlotMemo).
  void set_replay_slots(bool on) { replay_slots_ = on; }
  // The step to execute into before the next feed: the pipeline holds the last one back
  // as the U candidate, so it may not be overwritten (it is not copied).
  Step& next_step() { return held_.step == &steps_[0] ? steps_[1] : steps_[0]; }
  // Takes the step filled through next_step(). Inline: called once per executed
  // instruction, and in a loop's steady state most steps only follow the trace.
  void feed(const Step& s, uint32_t iteration) {
    if (in_trace_ && feed_trace(s, iteration)) [[likely]]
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
  [[gnu::noinline]] void feed_slot(const Step& s, uint32_t iteration) {
    if (!held_.active) {
      hold(held_, s, iteration, false, rep_part_of(s));
      return;
    }
    PairMemo& e = pair_verdict(*held_.insn, *s.insn);
    // The pair was remembered when the held instruction last issued, so it is marked.
    if (e.seen) held_.marked = true;
    if (e.verdict.paired() && !s.fx.rep_continues) {
      Held v;
      hold(v, s, iteration, e.v_start_known, RepPart::None);  // a REP never pairs
      held_.active = false;
      if (!replay_in_bulk(held_, &v, e.slot))
        issue(held_, &v, e.verdict, nullptr, &e.slot);
      else
        enter_trace_after(e.slot, {&e.slot, held_.insn, s.insn, nullptr}, s, iteration);
    } else {
      // A REP candidate that would pair waits instead: that slot is not the memo's.
      SlotMemo* memo = e.verdict.paired() ? nullptr : &e.slot;
      // The held REP's next iteration: the same instruction again, marked by the first.
      const bool further = held_.rep_continues && held_.insn == s.insn;
      if (!memo || !replay_in_bulk(held_, nullptr, *memo)) {
        issue(held_, nullptr, e.verdict, s.insn, memo);
      } else if (!further && enter_trace_after(*memo, {memo, held_.insn, nullptr, s.insn}, s, iteration)) {
        held_.active = false;
        return;
      }
      hold(held_, s, iteration, further || e.v_start_known, further ? RepPart::Further : rep_part_of(s));
    }
  }
  // What the pipeline keeps of a step: the U candidate waiting for its successor, or
  // the V member of the slot being issued.
  struct Held {
    const Step* step = nullptr;  // its effects: accesses, branch outcome
    const Insn* insn = nullptr;
    Addr next_eip = 0;
    uint32_t iteration = 0;
    RepPart rep = RepPart::None;
    bool rep_continues = false;
    bool active = false;
    // Its start is already marked executed: a mark is never lost, so issue need not set it.
    bool marked = false;
    bool taken() const { return step->fx.branch_taken; }
    uint8_t access_count() const { return step->fx.access_count; }
    const MemAccess& access(uint8_t i) const { return step->fx.accesses[i]; }
    bool wrote_code() const { return step->fx.wrote_code; }  // a page holding decoded code
  };
  static void hold(Held& h, const Step& s, uint32_t iteration, bool marked, RepPart rep) {
    h.step = &s;
    h.insn = s.insn;
    h.next_eip = s.fx.next_eip;
    h.iteration = iteration;
    h.rep = rep;
    h.rep_continues = s.fx.rep_continues;
    h.active = true;
    h.marked = marked;
  }
  // The part of a REP a step that starts an instruction runs: every iteration of a string
  // instruction accesses memory, so a REP step without an access had ECX = 0.
  static RepPart rep_part_of(const Step& s) {
    if (s.insn->clocks_per_repeat == 0) [[likely]]
      return RepPart::None;
    return s.fx.access_count ? RepPart::First : RepPart::Empty;
  }
  // What a slot's timing depends on besides its own instructions: what the slots before
  // it left behind.
  struct CarriedState {
    const Insn* flush_culprit = nullptr;
    RegSet prev_writes;          // AGI producers (6.1)
    Addr prev_u_addr = 0;        // BTB key for this slot (8.5)
    uint16_t flush = 0;          // penalty clocks before this slot starts
    uint16_t shadow_credit = 0;  // clocks that can hide prefix decode (7.2)
    uint8_t shadow_slots_left = 0;
    StallReason flush_reason = StallReason::Mispredict;
    bool have_prev_slot = false;
    bool prev_mispredicted = false;  // for the consecutive-branch rule (8.6)
    // Compared bytewise on every replay: no padding, so equal states are equal bytes.
    bool same_as(const CarriedState& o) const { return std::memcmp(this, &o, sizeof o) == 0; }
  };
  static_assert(std::has_unique_object_representations_v<CarriedState>);
  // The memory charge of a bulk slot whose only costly accesses are plain write misses (a
  // span's stores to the frame, say): it then depends only on which accesses miss, on a
  // bank conflict and on the write queue, so the same again costs the same. The stalls of
  // the last charge are told to the listener once per repeat count.
  struct ChargeMemo {
    bool valid = false;    // a plain charge is remembered
    uint16_t misses = 0;   // bit i: access i (U's, then V's) is a plain write miss
    bool bank_conflict = false;
    MemoryHierarchy::WriteQueue before, after;
    uint32_t clocks = 0;
    uint64_t untold = 0;   // charges like the last one whose stalls the listener has not had
    SlotRecord stalls;     // of the last charge, the only stalls it holds
  };
  // A slot as it last issued: the same instructions from the same carried state, with the
  // same branch outcome and an unchanged prediction, issue the same way again. A loop's
  // steady state is made of such repeats, so the pipeline replays them instead of
  // recomputing. A slot looks up the BTB once, at the carried key (prev_u_addr), so the
  // version of that key's set stands for the prediction: a change elsewhere in the BTB
  // (another loop branch's state) leaves the memo good. Slots that change the BTB are not
  // remembered: their replay would skip the change.
  struct SlotMemo {
    bool valid = false;
    bool last_taken = false;  // how the slot's last instruction went
    Addr last_next_eip = 0;
    RepPart rep = RepPart::None;  // of U
    uint64_t btb_version = 0;  // of the BTB set of before.prev_u_addr
    CarriedState before;
    uint32_t start_offset = 0;  // of the slot's first clock from the clock before it
    uint32_t advance = 0;       // clocks the slot adds, its stalls included
    CarriedState after;
    uint64_t untold = 0;  // bulk replays not yet passed to the listener
    uint64_t free_fetch_epoch = 0;  // the code epoch its fetches were last found free at
    int32_t trace_index = -1;  // its place in the trace, if it is in it
    SlotRecord record;  // seq, iterations, cycle and accesses are set at each replay
    ChargeMemo charge;  // of its bulk replays
  };
  // can_pair for a (U, V) pair of static instructions, remembered: the verdict depends
  // only on the two instructions, the machine and whether V's start is known, and that
  // only turns from false to true while the code cache keeps its lines, so a verdict
  // found with it true stays right and needs no new look at the executed code; when the
  // code cache drops lines, forget_dropped_code clears this memo with their marks. The
  // entry also holds the slot that U issued with this candidate.
  struct PairMemo {
    const Insn* u = nullptr;
    const Insn* v = nullptr;
    bool v_start_known = false;
    bool seen = false;  // set by the lookup: U has issued before with this candidate
    PairVerdict verdict;
    SlotMemo slot;
  };
  PairMemo& pair_verdict(const Insn& u, const Insn& v) {
    // Decoded instructions lie in order, sizeof(Insn) apart: u + 2v gives consecutive
    // pairs consecutive slots.
    const uintptr_t h =
        (reinterpret_cast<uintptr_t>(&u) + 2 * reinterpret_cast<uintptr_t>(&v)) / sizeof(Insn);
    PairMemo& e = pair_memo_[h % kPairMemoSize];
    const bool same = e.u == &u && e.v == &v;
    e.seen = same;
    if (same && e.v_start_known) return e;
    const bool known = executed_.known(v.addr);
    if (!same || known != e.v_start_known) {
      e.u = &u;
      e.v = &v;
      e.v_start_known = known;
      e.verdict = can_pair(u, v, known, m_);
      e.slot.valid = false;
    }
    return e;
  }
  // Issues the held U alone or with v as its V; memo, when given, is the slot this pair
  // of instructions last issued as.
  void issue(const Held& u, const Held* v, PairVerdict verdict, const Insn* next, SlotMemo* memo) {
    recording_.clear();  // the bulk slots in a row end here
    if (!u.marked) executed_.mark(u.insn->addr);
    if (v && !v->marked) executed_.mark(v->insn->addr);
    const Held& last = v ? *v : u;
    if (memo && memo->valid && memo->before.same_as(state_) &&
        memo->btb_version == btb_.set_version(state_.prev_u_addr) && memo->rep == u.rep &&
        memo->last_taken == last.taken() && memo->last_next_eip == last.next_eip) {
      SlotRecord& r = memo->record;
      r.seq = seq_;
      r.u_iteration = u.iteration;
      r.v_iteration = last.iteration;
      r.cycle = now_ + memo->start_offset;
      uint32_t memory_clocks = 0;
      if (fetch_is_free(u, v, *memo) && !rep_bank_conflict(u) &&
          count_if_data_free(u.step->fx, v ? &v->step->fx : nullptr)) [[likely]] {
        emit(r);
      } else {
        memory_clocks = emit_with_memory(u, v, r);
      }
      seq_ += v ? 2 : 1;
      now_ += memo->advance + memory_clocks;
      ++slots_;
      state_ = memo->after;
    } else {
      compute_slot(u, v, verdict, next, memo);
    }
    // Only once the slot is done with its memo: forgetting clears every memo (the
    // slot's own included), and the next slot's verdict must see the lost marks.
    if (memory_.code_lines_dropped()) [[unlikely]] forget_dropped_code();
  }
  // Adds to r what the memory hierarchy charges the slot starting at `start`: fetch clocks
  // before it (code cache, self-modifying code) move its start, data clocks (fills, write
  // buffers, misalignment, a bank conflict between U and V) lengthen it. Returns them all.
  uint32_t charge_memory(const Held& u, const Held* v, Cycle start, SlotRecord& r);
  // The common slot, which the memory model charges nothing: both members fetch and access
  // memory free of charge, and they meet no bank conflict. Its memory cost is then only
  // the counting of its accesses.
  // The fetches: found free by the memo at the current code epoch, or looked up now. A
  // REP's further iterations fetch nothing: they run from microcode.
  bool fetch_is_free(const Held& u, const Held* v, SlotMemo& memo) {
    if (u.rep == RepPart::Further) return true;
    const uint64_t epoch = memory_.code_epoch();
    if (memo.free_fetch_epoch == epoch) return true;
    if (!memory_.free_fetch(u.insn->addr, u.insn->length)) return false;
    if (v && !memory_.free_fetch(v->insn->addr, v->insn->length)) return false;
    memo.free_fetch_epoch = epoch;
    return true;
  }
  // The data accesses of U's and V's effects, sorted: the free ones counted, the plain
  // write misses marked by their place (U's first); false when one is neither. The key
  // of a charge memo.
  struct SortedAccesses {
    uint32_t free = 0, free_writes = 0;
    uint16_t misses = 0;  // bit i: access i is a plain write miss
    uint8_t miss_count = 0;
    bool bank_conflict = false;
    uint32_t free_reads() const { return free - free_writes; }
  };
  bool sort_accesses(const Held& u, const Held* v, SortedAccesses& p) const {
    if (!sort_member(u.step->fx, 0, p)) return false;
    if (!v) {
      p.bank_conflict = rep_bank_conflict(u);
      return true;
    }
    if (!sort_member(v->step->fx, u.access_count(), p)) return false;
    p.bank_conflict = bank_conflict(u.step->fx, v->step->fx);
    return true;
  }
  bool sort_member(const Effects& fx, unsigned first, SortedAccesses& p) const {
    for (uint8_t i = 0; i < fx.access_count; ++i) {
      const MemAccess& a = fx.accesses[i];
      const MemoryHierarchy::AccessKind kind = memory_.access_kind(a, fx.wrote_code);
      if (kind == MemoryHierarchy::AccessKind::Free) [[likely]] {
        ++p.free;
        p.free_writes += a.write;
      } else if (kind == MemoryHierarchy::AccessKind::PlainWriteMiss) {
        p.misses = static_cast<uint16_t>(p.misses | 1u << (first + i));
        ++p.miss_count;
      } else {
        return false;
      }
    }
    return true;
  }
  // Counted, and true, when all are free (the common case, so not sorted).
  bool count_if_data_free(const Effects& u, const Effects* v) {
    uint32_t writes = 0;
    for (uint8_t i = 0; i < u.access_count; ++i) {
      if (memory_.access_kind(u.accesses[i], u.wrote_code) != MemoryHierarchy::AccessKind::Free) return false;
      writes += u.accesses[i].write;
    }
    uint32_t accesses = u.access_count;
    if (v) {
      for (uint8_t i = 0; i < v->access_count; ++i) {
        if (memory_.access_kind(v->accesses[i], v->wrote_code) != MemoryHierarchy::AccessKind::Free) return false;
        writes += v->accesses[i].write;
      }
      accesses += v->access_count;
      if (bank_conflict(u, *v)) return false;
    }
    memory_.count_free_accesses(accesses - writes, writes);
    return true;
  }
  // One bank per dword of a line: equal address bits 2-4 make V wait (4.3, 4.4).
  static bool bank_conflict(const Effects& u, const Effects& v) {
    for (uint8_t i = 0; i < u.access_count; ++i)
      for (uint8_t j = 0; j < v.access_count; ++j)
        if (((u.accesses[i].addr ^ v.accesses[j].addr) & 0x1C) == 0) return true;
    return false;
  }
  // REP MOVS reads the next element while it writes the current one, and pays a clock
  // when ESI + size - EDI is a multiple of 32 (ESI - size with DF set); REP CMPS reads
  // both strings together and pays one when ESI and EDI have equal bits 2-4 (4.5). Each
  // iteration's accesses are the read at ESI first, then the access at EDI.
  static bool rep_bank_conflict(const Held& u) {
    if (u.rep != RepPart::First && u.rep != RepPart::Further) [[likely]]
      return false;
    const Effects& fx = u.step->fx;
    const Addr esi = fx.accesses[0].addr, edi = fx.accesses[1].addr;
    switch (u.insn->op) {
      case Op::Movs: {
        const Addr next = fx.string_down ? esi - fx.accesses[0].size : esi + fx.accesses[0].size;
        return ((next - edi) & 31) == 0;
      }
      case Op::Cmps: return ((esi ^ edi) & 0x1C) == 0;
      default: return false;
    }
  }
  // The common slot of a loop's steady state: marked, remembered and taken by the
  // listener in bulk. Issued as its memo says, without a record, plus what the memory
  // model charges; false when any of that fails, and issue decides.
  bool replay_in_bulk(const Held& u, const Held* v, SlotMemo& memo) {
    const Held& last = v ? *v : u;
    if (u.iteration < bulk_from_ || !u.marked || (v && !v->marked) || !memo.valid ||
        memo.rep != u.rep || memo.last_taken != last.taken() ||
        memo.last_next_eip != last.next_eip || memo.btb_version != btb_.set_version(state_.prev_u_addr) ||
        !memo.before.same_as(state_))
      return false;
    Cycle end = now_ + memo.advance;  // the memo's clocks hold no memory stalls
    const bool fetch_free = fetch_is_free(u, v, memo);
    const bool memory_free =
        fetch_free && !rep_bank_conflict(u) && count_if_data_free(u.step->fx, v ? &v->step->fx : nullptr);
    if (!memory_free) [[unlikely]] end += memory_in_bulk(u, v, memo, fetch_free);
    count_in_bulk(memo, u.iteration, last.iteration, end);
    seq_ += v ? 2 : 1;
    now_ = end;
    ++slots_;
    state_ = memo.after;
    // Only once the slot is done with its memo, which forgetting clears.
    if (!memory_free && memory_.code_lines_dropped()) [[unlikely]] forget_dropped_code();
    return true;
  }
  // The memory model's part of a bulk slot: its clocks, and its stalls and misses told to
  // the listener in a record of their own.
  uint32_t memory_in_bulk(const Held& u, const Held* v, SlotMemo& memo, bool fetch_free);
  void tell_charges(ChargeMemo& c) {
    if (c.untold == 0) return;
    listener_->on_memory_stalls(c.stalls, c.untold);
    c.untold = 0;
  }
  // Emits a memo's record with the memory stalls, then takes them out again, which costs
  // less than a copy of the record: they are not carried. The record's own stalls are of
  // other reasons, so charge_memory only appends entries. Returns the memory clocks.
  uint32_t emit_with_memory(const Held& u, const Held* v, SlotRecord& r) {
    const uint16_t cycles = r.cycles;
    const uint8_t stall_count = r.stall_count;
    const uint32_t clocks = charge_memory(u, v, r.cycle, r);
    emit(r);
    r.cycles = cycles;
    std::fill(r.stalls.begin() + stall_count, r.stalls.begin() + r.stall_count, StallEntry{});
    r.stall_count = stall_count;
    r.l1_misses[0] = r.l1_misses[1] = 0;
    return clocks;
  }
  void forget_dropped_code();
  // Issues a slot from the rules, and remembers it in memo when given.
  void compute_slot(const Held& u, const Held* v, PairVerdict verdict, const Insn* next,
                    SlotMemo* memo);
  void emit(const SlotRecord& r) {
    if (!listener_) return;
    if (progress_untold_) tell_progress();
    listener_->on_slot(r);
  }
  // A replayed slot the listener takes in bulk: counted in its memo, and the clock it
  // reached kept until the listener must hear it.
  void count_in_bulk(SlotMemo& memo, uint32_t u_iteration, uint32_t v_iteration, Cycle end) {
    if (memo.untold++ == 0) untold_memos_.push_back(&memo);
    if (progress_untold_ && u_iteration != progress_iteration_) tell_progress();
    if (v_iteration != u_iteration) [[unlikely]] listener_->on_progress(u_iteration, end);
    progress_iteration_ = v_iteration;
    progress_end_ = end;
    progress_untold_ = true;
  }
  void tell_progress() {
    listener_->on_progress(progress_iteration_, progress_end_);
    progress_untold_ = false;
  }
  // Passes the bulk replays counted so far to the listener; before a memo changes.
  void tell_repeats();

  // A loop's steady state as the cycle of slots it issues, each a bulk replay right after
  // the one before. While the steps come as the cycle says, feed_trace issues each slot
  // from its memo without the lookups: the memos' instructions, carried states and BTB
  // version were checked when the cycle was recorded, and the code epoch is checked on
  // entry, so only the branch outcomes and the data accesses remain to be looked at.
  struct TraceSlot {
    SlotMemo* memo;
    const Insn* u;
    const Insn* v;     // null when U issues alone
    const Insn* next;  // when alone: the refused candidate, the next slot's U
  };
  static constexpr size_t kMaxTraceSlots = 64;
  // After a bulk replay of memo: records the slot, and enters the trace at the next slot
  // when the memo is in it (s is the step fed last, the next U when the slot was alone).
  bool enter_trace_after(SlotMemo& memo, const TraceSlot& slot, const Step& s, uint32_t iteration) {
    if ((memo.trace_index < 0 || memory_.code_epoch() != trace_epoch_) && !record(slot)) return false;
    const size_t pos = (static_cast<size_t>(memo.trace_index) + 1) % trace_.size();
    if (slot.next && (s.fx.rep_continues || trace_[pos].u != s.insn)) return false;
    trace_pos_ = pos;
    trace_iteration_ = iteration;
    trace_u_ = slot.next ? &s : nullptr;
    held_.step = &s;  // next_step's other buffer is then free
    in_trace_ = true;
    recording_.clear();  // the trace's slots are not recorded
    return true;
  }
  // Adds a bulk slot to the recording; true when it closes the cycle and the trace is made.
  bool record(const TraceSlot& slot);
  void clear_trace();
  // Takes a step in the trace; false when the trace does not go on with it (the trace is
  // then left, and feed takes the step as usual).
  bool feed_trace(const Step& s, uint32_t iteration) {
    const TraceSlot& t = trace_[trace_pos_];
    if (iteration == trace_iteration_ && !s.fx.rep_continues) [[likely]] {
      if (!trace_u_) {
        if (s.insn == t.u) [[likely]] {
          trace_u_ = &s;
          held_.step = &s;
          return true;
        }
      } else if (s.insn == (t.v ? t.v : t.next)) [[likely]] {
        const TraceIssue done = issue_trace_slot(t, *trace_u_, t.v ? &s : nullptr);
        if (done != TraceIssue::Refused) [[likely]] {
          trace_u_ = t.v ? nullptr : &s;
          held_.step = &s;
          if (done == TraceIssue::Leaves) [[unlikely]] {
            leave_trace();
            if (memory_.code_lines_dropped()) forget_dropped_code();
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
  // last member's branch went otherwise, Leaves when the memory model changed the code
  // cache's lines.
  TraceIssue issue_trace_slot(const TraceSlot& t, const Step& u, const Step* v) {
    SlotMemo& memo = *t.memo;
    const Step& last = v ? *v : u;
    if (last.fx.branch_taken != memo.last_taken || last.fx.next_eip != memo.last_next_eip) [[unlikely]]
      return TraceIssue::Refused;
    Cycle end = now_ + memo.advance;
    TraceIssue done = TraceIssue::Stays;
    if (!count_if_data_free(u.fx, v ? &v->fx : nullptr)) [[unlikely]] {
      Held hu, hv;
      hold(hu, u, trace_iteration_, true, RepPart::None);  // a trace holds no REP
      if (v) hold(hv, *v, trace_iteration_, true, RepPart::None);
      end += memory_in_bulk(hu, v ? &hv : nullptr, memo, true);  // the trace's fetches are free
      if (memory_.code_epoch() != trace_epoch_ || memory_.code_lines_dropped()) done = TraceIssue::Leaves;
    }
    if (memo.untold++ == 0) untold_memos_.push_back(&memo);
    if (progress_iteration_ != trace_iteration_) [[unlikely]] {
      if (progress_untold_) tell_progress();
      progress_iteration_ = trace_iteration_;
    }
    progress_end_ = end;
    progress_untold_ = true;
    seq_ += v ? 2 : 1;
    now_ = end;
    ++slots_;
    trace_state_after_ = &memo;
    trace_pos_ = trace_pos_ + 1 == trace_.size() ? 0 : trace_pos_ + 1;
    return done;
  }
  // Back to issuing slot by slot: the carried state of the last slot issued, and the U
  // that arrived, held.
  void leave_trace() {
    if (trace_state_after_) state_ = trace_state_after_->after;
    trace_state_after_ = nullptr;
    in_trace_ = false;
    if (trace_u_) hold(held_, *trace_u_, trace_iteration_, true, rep_part_of(*trace_u_));
    trace_u_ = nullptr;
  }
  uint16_t branch_penalty(const Held& last, bool in_v);
  // The part of branch_penalty for a slot that ends in a branch or was predicted taken.
  uint16_t resolve_branch(const Held& last, bool in_v, Btb::Prediction p, bool predicted_taken);

  MachineConfig m_;
  Btb btb_;
  ExecutedCode executed_;
  MemoryHierarchy memory_;
  SlotListener* listener_ = nullptr;
  uint32_t bulk_from_ = UINT32_MAX;  // the listener's first bulk iteration
  bool replay_slots_ = true;
  std::vector<SlotMemo*> untold_memos_;  // those with bulk replays untold
  bool progress_untold_ = false;  // a bulk slot ended at progress_end_, not yet told
  uint32_t progress_iteration_ = 0;
  Cycle progress_end_ = 0;
  Held held_;
  std::array<Step, 2> steps_;  // next_step's buffers
  std::vector<TraceSlot> trace_;      // the cycle, once found
  std::vector<TraceSlot> recording_;  // the bulk slots issued in a row, up to kMaxTraceSlots
  uint64_t trace_epoch_ = 0;          // the code epoch its fetches were all free at
  bool in_trace_ = false;
  size_t trace_pos_ = 0;              // the slot the next steps are for
  const Step* trace_u_ = nullptr;     // its U, once arrived
  uint32_t trace_iteration_ = 0;      // of every step in the trace
  const SlotMemo* trace_state_after_ = nullptr;  // the last slot issued in it, if any
  static constexpr size_t kPairMemoSize = 256;  // direct-mapped; a loop has far fewer pairs
  std::array<PairMemo, kPairMemoSize> pair_memo_{};

  Cycle now_ = 0;
  uint64_t seq_ = 0;
  uint64_t slots_ = 0;
  CarriedState state_;
};

}  // namespace p5
