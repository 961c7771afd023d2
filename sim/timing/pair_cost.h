#pragma once
#include <algorithm>
#include <cstdint>

#include "core/machine_config.h"
#include "decode/insn.h"
#include "timing/issue_record.h"

namespace p5 {

// Models: the EX length of a slot (P5-TIMING.md 4.1, 4.2, 11): each member's own clocks
// (ex_clocks, with a REP's part), and for a pair the imperfect-pairing table of 4.2 by the
// members' cycle classes: a pair lasts as long as the table says or its slower member,
// whichever is longer.
// Does not model: the other imperfect pairings of 4.3 (same dword, FP + FXCH + non-FP);
// bank conflicts (4.4) are a memory charge (bank.h).

// Clocks of a pair by the cycle classes of its members (4.2; rows U, columns V).
inline constexpr uint8_t kPairClocks[3][3] = {{1, 2, 3}, {2, 2, 3}, {3, 4, 5}};

struct SlotLength {
  uint16_t slowest = 1;  // the slower member's own clocks
  uint16_t length = 1;   // the slot's: slowest, or more for an imperfect pair
};
inline SlotLength slot_length(const Insn& u, RepPart u_rep, const Insn* v, const MachineConfig& m) {
  if (m.single_clock_ex) return {};
  const uint16_t u_clocks = ex_clocks(u, u_rep);
  const uint16_t v_clocks = v ? ex_clocks(*v, RepPart::None) : 0;
  SlotLength l;
  l.slowest = std::max(u_clocks, v_clocks);
  l.length = v ? std::max<uint16_t>(
                     l.slowest,
                     kPairClocks[static_cast<int>(u.cycle_class)][static_cast<int>(v->cycle_class)])
               : l.slowest;
  return l;
}

}  // namespace p5
