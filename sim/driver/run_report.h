#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "driver/run_session.h"

namespace p5 {

// `p5sim run` output: the final state as text or JSON, and one trace line per step.
std::string format_trace_line(const Program& program, const CpuState& after, const Step& step);
std::string format_run_text(const CpuState& cpu, uint64_t steps, const Step& last);
nlohmann::json run_json(const CpuState& cpu, uint64_t steps, const Step& last,
                        const std::optional<Diag>& error);

}  // namespace p5
