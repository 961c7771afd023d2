#pragma once
#include <nlohmann/json.hpp>

#include "core/machine_config.h"
#include "report/analysis.h"
#include "timing/memory_counters.h"

namespace p5 {

inline constexpr int kJsonSchemaVersion = 1;

// Every MachineConfig field, so that a report says which machine produced it.
nlohmann::json machine_json(const MachineConfig& m);

// The memory hierarchy's counters: the report's `memory` object.
nlohmann::json memory_json(const MemoryCounters& c);

// The `p5sim analyze --json` document: schema, parameters (as the driver gives them),
// machine, p5sim version, summary, static instructions and, when asked, the timeline.
// lines[i] is the source line of static instruction i.
nlohmann::json analysis_json(const Analysis& a, const std::vector<int>& lines,
                             const nlohmann::json& parameters, const MachineConfig& m,
                             bool with_timeline);

}  // namespace p5
