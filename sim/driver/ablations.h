#pragma once
#include <vector>

#include "driver/analyze_session.h"
#include "report/view_registry.h"

namespace p5 {

// --bottlenecks. The run of `options` again with each effect made free in turn, and the clocks per
// steady iteration each saves against `base`, the run of `options` itself.
std::vector<Saving> run_bottlenecks(const AnalyzeOptions& options, const Analysis& base);

}  // namespace p5
