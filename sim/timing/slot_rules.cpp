#include "timing/slot_rules.h"

#include <algorithm>

#include "timing/agi.h"
#include "timing/fp_rules.h"
#include "timing/pair_cost.h"
#include "timing/prefix_shadow.h"

namespace p5 {

SlotTiming time_slot(const SlotMember& u, const SlotMember* v, Cycle now, CarriedState& s,
                     BranchResolver& branches, const MachineConfig& m, SlotRecord& r) {
  const Insn& ui = *u.insn;
  const Insn* vi = v ? v->insn : nullptr;
  const bool further = u.rep == RepPart::Further;

  Cycle start = now;
  uint16_t agi = 0;
  if (!further && s.flush) {
    r.add_stall(s.flush_reason, s.flush, kNoGpr, s.flush_culprit);
    start += s.flush;
  } else if (!further && m.agi) {
    const uint8_t gpr = agi_culprit(vi ? ui.agi_uses | vi->agi_uses : ui.agi_uses, s.prev_writes);
    if (gpr != kNoGpr) {
      agi = m.agi_clocks;
      r.add_stall(StallReason::Agi, agi, gpr);
    }
  }
  const uint16_t prefix =
      further
          ? 0
          : exposed_prefix_clocks(static_cast<uint16_t>(ui.decode_prefixes * m.prefix_clocks), s);
  const uint16_t front = std::max(agi, prefix);
  r.add_stall(StallReason::Prefix, static_cast<uint16_t>(front - agi));
  start += front;
  if (!m.free_fp_waits) start += fp_wait(ui, vi, s.fp, static_cast<uint16_t>(start - now), r);

  const SlotLength l = slot_length(ui, u.rep, vi, m);
  r.add_stall(StallReason::MultiCycle, static_cast<uint16_t>(l.slowest - 1));
  r.add_stall(StallReason::ImperfectPair, static_cast<uint16_t>(l.length - l.slowest));
  r.start = start;
  r.ex_clocks = l.length;

  if (!further) {
    s.flush = branches.penalty(s, v ? *v : u, v != nullptr);
    // Without a flush its reason and culprit mean nothing: cleared, so that they do not
    // keep carried states that time alike from comparing equal (and being replayed).
    if (s.flush == 0) {
      s.flush_culprit = nullptr;
      s.flush_reason = StallReason::Mispredict;
    }
  }
  const bool mispredicted = !further && s.flush > 0 && s.flush_reason == StallReason::Mispredict;
  r.mispredicted = mispredicted;
  r.accesses[0] = u.access_count();
  r.accesses[1] = v ? v->access_count() : 0;

  if (!further) {
    s.prev_mispredicted = mispredicted;
    s.prev_writes = vi ? ui.agi_writes | vi->agi_writes : ui.agi_writes;
    pass_prefix_shadow(s, static_cast<uint16_t>(l.length - 1 + agi), m.prefix_shadow_slots);
    s.prev_u_addr = ui.addr;
    s.have_prev_slot = true;
  }
  r.unit_clocks = fp_unit_clocks(ui, s.fp);
  fp_advance(s.fp, u, v, static_cast<uint16_t>(start - now), l.length);
  return {start, l.length};
}

}  // namespace p5
