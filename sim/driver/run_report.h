#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "driver/run_session.h"

namespace p5 {

// `p5sim run` output: the final state as text or JSON, and one trace line (or trace
// object, for --trace --json) per step.
std::string format_trace_line(const Program& program, const CpuState& after, const Step& step);
nlohmann::json trace_json(const Program& program, const CpuState& after, const Step& step);

// How a run ended, beyond the machine state: the error of an aborted run, warnings (the
// stack left its region), notes (what RDTSC returned) and, with --trace --json, the trace.
struct RunOutcome {
  uint64_t steps = 0;
  Step last;
  std::optional<Diag> error;
  std::vector<Diag> warnings;
  std::vector<std::string> notes;
  std::optional<nlohmann::json> trace;
};
// An aborted run's registers are labelled as the machine state at the stop.
std::string format_run_text(const CpuState& cpu, const RunOutcome& outcome);
nlohmann::json run_json(const CpuState& cpu, const RunOutcome& outcome);

}  // namespace p5
