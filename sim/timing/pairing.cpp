#include "timing/pairing.h"

namespace p5 {
namespace {

constexpr RegSet kEsp = RegSet::of(reg32(Gpr::Esp));

// PUSH r/imm, POP r and CALL rel change ESP without contending with each other in the
// combinations of 3.8: PUSH+PUSH, PUSH+CALL, POP+POP.
bool esp_exception(const Insn& u, const Insn& v) {
  auto simple = [](const Insn& in, Op op) { return in.op == op && in.pair != PairClass::NP; };
  if (simple(u, Op::Push)) return simple(v, Op::Push) || (v.op == Op::Call && !v.is_indirect);
  return simple(u, Op::Pop) && simple(v, Op::Pop);
}

RegSet lanes_of(RegSet s, uint8_t gpr) { return s & RegSet::of({gpr, Lane::Dword}); }

// Register contention between what U writes and what V uses (3.1, 3.2, 3.4).
PairVerdict contention(RegSet u_writes, RegSet v_uses, PairRule whole_rule) {
  const uint8_t g = (u_writes.whole() & v_uses.whole()).first_gpr();
  if (g == kNoGpr) return {PairRule::Paired};
  PairVerdict v{whole_rule, g, lanes_of(u_writes, g), lanes_of(v_uses, g)};
  if (!v.u_lanes.intersects(v.v_lanes)) v.rule = PairRule::Partial;
  return v;
}

}  // namespace

PairVerdict pair_conflict(const Insn& u, const Insn& v, bool flags_raw) {
  RegSet u_writes = u.pair_writes;
  RegSet v_reads = v.regs_read, v_writes = v.regs_written;
  if (esp_exception(u, v)) {
    u_writes = u_writes.without(kEsp);
    v_reads = v_reads.without(kEsp);
    v_writes = v_writes.without(kEsp);
  }
  if (PairVerdict raw = contention(u_writes, v_reads, PairRule::Raw); !raw.paired()) return raw;
  if (PairVerdict waw = contention(u_writes, v_writes, PairRule::Waw); !waw.paired()) return waw;
  // Two flag writers pair (3.5); a flag reader pairs only if it is a Jcc (3.6).
  if (flags_raw) return {PairRule::FlagsRaw};
  return {PairRule::Paired};
}

}  // namespace p5
