#include "report/run_report.h"

#include "report/json_report.h"

#include <fmt/format.h>

#include <cmath>
#include <cstring>

namespace p5 {
namespace {

// An x87 register's value as the host's long double (the same 80-bit format on x86-64),
// and its class beyond a plain normal or zero, if any.
long double host_value(const F80& v) {
  long double d = 0;
  std::memcpy(&d, &v.significand, 8);
  std::memcpy(reinterpret_cast<char*>(&d) + 8, &v.sign_exponent, 2);
  return d;
}
const char* value_class(const F80& v) {
  if (v.exponent() == 0x7FFF) return (v.significand << 1) == 0 ? "inf" : "nan";
  if (v.exponent() == 0) return v.significand == 0 ? nullptr : "denormal";
  return (v.significand >> 63) != 0 ? nullptr : "unsupported";  // an unnormal
}
std::string raw_hex(const F80& v) {
  return fmt::format("{:04x}{:016x}", v.sign_exponent, v.significand);
}
std::string value_text(const F80& v) {
  const char* c = value_class(v);
  if (c && std::strcmp(c, "denormal") != 0) return fmt::format("{} ({})", c, raw_hex(v));
  return fmt::format("{}", static_cast<double>(host_value(v)));
}

// The x87 registers an instruction changed (numbered as after it), and the status word
// when it changed: what the trace shows of an FP instruction.
std::string fpu_changes_text(const X87State& before, const X87State& after) {
  std::string out;
  for (unsigned i = 0; i < 8; ++i) {
    const unsigned p = after.physical(i);
    const bool now_full = !after.is_empty(i);
    if (now_full && ((before.empty >> p & 1) || !(before.regs[p] == after.regs[p])))
      out += fmt::format(" st{}={}", i, value_text(after.regs[p]));
  }
  if (before.status != after.status) out += fmt::format(" sw={:04x}", after.status);
  return out;
}
nlohmann::json fpu_changes_json(const X87State& before, const X87State& after) {
  nlohmann::json out = nlohmann::json::object();
  for (unsigned i = 0; i < 8; ++i) {
    const unsigned p = after.physical(i);
    if (!after.is_empty(i) && ((before.empty >> p & 1) || !(before.regs[p] == after.regs[p])))
      out[fmt::format("st{}", i)] = raw_hex(after.regs[p]);
  }
  if (before.status != after.status) out["status"] = after.status;
  return out;
}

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

nlohmann::json fpu_json(const X87State& f) {
  nlohmann::json st = nlohmann::json::array();
  for (unsigned i = 0; i < 8; ++i) {
    const F80& v = f.st(i);
    nlohmann::json r = {{"raw", raw_hex(v)}, {"empty", f.is_empty(i)}};
    const char* c = value_class(v);
    if (c) r["class"] = c;
    const bool finite = !c || std::strcmp(c, "denormal") == 0;
    r["value"] = finite ? nlohmann::json(static_cast<double>(host_value(v))) : nlohmann::json();
    st.push_back(r);
  }
  return {{"control", f.control},
          {"status", f.status},
          {"tag", f.tag_word()},
          {"top", f.top()},
          {"st", st}};
}

std::string trace_line(const Program& program, const CpuState& after, const Insn& in,
                       const Effects& fx, const X87State& fpu_before) {
  std::string line = fmt::format("{:08x}  {:<24} {:<28}", in.addr, in.hex_bytes(), in.text);
  for (uint8_t g = 0; g < kGprCount; ++g)
    if (in.regs_written.has_gpr(g)) line += fmt::format(" {}={:08x}", gpr_name(g), after.gpr[g]);
  if (has_trait(in.op, OpTrait::X87)) line += fpu_changes_text(fpu_before, after.fpu);
  for (int i = 0; i < fx.access_count; ++i) {
    const MemAccess& a = fx.accesses[static_cast<size_t>(i)];
    line += fmt::format(" [{} {:08x}:{}]", a.write ? "w" : "r", a.addr, a.size);
  }
  if (fx.branch_taken) line += fmt::format(" -> {:08x}", fx.next_eip);
  const int src = program.line_at(in.addr);
  if (src && program.files().size() > 1)
    line += fmt::format("  ; {}:{}", program.file_at(in.addr), src);
  else if (src)
    line += fmt::format("  ; line {}", src);
  return line;
}

nlohmann::json trace_json(const Program& program, const CpuState& after, const Insn& in,
                          const Effects& fx, const X87State& fpu_before) {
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
  if (const int line = program.line_at(in.addr)) {
    t["line"] = line;
    if (program.files().size() > 1) t["file"] = program.file_at(in.addr);
  }
  if (has_trait(in.op, OpTrait::X87)) t["fpu_writes"] = fpu_changes_json(fpu_before, after.fpu);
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
  if (o.used_fpu) {
    const X87State& f = cpu.fpu;
    out += fmt::format("fpu: control={:04x}  status={:04x}  tag={:04x}  top={}\n", f.control,
                       f.status, f.tag_word(), f.top());
    for (unsigned i = 0; i < 8; ++i)
      if (!f.is_empty(i)) out += fmt::format("st{}={}\n", i, value_text(f.st(i)));
  }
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
  nlohmann::json doc = {{"registers", regs}, {"eflags", cpu.eflags},
                        {"flags", flags},    {"instructions", o.steps},
                        {"exit", exit},      {"fpu", fpu_json(cpu.fpu)}};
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
