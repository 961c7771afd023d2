#pragma once
#include <cstdint>

#include "core/machine_config.h"
#include "exec/effects.h"
#include "timing/bank.h"
#include "timing/issue_record.h"
#include "timing/replay/memory_replay.h"
#include "timing/slot_member.h"

namespace p5 {

// The data accesses of a slot's U and V effects, sorted for a replay: the free ones
// counted, the plain write misses marked by their place (U's first), and whether U and V
// meet a bank conflict.
struct SortedAccesses {
  uint32_t free = 0, free_writes = 0;
  uint16_t misses = 0;  // bit i: access i is a plain write miss
  uint8_t miss_count = 0;
  bool bank_conflict = false;
  uint32_t free_reads() const { return free - free_writes; }
};
// Sorts one member's accesses, the first of them access `first` of the slot. Without
// kPlainMisses, any access that is not free fails it: the common slot's quick check.
template <bool kPlainMisses>
inline bool sort_member(const MemoryHierarchy& h, const Effects& fx, unsigned first,
                        SortedAccesses& p) {
  const uint8_t misses_before = p.miss_count;
  uint32_t free_writes = 0;
  for (uint8_t i = 0; i < fx.access_count; ++i) {
    const MemAccess& a = fx.accesses[i];
    const MemoryReplay::AccessKind kind = MemoryReplay::access_kind(h, a, fx.wrote_code);
    if (kind == MemoryReplay::AccessKind::Free) [[likely]] {
      free_writes += a.write;
    } else if (kPlainMisses && kind == MemoryReplay::AccessKind::PlainWriteMiss) {
      p.misses = static_cast<uint16_t>(p.misses | 1u << (first + i));
      ++p.miss_count;
    } else {
      return false;
    }
  }
  p.free += fx.access_count - static_cast<uint8_t>(p.miss_count - misses_before);
  p.free_writes += free_writes;
  return true;
}
// The one classifier of accesses for replay: false when one is neither free nor (with
// kPlainMisses) a plain write miss, whose cost then depends on more than a memo holds.
// Inline: every replay asks it.
template <bool kPlainMisses>
inline bool sort_accesses(const MemoryHierarchy& h, const Effects& u, const Effects* v,
                          SortedAccesses& p) {
  if (!sort_member<kPlainMisses>(h, u, 0, p)) return false;
  if (!v) return true;
  if (!sort_member<kPlainMisses>(h, *v, u.access_count, p)) return false;
  p.bank_conflict = bank_conflict(u, *v);
  return true;
}
// The common slot's data, which the memory model charges nothing: every access free and
// no bank conflict between U and V. Counted then, as data_access would count it.
inline bool count_if_free(MemoryHierarchy& h, const Effects& u, const Effects* v) {
  SortedAccesses p;
  if (!sort_accesses<false>(h, u, v, p) || p.bank_conflict) return false;
  MemoryReplay::count_free_accesses(h, p.free_reads(), p.free_writes);
  return true;
}

// The memory charge of a bulk slot whose only costly accesses are plain write misses (a
// span's stores to the frame, say): it then depends only on which accesses miss, on a
// bank conflict and on the write queue, so the same again costs the same. The stalls of
// the last charge are told to the listener once per repeat count.
struct ChargeMemo {
  bool valid = false;   // a plain charge is remembered
  uint16_t misses = 0;  // bit i: access i (U's, then V's) is a plain write miss
  bool bank_conflict = false;
  MemoryReplay::WriteQueue before, after;
  uint32_t clocks = 0;
  uint64_t untold = 0;  // charges like the last one whose stalls the listener has not had
  SlotRecord stalls;    // of the last charge, the only stalls it holds

  // The memory clocks of a bulk slot of u (and v) whose EX would start at `start`: the
  // remembered charge again when it applies, else charged by the model (its stalls told
  // to the listener in a record of their own) and remembered when plain.
  uint32_t charge(MemoryHierarchy& h, const MachineConfig& m, BulkSlotListener* listener,
                  const SlotMember& u, const SlotMember* v, Cycle start, bool fetch_free);
  void tell(BulkSlotListener* listener) {
    if (untold == 0) return;
    listener->on_memory_stalls(stalls, untold);
    untold = 0;
  }
};

}  // namespace p5
