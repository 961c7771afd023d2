#pragma once
#include <array>
#include <cstdint>

#include "core/types.h"
#include "decode/insn.h"
#include "timing/pair_verdict.h"
#include "timing/stall_reason.h"

namespace p5 {

enum class Pipe : uint8_t { U, V };

// Which part of a REP string instruction a slot runs. Each iteration is a slot of its own,
// so that its data accesses reach the memory hierarchy when they happen; the clocks of
// all of them add up to P5-TIMING 11's REP rule (REP STOS 10+n, REP MOVS 12+n, REP LODS
// 7+3n, REP SCAS 9+4n, REP CMPS 8+4n): the first iteration pays the base clocks and its
// own, each further one only its own (microcode: no decode, prefix, AGI or BTB lookup).
enum class RepPart : uint8_t {
  None,     // not a REP string instruction
  Empty,    // ECX = 0: the base clocks, no iteration
  First,    // the first iteration
  Further,  // a later iteration
};

// EX clocks of an instruction, or of the part of a REP it runs.
inline uint16_t ex_clocks(const Insn& in, RepPart part) {
  const uint16_t base = part == RepPart::Further ? 0 : in.clocks;
  const bool iterates = part == RepPart::First || part == RepPart::Further;
  return static_cast<uint16_t>(base + (iterates ? in.clocks_per_repeat : 0));
}

struct StallEntry {
  StallReason reason;
  uint16_t clocks;
  uint8_t gpr;          // the register behind an AGI, else kNoGpr
  const Insn* culprit;  // the instruction that caused it (branch, producer), may be null
};

// One dynamic instruction as the pipeline issued it: the form the views and tests read.
// A slot's stalls are all recorded on its U member, so that summing stall clocks over
// records counts each lost clock once: clocks = slots + stall clocks.
struct IssueRecord {
  // Each reason appears at most once in a slot (add_stall merges), so this never drops one.
  static constexpr int kMaxStalls = kStallReasonCount;

  uint64_t seq = 0;
  const Insn* insn = nullptr;
  uint32_t iteration = 0;
  Cycle start = 0;         // first EX clock, from 0
  uint16_t ex_clocks = 1;  // EX clocks of the slot
  Pipe pipe = Pipe::U;
  int64_t partner = -1;  // seq of the other member of the pair
  // On a U record: why the next instruction did not pair (rule Paired if it did).
  PairVerdict verdict;
  const Insn* next = nullptr;                 // the V candidate that was refused
  std::array<StallEntry, kMaxStalls> stalls;  // the first stall_count are set
  uint8_t stall_count = 0;
  RepPart rep = RepPart::None;
  bool mispredicted = false;
  // A divide or square root: the clocks it runs in the FP unit from its EX clock (12.3),
  // while later instructions issue; 0 for every other instruction.
  uint8_t unit_clocks = 0;

  uint32_t stall_clocks() const {
    uint32_t n = 0;
    for (int i = 0; i < stall_count; ++i) n += stalls[static_cast<size_t>(i)].clocks;
    return n;
  }
};

// One issue slot: an instruction alone in U, or a U/V pair. The pipeline emits one per
// slot, not one per instruction: most consumers only count, and a pair's two members
// share everything but the instruction and the iteration.
struct SlotRecord {
  uint64_t seq = 0;  // of the U instruction; V is seq + 1
  const Insn* u = nullptr;
  const Insn* v = nullptr;  // null when U ran alone
  uint32_t u_iteration = 0;
  uint32_t v_iteration = 0;    // a block's last instruction may pair with the next pass's first
  Cycle start = 0;             // first EX clock
  uint16_t ex_clocks = 1;      // EX clocks of the slot, its memory stalls included
  PairVerdict verdict;         // Paired when v is set
  const Insn* next = nullptr;  // the refused V candidate when v is null
  std::array<StallEntry, IssueRecord::kMaxStalls> stalls{};  // the first stall_count are set
  uint8_t stall_count = 0;
  RepPart rep = RepPart::None;  // of U
  bool mispredicted = false;    // of the slot's last instruction
  uint8_t unit_clocks = 0;      // of U, as IssueRecord::unit_clocks
  // Data accesses of U and V, and how many of them missed L1.
  uint8_t accesses[2] = {0, 0};
  uint8_t l1_misses[2] = {0, 0};

  // A second stall of a reason the slot already has adds to the first one.
  void add_stall(StallReason r, uint16_t n, uint8_t gpr = kNoGpr, const Insn* culprit = nullptr) {
    if (n == 0) return;
    for (int i = 0; i < stall_count; ++i) {
      if (stalls[static_cast<size_t>(i)].reason == r) {
        stalls[static_cast<size_t>(i)].clocks =
            static_cast<uint16_t>(stalls[static_cast<size_t>(i)].clocks + n);
        return;
      }
    }
    if (stall_count < IssueRecord::kMaxStalls) stalls[stall_count++] = {r, n, gpr, culprit};
  }
  // The per-instruction records of this slot.
  IssueRecord u_record() const;
  IssueRecord v_record() const;  // only when v is set
};

// Views, counters and tests receive every slot as it is issued.
class SlotListener {
 public:
  virtual ~SlotListener() = default;
  virtual void on_slot(const SlotRecord& s) = 0;
};

// A listener that also takes, past the iteration it names, the slots that repeat a
// remembered one in bulk: a loop's steady state is mostly such repeats, and counting them
// one by one would cost more than simulating.
class BulkSlotListener : public SlotListener {
 public:
  // Slots whose U belongs to this iteration or a later one may come in bulk.
  virtual uint32_t bulk_from_iteration() const = 0;
  // `times` slots issued as s was (its seq, start and iterations are those of an earlier
  // one), in any order with the other calls: they only count.
  virtual void on_repeats(const SlotRecord& s, uint64_t times) = 0;
  // The slots of `iteration` issued so far, bulk ones included, end at clock `end`: sent
  // before the next on_slot and when a bulk slot starts another iteration.
  virtual void on_progress(uint32_t iteration, Cycle end) = 0;
  // The memory stalls and L1 misses of `times` bulk slots, the only stalls s holds: they
  // vary from one repeat to the next, so they come apart from the slots' count.
  virtual void on_memory_stalls(const SlotRecord& s, uint64_t times) = 0;
};

inline IssueRecord SlotRecord::u_record() const {
  IssueRecord r;
  r.seq = seq;
  r.insn = u;
  r.iteration = u_iteration;
  r.start = start;
  r.ex_clocks = ex_clocks;
  r.pipe = Pipe::U;
  r.partner = v ? static_cast<int64_t>(seq + 1) : -1;
  r.verdict = verdict;
  r.next = next;
  r.stalls = stalls;
  r.stall_count = stall_count;
  r.rep = rep;
  r.mispredicted = v ? false : mispredicted;
  r.unit_clocks = unit_clocks;
  return r;
}

inline IssueRecord SlotRecord::v_record() const {
  IssueRecord r;
  r.seq = seq + 1;
  r.insn = v;
  r.iteration = v_iteration;
  r.start = start;
  r.ex_clocks = ex_clocks;
  r.pipe = Pipe::V;
  r.partner = static_cast<int64_t>(seq);
  r.verdict = PairVerdict{PairRule::Paired};
  r.mispredicted = mispredicted;
  return r;
}

}  // namespace p5
