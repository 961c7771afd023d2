#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "core/reg.h"
#include "core/types.h"
#include "decode/insn.h"
#include "timing/fp_scoreboard.h"
#include "timing/stall_reason.h"

namespace p5 {

// What a slot's timing depends on besides its own instructions and its steps: what the
// slots before it left behind. Every rule's cross-slot state lives here and nowhere else:
// the replay of a remembered slot (replay/slot_memo.h) compares this struct, so a rule
// that kept such state in a plain Pipeline member would replay wrongly. Read-only state
// outside it (the BTB, the code cache) must be versioned and checked in
// SlotMemo::matches instead.
struct CarriedState {
  Addr prev_u_addr = 0;        // BTB key for this slot (8.5); first for SlotMemo's layout
  uint16_t flush = 0;          // penalty clocks before this slot starts
  uint16_t shadow_credit = 0;  // clocks that can hide prefix decode (7.2)
  const Insn* flush_culprit = nullptr;
  RegSet prev_writes;  // AGI producers (6.1)
  uint8_t shadow_slots_left = 0;
  StallReason flush_reason = StallReason::Mispredict;
  bool have_prev_slot = false;
  bool prev_mispredicted = false;  // for the consecutive-branch rule (8.6)
  FpScoreboard fp;                 // the FP rules' (12), last: integer code leaves it as new
  // Compared bytewise on every replay: no padding, so equal states are equal bytes. The FP
  // board is compared only once FP code has run: before that it is as new in both.
  bool same_as(const CarriedState& o) const {
    if (std::memcmp(this, &o, offsetof(CarriedState, fp)) != 0) return false;
    return (fp.active | o.fp.active) == 0 || std::memcmp(&fp, &o.fp, sizeof fp) == 0;
  }
};
static_assert(std::has_unique_object_representations_v<CarriedState>);

}  // namespace p5
