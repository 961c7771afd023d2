// The RUN/CHECK parser and evaluator on arbitrary text: no crash, no exception escaping, no
// undefined behaviour (the build adds ASan and UBSan). Every check the parser accepts is
// evaluated against a report, described, and updated, as `p5sim check` does with it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "report/checks.h"

namespace {

const nlohmann::json& report() {
  static const nlohmann::json doc = nlohmann::json::parse(R"({
    "schema": 1,
    "summary": {"ticks_per_iteration": 6.0, "stalls": {"agi": 0.5}, "loop": null},
    "instructions": [{"asm": "dec ecx", "executed": 100, "paired": true}],
    "workload": {"mismatched_pixels": 0, "texel_error_mean": 0.488},
    "error": {"kind": "input", "message": "m", "file": "f.asm", "line": 3, "notes": ["n"]}
  })");
  return doc;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const p5::ParsedChecks parsed = p5::parse_checks("fuzz.asm", text);
  for (const p5::RunBlock& block : parsed.blocks)
    for (const p5::Check& c : block.checks) {
      const nlohmann::json* actual = p5::json_at(report(), c.path);
      const nlohmann::json value = actual ? *actual : nlohmann::json();
      p5::evaluate(c, value);
      p5::describe_expectation(c);
      p5::updated_value(c, value);
    }
  for (const p5::Diag& d : parsed.errors) d.format();
  p5::report_error(report()["error"]);
  p5::printable(text);
  return 0;
}
