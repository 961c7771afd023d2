#pragma once
#include <nlohmann/json.hpp>

#include "core/diag.h"
#include "core/machine_config.h"
#include "report/analysis.h"
#include "report/view_registry.h"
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

// The analyze views' JSON (the registry's functions, report/view_registry.h): the
// summary; a row per instruction (lines[i] is the source line of static instruction i);
// the timeline's records; what each effect made free saves.
nlohmann::json summary_json(const Analysis& a);
// `files` as instruction_info_text's: a `file` beside each `line` when there are several.
nlohmann::json instructions_json(const Analysis& a, const std::vector<int>& lines,
                                 const std::vector<std::string>& files = {});
nlohmann::json timeline_json(const Analysis& a);
nlohmann::json bottlenecks_json(const std::vector<Saving>& savings);

// What every report document starts with: schema, p5sim version, the parameters of the
// run (as the driver gives them) and the machine.
nlohmann::json report_document(const nlohmann::json& parameters, const MachineConfig& m);
// The document of a run that failed before it had figures: schema, version and `error`.
nlohmann::json error_document(const Diag& d);
// The machine options of `analyze` and `render` (the preset and the effects made free) as
// a report's `parameters` hold them.
void add_machine_parameters(nlohmann::json& parameters, const MachineConfig& m);

}  // namespace p5
