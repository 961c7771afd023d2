#include "report/run_report.h"

#include "report/json_report.h"

#include <fmt/format.h>

namespace p5 {
namespace {

constexpr struct {
  uint32_t bit;
  const char* name;
} kFlagNames[] = {{eflags::CF, "cf"}, {eflags::PF, "pf"}, {eflags::AF, "af"}, {eflags::ZF, "zf"},
                  {eflags::SF, "sf"}, {eflags::DF, "df"}, {eflags::OF, "of"}};

std::string flag_letters(uint32_t f) {
  std::string out;
  for (auto [bit, name] : kFlagNames) {
    if (!out.empty()) out += ' ';
    out += fmt::format("{}={}", name, (f & bit) ? 1 : 0);
  }
  return out;
}

}  // namespace

std::string trace_line(const Program& program, const CpuState& after, const Insn& in,
                       const Effects& fx) {
  std::string line = fmt::format("{:08x}  {:<24} {:<28}", in.addr, in.hex_bytes(), in.text);
  for (uint8_t g = 0; g < kGprCount; ++g)
    if (in.regs_written.has_gpr(g)) line += fmt::format(" {}={:08x}", gpr_name(g), after.gpr[g]);
  for (int i = 0; i < fx.access_count; ++i) {
    const MemAccess& a = fx.accesses[static_cast<size_t>(i)];
    line += fmt::format(" [{} {:08x}:{}]", a.write ? "w" : "r", a.addr, a.size);
  }
  if (fx.branch_taken) line += fmt::format(" -> {:08x}", fx.next_eip);
  const int src = program.line_at(in.addr);
  if (src) line += fmt::format("  ; line {}", src);
  return line;
}

nlohmann::json trace_json(const Program& program, const CpuState& after, const Insn& in,
                          const Effects& fx) {
  nlohmann::json writes = nlohmann::json::object();
  for (uint8_t g = 0; g < kGprCount; ++g)
    if (in.regs_written.has_gpr(g)) writes[std::string(gpr_name(g))] = after.gpr[g];
  nlohmann::json accesses = nlohmann::json::array();
  for (int i = 0; i < fx.access_count; ++i) {
    const MemAccess& a = fx.accesses[static_cast<size_t>(i)];
    accesses.push_back(
        {{"kind", a.write ? "write" : "read"}, {"address", a.addr}, {"size", a.size}});
  }
  nlohmann::json t = {{"address", in.addr},
                      {"bytes", in.hex_bytes()},
                      {"text", in.text},
                      {"writes", writes},
                      {"accesses", accesses}};
  if (fx.branch_taken) t["branch_target"] = fx.next_eip;
  if (const int line = program.line_at(in.addr)) t["line"] = line;
  return t;
}

std::string run_text(const CpuState& cpu, const RunOutcome& o) {
  std::string out;
  if (o.stop == StopReason::StepLimit)
    out = "machine state at the step limit:\n";
  else if (is_abort(o.stop))
    out = "machine state at the fault:\n";
  for (uint8_t g = 0; g < kGprCount; g += 4)
    out += fmt::format("{}={:08x}  {}={:08x}  {}={:08x}  {}={:08x}\n", gpr_name(g), cpu.gpr[g],
                       gpr_name(g + 1), cpu.gpr[g + 1u], gpr_name(g + 2), cpu.gpr[g + 2u],
                       gpr_name(g + 3), cpu.gpr[g + 3u]);
  out +=
      fmt::format("eip={:08x}  eflags={:08x}  {}\n", cpu.eip, cpu.eflags, flag_letters(cpu.eflags));
  out += fmt::format("instructions: {}\nexit: {}\n", o.steps, o.exit_reason);
  return out;
}

nlohmann::json run_json(const CpuState& cpu, const RunOutcome& o) {
  nlohmann::json regs;
  for (uint8_t g = 0; g < kGprCount; ++g) regs[std::string(gpr_name(g))] = cpu.gpr[g];
  regs["eip"] = cpu.eip;
  nlohmann::json flags;
  for (auto [bit, name] : kFlagNames) flags[name] = (cpu.eflags & bit) ? 1 : 0;
  nlohmann::json exit = {{"reason", o.exit_reason}};
  if (o.exit_address) exit["address"] = *o.exit_address;
  nlohmann::json doc = {{"registers", regs},
                        {"eflags", cpu.eflags},
                        {"flags", flags},
                        {"instructions", o.steps},
                        {"exit", exit}};
  if (o.error) doc["error"] = error_json(*o.error);
  if (!o.warnings.empty()) {
    doc["warnings"] = nlohmann::json::array();
    for (const Diag& w : o.warnings) doc["warnings"].push_back(error_json(w));
  }
  if (!o.notes.empty()) doc["notes"] = o.notes;
  if (o.trace) doc["trace"] = *o.trace;
  return doc;
}

}  // namespace p5
