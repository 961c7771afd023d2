#include "report/text_views.h"

#include <fmt/format.h>

#include <algorithm>

namespace p5 {
namespace {

bool before_ex(StallReason r) { return stall_info(r).stage == StallStage::Front; }

// Stall clocks spent before the slot entered EX (flush, AGI, prefix decode, code fetch).
uint32_t front_stall_cycles(const IssueRecord& r) {
  uint32_t n = 0;
  for (int i = 0; i < r.stall_count; ++i)
    if (before_ex(r.stalls[static_cast<size_t>(i)].reason)) n += r.stalls[static_cast<size_t>(i)].cycles;
  return n;
}

// The most frequent reason an instruction ran alone in U.
PairRule main_refusal(const Analysis::PerInstruction& p) {
  size_t best = 0;
  for (size_t i = 1; i < p.refusals.size(); ++i)
    if (p.refusals[i] > p.refusals[best]) best = i;
  return static_cast<PairRule>(best);
}

}  // namespace

std::string stall_list(const IssueRecord& r) {
  std::string out;
  for (int i = 0; i < r.stall_count; ++i) {
    const StallEntry& s = r.stalls[static_cast<size_t>(i)];
    if (!out.empty()) out += ", ";
    out += fmt::format("{} {}", stall_info(s.reason).key, s.cycles);
    if (s.gpr != kNoGpr) out += fmt::format(" ({})", gpr_name(s.gpr));
    else if (s.culprit) out += fmt::format(" ({})", s.culprit->text);
  }
  return out;
}

std::string summary_text(const Analysis& a) {
  std::string out;
  const uint32_t n = a.iterations_done();
  out += fmt::format("Iterations:            {} (warm-up {}, steady {})\n", n,
                     std::min(a.options().warmup, n), a.steady_iterations());
  out += fmt::format("Instructions:          {} ({:.2f} per iteration)\n", a.instructions(),
                     n ? static_cast<double>(a.instructions()) / n : 0.0);
  out += fmt::format("Total cycles:          {}\n", a.cycles());
  out += fmt::format("Ticks per iteration:   {:.2f} steady, {:.2f} cold\n", a.ticks_per_iteration(),
                     a.ticks_per_iteration_cold());
  out += fmt::format("Pair rate:             {:.1f}% of instructions issued in a pair\n",
                     a.instructions() ? 100.0 * a.paired_instructions() / a.instructions() : 0.0);
  out += "Stall cycles per iteration (steady):\n";
  for (int r = 0; r < kStallReasonCount; ++r) {
    const auto reason = static_cast<StallReason>(r);
    out += fmt::format("  {:<18} {:>6.2f}   {}\n", stall_info(reason).key,
                       a.stalls_per_iteration(reason), stall_info(reason).legend);
  }
  return out;
}

std::string instruction_info_text(const Analysis& a) {
  std::string out = fmt::format("{:>4}  {:<8}  {:<5} {:>6} {:>6} {:>6}  {:<18}  {}\n", "idx",
                                "address", "class", "clocks", "U%", "V%", "alone because", "asm");
  for (size_t i = 0; i < a.statics().size(); ++i) {
    const Insn& in = a.statics()[i];
    const auto& p = a.per_instruction(static_cast<int>(i));
    const double u = p.executed ? 100.0 * p.in_u / p.executed : 0;
    const double v = p.executed ? 100.0 * p.in_v / p.executed : 0;
    const std::string why = p.alone ? std::string(pair_rule_key(main_refusal(p))) : "-";
    out += fmt::format("{:>4}  {:08x}  {:<5} {:>6} {:>6.1f} {:>6.1f}  {:<18}  {}\n", i, in.addr,
                       pair_class_name(in.pair), in.clocks, u, v, why, in.text);
  }
  return out;
}

std::string memory_text(const Analysis& a, const MemoryCounters& c) {
  constexpr struct {
    StallReason reason;
    int width;
  } kColumns[] = {{StallReason::Dcache, 7}, {StallReason::WriteBuffer, 12}, {StallReason::Bank, 5},
                  {StallReason::Misaligned, 10}};
  std::string out = fmt::format("{:>4}  {:>9} {:>9} {:>7}", "idx", "accesses", "L1 misses", "hit %");
  for (const auto& col : kColumns) out += fmt::format(" {:>{}}", stall_info(col.reason).key, col.width);
  out += "  asm\n";
  for (size_t i = 0; i < a.statics().size(); ++i) {
    const auto& p = a.per_instruction(static_cast<int>(i));
    if (p.accesses == 0) continue;
    const double hits = 100.0 * static_cast<double>(p.accesses - p.l1_misses) / static_cast<double>(p.accesses);
    out += fmt::format("{:>4}  {:>9} {:>9} {:>7.1f}", i, p.accesses, p.l1_misses, hits);
    for (const auto& col : kColumns) out += fmt::format(" {:>{}}", p.caused[static_cast<size_t>(col.reason)], col.width);
    out += fmt::format("  {}\n", a.statics()[i].text);
  }
  auto rate = [](uint64_t misses, uint64_t all) { return all ? 100.0 * static_cast<double>(misses) / static_cast<double>(all) : 0.0; };
  out += fmt::format("\nL1 data:    {} reads, {} missed ({:.1f}%); {} writes, {} missed ({:.1f}%, no write-allocate)\n",
                     c.reads, c.read_misses, rate(c.read_misses, c.reads), c.writes, c.write_misses,
                     rate(c.write_misses, c.writes));
  out += fmt::format("L2:         {} line fills found in L2, {} from RAM; {} dirty lines written back\n",
                     c.l2_hits, c.l2_misses, c.writebacks);
  out += fmt::format("code cache: {} line fills, {} lines written while cached (self-modifying code)\n",
                     c.code_fills, c.code_writes);
  out += fmt::format("stall clocks per iteration (steady):");
  const auto add = [&](StallReason r) { out += fmt::format(" {} {:.2f}", stall_info(r).key, a.stalls_per_iteration(r)); };
  for (StallReason r : kDataAccessStalls) add(r);
  for (StallReason r : kFetchStalls) add(r);
  return out + "\n";
}

// One row per clock: the issue clock of each slot shows its U and V instructions and why
// nothing went to V; the clocks lost before it (flush, AGI, prefix decode) and the extra
// EX clocks after it get rows of their own that name the reason.
std::string pairs_text(const Analysis& a) {
  const auto& recs = a.last_iteration();
  if (recs.empty()) return "no complete iteration\n";
  const Cycle base = recs.front().cycle - front_stall_cycles(recs.front());
  std::string out = fmt::format("iteration {} (cycles from its first clock)\n",
                                recs.front().iteration);
  auto row = [&](Cycle c, const std::string& u, const std::string& v, const std::string& why) {
    out += fmt::format("{:>5}  {:<30} {:<30} {}\n", c - base, u, v, why);
  };
  out += fmt::format("{:>5}  {:<30} {:<30} {}\n", "cycle", "U pipe", "V pipe",
                     "why nothing paired / what the clock waits for");
  for (size_t i = 0; i < recs.size(); ++i) {
    const IssueRecord& u = recs[i];
    if (u.pipe != Pipe::U) continue;
    const IssueRecord* v = (i + 1 < recs.size() && recs[i + 1].partner == static_cast<int64_t>(u.seq))
                               ? &recs[i + 1] : nullptr;
    Cycle c = u.cycle - front_stall_cycles(u);
    for (int k = 0; k < u.stall_count; ++k) {
      const StallEntry& st = u.stalls[static_cast<size_t>(k)];
      if (!before_ex(st.reason)) continue;
      std::string why(stall_info(st.reason).key);
      if (st.gpr != kNoGpr) why += fmt::format(": {} written in the previous clock", gpr_name(st.gpr));
      else if (st.culprit) why += fmt::format(": {}", st.culprit->text);
      for (uint16_t n = 0; n < st.cycles; ++n) row(c++, "-", "-", why);
    }
    row(c++, u.insn->text, v ? v->insn->text : "-", v ? "" : describe(u.verdict, *u.insn, u.next));
    for (int k = 0; k < u.stall_count; ++k) {
      const StallEntry& st = u.stalls[static_cast<size_t>(k)];
      if (before_ex(st.reason)) continue;
      const std::string why = fmt::format("{}: the slot takes {} clocks", stall_info(st.reason).key, u.cycles);
      for (uint16_t n = 0; n < st.cycles; ++n) row(c++, "...", v ? "..." : "-", why);
    }
  }
  return out;
}

std::string timeline_text(const Analysis& a) {
  const auto& recs = a.timeline();
  std::string out = "Legend: U/V = starts EX in that pipe, = further EX clocks, ~ waits for its "
                    "pair partner,\n";
  for (int r = 0; r < kStallReasonCount; ++r) {
    const auto reason = static_cast<StallReason>(r);
    if (!before_ex(reason)) continue;
    out += fmt::format("        {} = {}\n", stall_info(reason).glyph, stall_info(reason).legend);
  }
  if (recs.empty()) return out;
  Cycle last = 0;
  for (const auto& r : recs) last = std::max<Cycle>(last, r.cycle + r.cycles);
  out += "\n[seq,idx]  cycle 0.." + std::to_string(last) + "\n";
  for (const auto& r : recs) {
    std::string row(static_cast<size_t>(last), ' ');
    // Front stalls sit in the clocks right before EX, flush first.
    Cycle pos = r.cycle;
    for (int i = r.stall_count - 1; i >= 0; --i) {
      const StallEntry& s = r.stalls[static_cast<size_t>(i)];
      if (!before_ex(s.reason)) continue;
      for (uint16_t k = 0; k < s.cycles && pos > 0; ++k) row[static_cast<size_t>(--pos)] = stall_info(s.reason).glyph;
    }
    const uint16_t own = std::max<uint16_t>(1, ex_clocks(*r.insn, r.rep));
    for (uint16_t k = 0; k < r.cycles; ++k)
      row[static_cast<size_t>(r.cycle + k)] = k == 0 ? (r.pipe == Pipe::U ? 'U' : 'V') : k < own ? '=' : '~';
    const std::string tag = fmt::format("[{},{}]", r.seq, a.index_of(r.insn->addr));
    out += fmt::format("{:<10} {}  {}\n", tag, row, r.insn->text);
  }
  return out;
}

}  // namespace p5
