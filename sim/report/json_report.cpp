#include "report/json_report.h"

namespace p5 {

nlohmann::json error_json(const Diag& d) {
  nlohmann::json e = {{"kind", diag_kind_name(d.kind)},
                      {"message", d.message},
                      {"file", d.file.empty() ? nlohmann::json() : nlohmann::json(d.file)},
                      {"line", d.line > 0 ? nlohmann::json(d.line) : nlohmann::json()},
                      {"address", d.address ? nlohmann::json(*d.address) : nlohmann::json()},
                      {"notes", d.notes}};
  // NASM's later errors, each at its own line.
  if (!d.more.empty()) {
    e["more"] = nlohmann::json::array();
    for (const Diag& m : d.more) e["more"].push_back(error_json(m));
  }
  return e;
}

std::string json_text(const nlohmann::json& doc) {
  return doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

nlohmann::json machine_json(const MachineConfig& m) {
  return {{"name", m.name},
          {"cpuid_signature", m.cpuid_signature},
          {"cpuid_features", m.cpuid_features},
          {"pairing", m.pairing},
          {"max_pair_length", m.max_pair_length},
          {"first_execution_rule", m.first_execution_rule},
          {"agi", m.agi},
          {"agi_clocks", m.agi_clocks},
          {"prefix_clocks", m.prefix_clocks},
          {"prefix_shadow_slots", m.prefix_shadow_slots},
          {"perfect_btb", m.perfect_btb},
          {"btb_sets", m.btb_sets},
          {"btb_ways", m.btb_ways},
          {"jcc_mispredict_u", m.jcc_mispredict_u},
          {"jcc_mispredict_v", m.jcc_mispredict_v},
          {"other_mispredict", m.other_mispredict},
          {"misapplied_penalty", m.misapplied_penalty},
          {"perfect_dcache", m.perfect_dcache},
          {"perfect_icache", m.perfect_icache},
          {"line_bytes", m.line_bytes},
          {"l1d_bytes", m.l1d_bytes},
          {"l1d_ways", m.l1d_ways},
          {"l1i_bytes", m.l1i_bytes},
          {"l1i_ways", m.l1i_ways},
          {"l2_bytes", m.l2_bytes},
          {"l2_ways", m.l2_ways},
          {"l2_fill_clocks", m.l2_fill_clocks},
          {"ram_fill_clocks", m.ram_fill_clocks},
          {"bus_write_clocks", m.bus_write_clocks},
          {"writeback_clocks", m.writeback_clocks},
          {"write_buffers", m.write_buffers},
          {"bank_conflict_clocks", m.bank_conflict_clocks},
          {"misaligned_clocks", m.misaligned_clocks},
          {"smc_clocks", m.smc_clocks},
          {"free_pairing_rules", m.free_pairing_rules},
          {"single_clock_ex", m.single_clock_ex},
          {"free_data_fills", m.free_data_fills},
          {"free_write_buffers", m.free_write_buffers},
          {"free_fp_waits", m.free_fp_waits}};
}

namespace {

// The clocks an instruction's data accesses cost, by reason.
nlohmann::json memory_stalls(const Analysis::PerInstruction& p) {
  nlohmann::json out = nlohmann::json::object();
  for (StallReason r : kDataAccessStalls)
    out[std::string(stall_info(r).key)] = p.caused[static_cast<size_t>(r)];
  return out;
}

nlohmann::json record_json(const Analysis& a, const IssueRecord& r) {
  nlohmann::json stalls = nlohmann::json::array();
  for (int i = 0; i < r.stall_count; ++i) {
    const StallEntry& s = r.stalls[static_cast<size_t>(i)];
    stalls.push_back(
        {{"reason", stall_info(s.reason).key},
         {"cycles", s.clocks},
         {"register", s.gpr == kNoGpr ? nlohmann::json() : nlohmann::json(gpr_name(s.gpr))}});
  }
  const bool alone = r.pipe == Pipe::U && r.partner < 0;
  return {{"seq", r.seq},
          {"iteration", r.iteration},
          {"index", a.index_of(*r.insn)},
          {"asm", r.insn->text},
          {"cycle", r.start},
          {"cycles", r.ex_clocks},
          {"pipe", r.pipe == Pipe::U ? "U" : "V"},
          {"paired_with", r.partner >= 0 ? nlohmann::json(r.partner) : nlohmann::json()},
          {"why_not_paired",
           alone ? nlohmann::json(describe(r.verdict, *r.insn, r.next)) : nlohmann::json()},
          {"why_not_paired_rule",
           alone ? nlohmann::json(pair_rule_key(r.verdict.rule)) : nlohmann::json()},
          {"mispredicted", r.mispredicted},
          {"stalls", stalls}};
}

}  // namespace

nlohmann::json memory_json(const MemoryCounters& c) {
  return {{"l1d_reads", c.reads},       {"l1d_read_misses", c.read_misses},
          {"l1d_writes", c.writes},     {"l1d_write_misses", c.write_misses},
          {"l2_hits", c.l2_hits},       {"l2_misses", c.l2_misses},
          {"writebacks", c.writebacks}, {"misaligned", c.misaligned},
          {"code_fills", c.code_fills}, {"code_writes", c.code_writes}};
}

nlohmann::json summary_json(const Analysis& a) {
  const bool steady = a.has_steady_state();
  // A steady figure, or null when no iteration followed the warm-up.
  auto steady_figure = [&](double v) { return steady ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json stalls = nlohmann::json::object();
  for (int r = 0; r < kStallReasonCount; ++r) {
    const auto reason = static_cast<StallReason>(r);
    stalls[std::string(stall_info(reason).key)] = steady_figure(a.stalls_per_iteration(reason));
  }
  nlohmann::json summary = {
      {"iterations", a.iterations_done()},
      {"warmup", a.warmup()},
      {"steady_iterations", a.steady_iterations()},
      {"cycles", a.cycles()},
      {"ticks_per_iteration", steady_figure(a.ticks_per_iteration())},
      {"ticks_per_iteration_cold", a.ticks_per_iteration_cold()},
      {"instructions", a.instructions()},
      {"instructions_per_iteration", steady_figure(a.steady_instructions_per_iteration())},
      {"pair_rate",
       a.instructions() ? static_cast<double>(a.paired_instructions()) / a.instructions() : 0.0},
      {"pair_rate_steady", steady_figure(a.steady_pair_rate())},
      {"stalls", stalls}};
  const IterationFacts& f = a.facts();
  if (!f.rule.empty()) {
    summary["requested"] = {{"iterations", f.requested}, {"warmup", f.warmup_requested}};
    summary["loop"] = f.branch ? nlohmann::json{{"rule", f.rule},
                                                {"address", *f.branch},
                                                {"line", f.branch_line},
                                                {"asm", f.branch_text},
                                                {"executions", a.iterations_done()}}
                               : nlohmann::json();
    // How the code stopped before the requested iterations, if it did.
    summary["stopped"] =
        a.iterations_done() < f.requested
            ? nlohmann::json{{"after", a.iterations_done()},
                             {"by", f.ended.empty() ? nlohmann::json() : nlohmann::json(f.ended)}}
            : nlohmann::json();
  }
  return summary;
}

nlohmann::json instructions_json(const Analysis& a, const std::vector<int>& lines,
                                 const std::vector<std::string>& files) {
  nlohmann::json insns = nlohmann::json::array();
  for (size_t i = 0; i < a.rows().size(); ++i) {
    const Analysis::Row& row = a.rows()[i];
    const Insn& in = *row.insn;
    const auto& p = a.per_instruction(static_cast<int>(i));
    nlohmann::json refusals = nlohmann::json::object();
    for (size_t k = 0; k < p.refusals.size(); ++k)
      if (p.refusals[k])
        refusals[std::string(pair_rule_key(static_cast<PairRule>(k)))] = p.refusals[k];
    const bool has_line =
        row.static_index >= 0 && static_cast<size_t>(row.static_index) < lines.size();
    insns.push_back(
        {{"index", i},
         {"address", in.addr},
         {"version", row.version},
         {"bytes", in.hex_bytes()},
         {"asm", in.text},
         {"line", has_line ? nlohmann::json(lines[static_cast<size_t>(row.static_index)])
                           : nlohmann::json()},
         {"pair_class", pair_class_name(in.pair)},
         {"clocks", in.clocks},
         {"executed", p.executed},
         {"in_u", p.in_u},
         {"in_v", p.in_v},
         {"alone", p.alone},
         {"not_paired", refusals},
         {"accesses", p.accesses},
         {"l1_misses", p.l1_misses},
         {"memory_stalls", memory_stalls(p)}});
    if (row.static_index >= 0 && static_cast<size_t>(row.static_index) < files.size())
      insns.back()["file"] = files[static_cast<size_t>(row.static_index)];
  }
  return insns;
}

nlohmann::json timeline_json(const Analysis& a) {
  nlohmann::json t = nlohmann::json::array();
  for (const auto& r : a.timeline()) t.push_back(record_json(a, r));
  return t;
}

nlohmann::json bottlenecks_json(const std::vector<Saving>& savings) {
  nlohmann::json out = nlohmann::json::object();
  for (const Saving& s : savings)
    out[std::string(s.effect)] = s.clocks ? nlohmann::json(*s.clocks) : nlohmann::json();
  return out;
}

nlohmann::json report_document(const nlohmann::json& parameters, const MachineConfig& m) {
  return {{"schema", kJsonSchemaVersion},
          {"p5sim_version", P5SIM_VERSION},
          {"parameters", parameters},
          {"machine", machine_json(m)}};
}

nlohmann::json error_document(const Diag& d) {
  return {
      {"schema", kJsonSchemaVersion}, {"p5sim_version", P5SIM_VERSION}, {"error", error_json(d)}};
}

void add_machine_parameters(nlohmann::json& p, const MachineConfig& m) {
  p["cpu"] = m.name;
  p["perfect_dcache"] = m.perfect_dcache;
  p["perfect_icache"] = m.perfect_icache;
  p["perfect_btb"] = m.perfect_btb;
  p["no_agi"] = !m.agi;
  p["no_pairing"] = !m.pairing;
}

}  // namespace p5
