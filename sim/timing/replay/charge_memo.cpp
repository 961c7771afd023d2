#include "timing/replay/charge_memo.h"

#include "timing/memory_charge.h"

namespace p5 {

uint32_t ChargeMemo::charge(MemoryHierarchy& h, const MachineConfig& m, BulkSlotListener* listener,
                            const SlotMember& u, const SlotMember* v, Cycle start,
                            bool fetch_free) {
  SortedAccesses p;
  const bool plain =
      fetch_free && sort_accesses<true>(h, u.step->fx, v ? &v->step->fx : nullptr, p);
  if (plain && !v) p.bank_conflict = rep_bank_conflict(u);
  const MemoryReplay::WriteQueue queue =
      plain ? MemoryReplay::write_queue(h, start) : MemoryReplay::WriteQueue{};
  if (plain && valid && misses == p.misses && bank_conflict == p.bank_conflict && before == queue) {
    MemoryReplay::count_free_accesses(h, p.free_reads(), p.free_writes);
    MemoryReplay::count_plain_write_misses(h, p.miss_count);
    MemoryReplay::set_write_queue(h, start, after);
    ++untold;
    return clocks;
  }
  tell(listener);
  stalls.u = u.insn;
  stalls.v = v ? v->insn : nullptr;
  stalls.u_iteration = u.iteration;
  stalls.v_iteration = v ? v->iteration : u.iteration;
  stalls.stall_count = 0;
  stalls.start = 0;
  stalls.ex_clocks = 0;
  clocks = charge_slot_memory(h, m, u, v, start, stalls);
  untold = 1;
  valid = plain;
  if (plain) {
    misses = p.misses;
    bank_conflict = p.bank_conflict;
    before = queue;
    after = MemoryReplay::write_queue(h, start);
  }
  return clocks;
}

}  // namespace p5
