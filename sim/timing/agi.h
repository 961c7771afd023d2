#pragma once
#include <cstdint>

#include "core/reg.h"

namespace p5 {

// Models: the address generation interlock (P5-TIMING.md 6.1-6.3, 6.7): an address
// register (base or index, or ESP for an implicit stack access) written by the slot just
// before stalls address generation for one clock (MachineConfig::agi_clocks). The register
// sets come from decode (Insn::agi_uses and agi_writes, with the ESP exception of 6.4), so
// this unit only meets them. A flush hides an AGI, and prefix decode overlaps one: both
// are slot rules (slot_rules.cpp).
// Does not model: AGIs more than one slot back (the P5 has none, 6.2).

// The register behind an AGI between a slot using `uses` for addresses and the slot
// before it writing `prev_writes`, or kNoGpr.
inline uint8_t agi_culprit(RegSet uses, RegSet prev_writes) {
  return (uses & prev_writes).first_gpr();
}

}  // namespace p5
