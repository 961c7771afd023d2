#pragma once
#include <algorithm>
#include <cstdint>

#include "timing/carried_state.h"

namespace p5 {

// Models: the prefix decode clocks of P5-TIMING.md 7.1 (one per prefix byte, the 0Fh of a
// near Jcc excepted, counted by decode in Insn::decode_prefixes) and their shadowing (7.2):
// a slot that takes N clocks (its EX plus any AGI) lets the next
// MachineConfig::prefix_shadow_slots slots hide up to N - 1 prefix clocks between them.
// An AGI and prefix decode overlap (6.7); that is a slot rule (slot_rules.cpp).
// Does not model: the Pentium MMX's decode rules (7.4), or the "sometimes three" slots
// of 7.2 beyond the configured count.

// The prefix clocks of a slot left exposed once the shadow has hidden what it can; spends
// the credit it uses.
inline uint16_t exposed_prefix_clocks(uint16_t prefix_clocks, CarriedState& s) {
  if (prefix_clocks == 0 || s.shadow_slots_left == 0) return prefix_clocks;
  const uint16_t hidden = std::min(prefix_clocks, s.shadow_credit);
  s.shadow_credit = static_cast<uint16_t>(s.shadow_credit - hidden);
  return static_cast<uint16_t>(prefix_clocks - hidden);
}

// After a slot: a slot that took `credit` clocks beyond its first casts a new shadow over
// the next `slots`; otherwise the old one has one slot fewer to go.
inline void pass_prefix_shadow(CarriedState& s, uint16_t credit, uint8_t slots) {
  if (credit > 0) {
    s.shadow_credit = credit;
    s.shadow_slots_left = slots;
  } else if (s.shadow_slots_left > 0 && --s.shadow_slots_left == 0) {
    s.shadow_credit = 0;
  }
}

}  // namespace p5
