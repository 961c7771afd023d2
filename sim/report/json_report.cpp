#include "report/json_report.h"

#include "report/text_views.h"

namespace p5 {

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
          {"perfect_dcache", m.perfect_dcache}};
}

namespace {

nlohmann::json record_json(const Analysis& a, const IssueRecord& r) {
  nlohmann::json stalls = nlohmann::json::array();
  for (int i = 0; i < r.stall_count; ++i) {
    const StallEntry& s = r.stalls[static_cast<size_t>(i)];
    stalls.push_back({{"reason", stall_info(s.reason).key},
                      {"cycles", s.cycles},
                      {"register", s.gpr == kNoGpr ? nlohmann::json() : nlohmann::json(gpr_name(s.gpr))}});
  }
  const bool alone = r.pipe == Pipe::U && r.partner < 0;
  return {{"seq", r.seq},
          {"iteration", r.iteration},
          {"index", a.index_of(r.insn->addr)},
          {"asm", r.insn->text},
          {"cycle", r.cycle},
          {"cycles", r.cycles},
          {"pipe", r.pipe == Pipe::U ? "U" : "V"},
          {"paired_with", r.partner >= 0 ? nlohmann::json(r.partner) : nlohmann::json()},
          {"why_not_paired", alone ? nlohmann::json(describe(r.verdict, *r.insn, r.next)) : nlohmann::json()},
          {"why_not_paired_rule", alone ? nlohmann::json(pair_rule_key(r.verdict.rule)) : nlohmann::json()},
          {"mispredicted", r.mispredicted},
          {"stalls", stalls}};
}

}  // namespace

nlohmann::json analysis_json(const Analysis& a, const std::vector<int>& lines,
                             const nlohmann::json& parameters, const MachineConfig& m,
                             bool with_timeline) {
  nlohmann::json stalls = nlohmann::json::object();
  for (int r = 0; r < kStallReasonCount; ++r) {
    const auto reason = static_cast<StallReason>(r);
    stalls[std::string(stall_info(reason).key)] = a.stalls_per_iteration(reason);
  }
  nlohmann::json summary = {
      {"iterations", a.iterations_done()},
      {"warmup", std::min(a.options().warmup, a.iterations_done())},
      {"cycles", a.cycles()},
      {"ticks_per_iteration", a.ticks_per_iteration()},
      {"ticks_per_iteration_cold", a.ticks_per_iteration_cold()},
      {"instructions", a.instructions()},
      {"pair_rate", a.instructions() ? static_cast<double>(a.paired_instructions()) / a.instructions() : 0.0},
      {"stalls", stalls}};
  nlohmann::json insns = nlohmann::json::array();
  for (size_t i = 0; i < a.statics().size(); ++i) {
    const Insn& in = a.statics()[i];
    const auto& p = a.per_instruction(static_cast<int>(i));
    nlohmann::json refusals = nlohmann::json::object();
    for (size_t k = 0; k < p.refusals.size(); ++k)
      if (p.refusals[k]) refusals[std::string(pair_rule_key(static_cast<PairRule>(k)))] = p.refusals[k];
    insns.push_back({{"index", i},
                     {"address", in.addr},
                     {"bytes", in.hex_bytes()},
                     {"asm", in.text},
                     {"line", i < lines.size() ? lines[i] : 0},
                     {"pair_class", pair_class_name(in.pair)},
                     {"clocks", in.clocks},
                     {"executed", p.executed},
                     {"in_u", p.in_u},
                     {"in_v", p.in_v},
                     {"not_paired", refusals}});
  }
  nlohmann::json doc = {{"schema", kJsonSchemaVersion},
                        {"p5sim_version", P5SIM_VERSION},
                        {"parameters", parameters},
                        {"machine", machine_json(m)},
                        {"summary", summary},
                        {"instructions", insns}};
  if (with_timeline) {
    nlohmann::json t = nlohmann::json::array();
    for (const auto& r : a.timeline()) t.push_back(record_json(a, r));
    doc["timeline"] = t;
  }
  return doc;
}

}  // namespace p5
