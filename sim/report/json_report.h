#pragma once
#include <nlohmann/json.hpp>

#include "core/diag.h"
#include "core/machine_config.h"
#include "report/analysis.h"
#include "timing/memory_counters.h"

namespace p5 {

inline constexpr int kJsonSchemaVersion = 1;

// The `error` object every subcommand's JSON carries when it failed: kind, message, file,
// line, address (null when unknown) and notes.
nlohmann::json error_json(const Diag& d);

// A document as printed on stdout: indented, with bytes that are not UTF-8 (a Latin-1 file
// name, say) replaced rather than aborting the dump.
std::string json_text(const nlohmann::json& doc);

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
