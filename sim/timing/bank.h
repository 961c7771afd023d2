#pragma once
#include <cstdint>

#include "exec/effects.h"
#include "timing/slot_member.h"

namespace p5 {

// Models: data cache bank conflicts (P5-TIMING.md 4.3(c), 4.4, 4.5). L1 is eight banks
// interleaved on dwords, so two accesses in the same clock to addresses with equal bits
// 2-4 conflict and the later waits a clock (MachineConfig::bank_conflict_clocks). A pair's
// U and V access in the same clock; so do a REP MOVS's read of the next element and write
// of the current one, and a REP CMPS's two reads. The memory charge (memory_charge.cpp)
// adds the clock.
// Does not model: the same-dword case of 4.3(b) apart from what equal bits 2-4 imply.

// U's and V's accesses: any two with equal bits 2-4 make V wait.
inline bool bank_conflict(const Effects& u, const Effects& v) {
  for (uint8_t i = 0; i < u.access_count; ++i)
    for (uint8_t j = 0; j < v.access_count; ++j)
      if (((u.accesses[i].addr ^ v.accesses[j].addr) & 0x1C) == 0) return true;
  return false;
}

// A REP MOVS iteration pays a clock when ESI + size - EDI is a multiple of 32 (ESI - size
// with DF set); a REP CMPS iteration when ESI and EDI have equal bits 2-4. Each
// iteration's accesses are the read at ESI first, then the access at EDI.
inline bool rep_bank_conflict(const SlotMember& u) {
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

// The conflict of a slot: between its members, or within a lone REP's iteration.
inline bool slot_bank_conflict(const SlotMember& u, const SlotMember* v) {
  return v ? bank_conflict(u.step->fx, v->step->fx) : rep_bank_conflict(u);
}

}  // namespace p5
