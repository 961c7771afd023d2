#include "timing/memory_charge.h"

#include "timing/bank.h"

namespace p5 {

uint32_t charge_slot_memory(MemoryHierarchy& memory, const MachineConfig& m, const SlotMember& u,
                            const SlotMember* v, Cycle start, SlotRecord& r) {
  // A REP's further iterations fetch nothing: they run from microcode.
  const auto fetch_u = u.rep == RepPart::Further
                           ? MemoryHierarchy::FetchCost{}
                           : memory.fetch(u.insn->addr, u.insn->length, start);
  uint32_t icache = fetch_u.icache, smc = fetch_u.smc;
  if (v) {
    const auto fetch_v = memory.fetch(v->insn->addr, v->insn->length, start + icache + smc);
    icache += fetch_v.icache;
    smc += fetch_v.smc;
  }
  r.add_stall(StallReason::Icache, static_cast<uint16_t>(icache), kNoGpr, r.u);
  r.add_stall(StallReason::Smc, static_cast<uint16_t>(smc), kNoGpr, r.u);
  const uint32_t fetch = icache + smc;
  Cycle t = start + fetch;
  const SlotMember* members[2] = {&u, v};
  for (size_t k = 0; k < 2; ++k) {
    r.accesses[k] = r.l1_misses[k] = 0;
    if (!members[k]) continue;
    const SlotMember& h = *members[k];
    uint32_t dcache = 0, write_buffer = 0, misaligned = 0;
    for (uint8_t i = 0; i < h.access_count(); ++i) {
      const auto d = memory.data_access(h.access(i), t, h.wrote_code());
      dcache += d.dcache;
      write_buffer += d.write_buffer;
      misaligned += d.misaligned;
      if (!d.l1_hit) ++r.l1_misses[k];
      t += d.dcache + d.write_buffer + d.misaligned;
    }
    r.accesses[k] = h.access_count();
    r.add_stall(StallReason::Dcache, static_cast<uint16_t>(dcache), kNoGpr, h.insn);
    r.add_stall(StallReason::WriteBuffer, static_cast<uint16_t>(write_buffer), kNoGpr, h.insn);
    r.add_stall(StallReason::Misaligned, static_cast<uint16_t>(misaligned), kNoGpr, h.insn);
  }
  if (slot_bank_conflict(u, v)) {
    r.add_stall(StallReason::Bank, m.bank_conflict_clocks, kNoGpr, v ? r.v : r.u);
    t += m.bank_conflict_clocks;
  }
  const uint32_t data = static_cast<uint32_t>(t - start) - fetch;
  r.start += fetch;
  r.ex_clocks = static_cast<uint16_t>(r.ex_clocks + data);
  return fetch + data;
}

}  // namespace p5
