#pragma once
#include <cstdint>

#include "core/machine_config.h"
#include "timing/issue_record.h"
#include "timing/memory_hierarchy.h"
#include "timing/slot_member.h"

namespace p5 {

// Models: what the memory hierarchy charges a slot (P5-TIMING.md 4.4, 9, 10): the fetch
// clocks of its members before it starts (code cache fills, running code just written),
// which move its start, and the clocks of its data accesses (line fills, write buffers,
// misalignment), U's accesses first and then V's, since the pipes run in lockstep, plus a
// bank conflict (bank.h), which lengthen it. The costs themselves are the memory
// hierarchy's (memory_hierarchy.h).
// Does not model: the overlap of U's and V's misses that 4.3(d) describes (the pair then
// takes less than the sum); here they add.

// Adds the stalls to r, moves r.start past the fetch clocks and lengthens r.ex_clocks by the
// data clocks, for the slot whose EX would start at `start`; returns all the clocks.
uint32_t charge_slot_memory(MemoryHierarchy& memory, const MachineConfig& m, const SlotMember& u,
                            const SlotMember* v, Cycle start, SlotRecord& r);

}  // namespace p5
