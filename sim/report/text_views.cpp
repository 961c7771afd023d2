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
    if (before_ex(r.stalls[static_cast<size_t>(i)].reason))
      n += r.stalls[static_cast<size_t>(i)].clocks;
  return n;
}

std::string percent(double share) { return fmt::format("{:.1f}%", 100.0 * share); }

// The most frequent reason an instruction ran alone in U.
PairRule main_refusal(const Analysis::PerInstruction& p) {
  size_t best = 0;
  for (size_t i = 1; i < p.refusals.size(); ++i)
    if (p.refusals[i] > p.refusals[best]) best = i;
  return static_cast<PairRule>(best);
}

// Whether an x87 instruction ran: the FP stall rows are shown only then.
bool ran_fp_code(const Analysis& a) {
  for (size_t i = 0; i < a.rows().size(); ++i)
    if (has_trait(a.rows()[i].insn->op, OpTrait::X87) &&
        a.per_instruction(static_cast<int>(i)).executed > 0)
      return true;
  return false;
}

}  // namespace

std::string summary_text(const Analysis& a) {
  std::string out;
  const IterationFacts& f = a.facts();
  const uint32_t n = a.iterations_done();
  const bool steady = a.has_steady_state();
  if (f.branch)
    out += fmt::format("Loop:                  an iteration is one execution of {} at 0x{:08x} "
                       "(line {}), {}\n",
                       f.branch_text, *f.branch, f.branch_line, f.rule);
  else if (!f.rule.empty())
    out += fmt::format("Block:                 an iteration is {}\n", f.rule);
  out += fmt::format("Iterations:            {} (warm-up {}, steady {})\n", n, a.warmup(),
                     a.steady_iterations());
  if (n < f.requested) {
    out += fmt::format("Stopped early:         the code {} after {} of {} iterations",
                       f.ended == "hlt"  ? "halted"
                       : f.ended.empty() ? "stopped"
                                         : f.ended,
                       n, f.requested);
    if (a.warmup() < f.warmup_requested)
      out += fmt::format("; warm-up {} instead of {}", a.warmup(), f.warmup_requested);
    out += "\n";
  }
  const std::string na = "n/a (no steady iteration)";
  out += fmt::format("Clocks per iteration:  {} steady, {:.2f} cold (whole run)\n",
                     steady ? fmt::format("{:.2f}", a.ticks_per_iteration()) : na,
                     a.ticks_per_iteration_cold());
  out += fmt::format("Instructions:          {} per steady iteration; {} in the whole run\n",
                     steady ? fmt::format("{:.2f}", a.steady_instructions_per_iteration()) : na,
                     a.instructions());
  const double whole_rate =
      a.instructions() ? static_cast<double>(a.paired_instructions()) / a.instructions() : 0.0;
  out += fmt::format(
      "Pair rate:             {} steady, {} whole run (instructions issued in a pair)\n",
      steady ? percent(a.steady_pair_rate()) : na, percent(whole_rate));
  out += fmt::format("Total clocks:          {} (whole run)\n", a.cycles());
  out += "Stall clocks per iteration (steady):\n";
  const bool fp_code = ran_fp_code(a);
  for (int r = 0; r < kStallReasonCount; ++r) {
    const auto reason = static_cast<StallReason>(r);
    if (is_fp_stall(reason) && !fp_code) continue;  // the FP rows only for FP code
    out += fmt::format("  {:<18} {:>6}   {}\n", stall_info(reason).key,
                       steady ? fmt::format("{:.2f}", a.stalls_per_iteration(reason)) : "n/a",
                       stall_info(reason).legend);
  }
  return out;
}

std::string instruction_info_text(const Analysis& a, const std::vector<int>& lines,
                                  const std::vector<std::string>& files) {
  std::string out =
      fmt::format("{:>5} {:>5}  {:<8}  {:<5} {:>6} {:>9} {:>6} {:>6} {:>9}  {:<24}  {}\n", "idx",
                  "line", "address", "class", "clocks", "executed", "U%", "V%", "alone",
                  "alone because (times)", "asm");
  bool versions = false;
  for (size_t i = 0; i < a.rows().size(); ++i) {
    const Analysis::Row& row = a.rows()[i];
    const Insn& in = *row.insn;
    const auto& p = a.per_instruction(static_cast<int>(i));
    const double u = p.executed ? 100.0 * p.in_u / p.executed : 0;
    const double v = p.executed ? 100.0 * p.in_v / p.executed : 0;
    std::string why = "-";
    if (p.alone) {
      const PairRule rule = main_refusal(p);
      why = fmt::format("{} {}", pair_rule_key(rule), p.refusals[static_cast<size_t>(rule)]);
    }
    const int line = row.static_index >= 0 && static_cast<size_t>(row.static_index) < lines.size()
                         ? lines[static_cast<size_t>(row.static_index)]
                         : 0;
    versions = versions || row.version > 0;
    const bool has_file =
        row.static_index >= 0 && static_cast<size_t>(row.static_index) < files.size();
    out += fmt::format(
        "{:>5} {:>5}  {:08x}  {:<5} {:>6} {:>9} {:>6.1f} {:>6.1f} {:>9}  {:<24}  {}{}\n",
        fmt::format("{}{}", i, row.version ? "*" : ""), line ? std::to_string(line) : "-", in.addr,
        pair_class_name(in.pair), in.clocks, p.executed, u, v, p.alone, why, in.text,
        has_file ? "  ; " + files[static_cast<size_t>(row.static_index)] : "");
  }
  if (versions)
    out += "    * code that ran at that address but is not the file's (written by the program, or "
           "loaded with --mem)\n";
  if (a.versions_capped())
    out += fmt::format(
        "    (more than {} versions ran: the last row of an address counts the later ones)\n",
        Analysis::kMaxVersions);
  return out;
}

std::string memory_text(const Analysis& a, const MemoryCounters& c) {
  constexpr struct {
    StallReason reason;
    int width;
  } kColumns[] = {{StallReason::Dcache, 7},
                  {StallReason::WriteBuffer, 12},
                  {StallReason::Bank, 5},
                  {StallReason::Misaligned, 10}};
  // The table and the counters are of the whole run; the stalls, as in the summary, per
  // steady iteration.
  std::string out = "Per instruction, over the whole run (warm-up included): data accesses, L1 "
                    "misses and the clocks lost to each reason\n";
  out += fmt::format("{:>4}  {:>9} {:>9} {:>7}", "idx", "accesses", "L1 misses", "hit %");
  for (const auto& col : kColumns)
    out += fmt::format(" {:>{}}", stall_info(col.reason).key, col.width);
  out += "  asm\n";
  for (size_t i = 0; i < a.rows().size(); ++i) {
    const auto& p = a.per_instruction(static_cast<int>(i));
    if (p.accesses == 0) continue;
    const double hits =
        100.0 * static_cast<double>(p.accesses - p.l1_misses) / static_cast<double>(p.accesses);
    out += fmt::format("{:>4}  {:>9} {:>9} {:>7.1f}", i, p.accesses, p.l1_misses, hits);
    for (const auto& col : kColumns)
      out += fmt::format(" {:>{}}", p.caused[static_cast<size_t>(col.reason)], col.width);
    out += fmt::format("  {}\n", a.rows()[i].insn->text);
  }
  auto rate = [](uint64_t misses, uint64_t all) {
    return all ? 100.0 * static_cast<double>(misses) / static_cast<double>(all) : 0.0;
  };
  out += "\nCounters of the whole run (warm-up included):\n";
  out += fmt::format("  L1 data:    {} reads, {} missed ({:.1f}%); {} writes, {} missed ({:.1f}%, "
                     "no write-allocate)\n",
                     c.reads, c.read_misses, rate(c.read_misses, c.reads), c.writes, c.write_misses,
                     rate(c.write_misses, c.writes));
  out += fmt::format(
      "  L2:         {} line fills found in L2, {} from RAM; {} dirty lines written back\n",
      c.l2_hits, c.l2_misses, c.writebacks);
  out += fmt::format(
      "  code cache: {} line fills, {} lines written while cached (self-modifying code)\n",
      c.code_fills, c.code_writes);
  out += "Stall clocks per iteration (steady):";
  const auto add = [&](StallReason r) {
    out += a.has_steady_state()
               ? fmt::format(" {} {:.2f}", stall_info(r).key, a.stalls_per_iteration(r))
               : fmt::format(" {} n/a", stall_info(r).key);
  };
  for (StallReason r : kDataAccessStalls) add(r);
  for (StallReason r : kFetchStalls) add(r);
  return out + "\n";
}

// Which clocks of a divide or square root in the FP unit a row's clocks are, "fdiv 3-10 of
// 19"; empty outside it.
std::string unit_clocks_text(const IssueRecord* divide, Cycle c, uint32_t clocks) {
  if (!divide || c < divide->start) return "";
  const Cycle first = c - divide->start + 1,
              last = std::min<Cycle>(first + clocks - 1, divide->unit_clocks);
  if (first > divide->unit_clocks) return "";
  const std::string& text = divide->insn->text;
  const std::string name = text.substr(0, text.find(' '));
  return first == last ? fmt::format("{} {} of {}", name, first, divide->unit_clocks)
                       : fmt::format("{} {}-{} of {}", name, first, last, divide->unit_clocks);
}

// One row per clock: the issue clock of each slot shows its U and V instructions and why
// nothing went to V; the clocks lost before it (flush, AGI, prefix decode) and the extra
// EX clocks after it get a row per reason that names it, its clocks folded into a range.
// When the iteration divides, an FP unit column shows which clocks of the divide each row
// runs beside (12.3).
std::string pairs_text(const Analysis& a) {
  const auto& recs = a.last_iteration();
  if (recs.empty()) return "no complete iteration\n";
  const Cycle base = recs.front().start - front_stall_cycles(recs.front());
  std::string out =
      fmt::format("iteration {} (clocks counted from its first)\n", recs.front().iteration);
  // The columns are as wide as the widest instruction of the sample.
  size_t width = 12;
  for (const IssueRecord& r : recs) width = std::max(width, r.insn->text.size());
  const bool divides =
      std::any_of(recs.begin(), recs.end(), [](const IssueRecord& r) { return r.unit_clocks > 0; });
  const size_t unit_width = divides ? 22 : 0;
  const IssueRecord* divide = nullptr;  // the last divide or square root issued
  auto row = [&](Cycle c, uint32_t clocks, const std::string& u, const std::string& v,
                 const std::string& why) {
    const std::string at = clocks > 1 ? fmt::format("{}-{}", c - base, c - base + clocks - 1)
                                      : std::to_string(c - base);
    std::string line = fmt::format("{:>9}  {:<{}} {:<{}} ", at, u, width, v, width);
    if (divides) line += fmt::format("{:<{}} ", unit_clocks_text(divide, c, clocks), unit_width);
    line += why;
    line.erase(line.find_last_not_of(' ') + 1);  // a paired row has no reason to pad
    out += line + "\n";
  };
  out += fmt::format("{:>9}  {:<{}} {:<{}} ", "clock", "U pipe", width, "V pipe", width);
  if (divides) out += fmt::format("{:<{}} ", "FP unit", unit_width);
  out += "why nothing paired / what the clock waits for\n";
  for (size_t i = 0; i < recs.size(); ++i) {
    const IssueRecord& u = recs[i];
    if (u.pipe != Pipe::U) continue;
    const IssueRecord* v =
        (i + 1 < recs.size() && recs[i + 1].partner == static_cast<int64_t>(u.seq)) ? &recs[i + 1]
                                                                                    : nullptr;
    Cycle c = u.start - front_stall_cycles(u);
    if (u.unit_clocks) divide = &u;
    for (int k = 0; k < u.stall_count; ++k) {
      const StallEntry& st = u.stalls[static_cast<size_t>(k)];
      if (!before_ex(st.reason)) continue;
      std::string why(stall_info(st.reason).key);
      if (st.gpr != kNoGpr)
        why += fmt::format(": {} written in the previous clock", gpr_name(st.gpr));
      else if (st.culprit)
        why += fmt::format(": {}", st.culprit->text);
      row(c, st.clocks, "-", "-", why);
      c += st.clocks;
    }
    row(c++, 1, u.insn->text, v ? v->insn->text : "-",
        v ? "" : describe(u.verdict, *u.insn, u.next));
    for (int k = 0; k < u.stall_count; ++k) {
      const StallEntry& st = u.stalls[static_cast<size_t>(k)];
      if (before_ex(st.reason)) continue;
      const std::string why =
          fmt::format("{}: the slot takes {} clocks", stall_info(st.reason).key, u.ex_clocks);
      row(c, st.clocks, "...", v ? "..." : "-", why);
      c += st.clocks;
    }
  }
  if (a.sample_dropped())
    out += fmt::format("(the iteration's first {} instructions; {} more not kept)\n", recs.size(),
                       a.sample_dropped());
  return out;
}

std::string timeline_text(const Analysis& a) {
  const auto& recs = a.timeline();
  std::string out =
      "Legend: U/V = starts EX in that pipe, = further EX clocks of the instruction,\n"
      "        ~ waits for its pair partner, and the clocks lost to each reason:\n";
  const bool fp_code = ran_fp_code(a);
  if (fp_code)
    out += "        : = a divide or square root still running in the FP unit, while later "
           "instructions issue (12.3)\n";
  for (int r = 0; r < kStallReasonCount; ++r) {
    const auto reason = static_cast<StallReason>(r);
    if (reason == StallReason::MultiCycle || reason == StallReason::ImperfectPair) continue;
    if (is_fp_stall(reason) && !fp_code) continue;
    out += fmt::format("        {} = {}\n", stall_info(reason).glyph, stall_info(reason).legend);
  }
  if (recs.empty()) return out;
  Cycle last = 0;
  for (const auto& r : recs) last = std::max<Cycle>(last, r.start + r.ex_clocks);
  const Cycle width = std::min<Cycle>(last, a.options().timeline_cycles);
  out += fmt::format(
      "\niter  idx  clock 0..{}{}\n", width,
      width < last || a.timeline_cut()
          ? fmt::format(" (cut at --timeline-max-cycles {})", a.options().timeline_cycles)
          : "");
  const IssueRecord* slot_u = nullptr;  // a slot's stalls are all on its U member
  for (const auto& r : recs) {
    if (r.pipe == Pipe::U) slot_u = &r;
    const IssueRecord& stalls = r.pipe == Pipe::V && slot_u ? *slot_u : r;
    std::string row(static_cast<size_t>(width), ' ');
    auto put = [&](Cycle at, char glyph) {
      if (at < width) row[static_cast<size_t>(at)] = glyph;
    };
    // Front stalls sit in the clocks right before EX, flush first.
    Cycle pos = r.start;
    for (int i = stalls.stall_count - 1; i >= 0; --i) {
      const StallEntry& s = stalls.stalls[static_cast<size_t>(i)];
      if (!before_ex(s.reason) || r.pipe == Pipe::V) continue;
      for (uint16_t k = 0; k < s.clocks && pos > 0; ++k) put(--pos, stall_info(s.reason).glyph);
    }
    // EX: the instruction's own clocks, its wait for the partner, then the memory system's.
    uint32_t memory = 0;
    for (int i = 0; i < stalls.stall_count; ++i)
      if (is_memory_stall(stalls.stalls[static_cast<size_t>(i)].reason) &&
          !before_ex(stalls.stalls[static_cast<size_t>(i)].reason))
        memory += stalls.stalls[static_cast<size_t>(i)].clocks;
    const uint32_t length = r.ex_clocks > memory ? r.ex_clocks - memory : 1;
    const uint32_t own = std::max<uint16_t>(1, ex_clocks(*r.insn, r.rep));
    for (uint32_t k = 0; k < length; ++k)
      put(r.start + k, k == 0 ? (r.pipe == Pipe::U ? 'U' : 'V') : k < own ? '=' : '~');
    for (uint32_t k = length; k < r.unit_clocks; ++k) put(r.start + k, ':');
    Cycle at = r.start + length;
    for (int i = 0; i < stalls.stall_count; ++i) {
      const StallEntry& s = stalls.stalls[static_cast<size_t>(i)];
      if (!is_memory_stall(s.reason) || before_ex(s.reason)) continue;
      for (uint16_t k = 0; k < s.clocks; ++k) put(at++, stall_info(s.reason).glyph);
    }
    out +=
        fmt::format("{:>4} {:>4}  {}  {}\n", r.iteration, a.index_of(*r.insn), row, r.insn->text);
  }
  return out;
}

std::string bottlenecks_text(const std::vector<Saving>& savings) {
  std::string out = "Bottlenecks: clocks per steady iteration saved if the effect were free\n";
  for (const Saving& s : savings)
    out += fmt::format("  {:<26} {:>6}\n", s.effect,
                       s.clocks ? fmt::format("{:.2f}", *s.clocks) : std::string("n/a"));
  return out;
}

}  // namespace p5
