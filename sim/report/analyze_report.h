#pragma once
#include <nlohmann/json.hpp>

#include <string>

#include "core/machine_config.h"
#include "report/view_registry.h"

namespace p5 {

// `p5sim analyze`'s report, put together from the views of the registry.

// The file and its mode (loop or block), then every view shown as text, in registry order.
std::string analyze_text(const ViewInputs& in, const ViewChoice& choice, const std::string& file,
                         bool loop);
// The document: schema, version, parameters and machine, then every view shown as JSON.
nlohmann::json analyze_json(const ViewInputs& in, const ViewChoice& choice,
                            const nlohmann::json& parameters, const MachineConfig& m);
// --ticks-only: the steady clocks per iteration alone, `n/a` without a steady state.
std::string ticks_only_text(const Analysis& a);
// The `note:` lines for stderr: what ran is not the file's code, the code stopped before
// the requested iterations (and the warm-up shrank), there is no steady state.
std::string analyze_notes(const Analysis& a, bool mem_over_code);

}  // namespace p5
