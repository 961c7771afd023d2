#pragma once
#include <string>
#include <vector>

#include "report/analysis.h"
#include "report/view_registry.h"
#include "timing/memory_counters.h"

namespace p5 {

// The text views of `p5sim analyze` (fmt), each derived from the Analysis (and the
// registry's functions, report/view_registry.h).
// Which loop was measured, then the figures, each labelled steady or whole run.
std::string summary_text(const Analysis& a);
// One row per instruction (and per other version of the code that ran at an address):
// lines[i] is the source line of static instruction i.
// `files`: each static instruction's source file when the program has several (then shown
// after the instruction), else empty.
std::string instruction_info_text(const Analysis& a, const std::vector<int>& lines,
                                  const std::vector<std::string>& files = {});
// One row per issue slot of the last complete iteration: U | V | why nothing paired; the
// clocks of one stall fold into one row.
std::string pairs_text(const Analysis& a);
// llvm-mca style grid of the first iterations, legend first.
std::string timeline_text(const Analysis& a);
// --memory: per instruction with data accesses, its L1 misses and the clocks memory cost
// it; then the caches' and write buffers' totals.
std::string memory_text(const Analysis& a, const MemoryCounters& c);
// --bottlenecks: a row per effect made free, the clocks it saves per steady iteration.
std::string bottlenecks_text(const std::vector<Saving>& savings);

}  // namespace p5
