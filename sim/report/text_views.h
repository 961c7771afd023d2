#pragma once
#include <string>

#include "report/analysis.h"
#include "timing/memory_counters.h"

namespace p5 {

// The text views of `p5sim analyze` (fmt); each derives everything from the Analysis.
std::string summary_text(const Analysis& a);
std::string instruction_info_text(const Analysis& a);
// One row per issue slot of the last complete iteration: U | V | why nothing paired.
std::string pairs_text(const Analysis& a);
// llvm-mca style grid of the first iterations, legend first.
std::string timeline_text(const Analysis& a);
// --memory: per instruction with data accesses, its L1 misses and the clocks memory cost
// it; then the caches' and write buffers' totals.
std::string memory_text(const Analysis& a, const MemoryCounters& c);
// "agi 1 (ebx), prefix 1" for a record's stalls.
std::string stall_list(const IssueRecord& r);

}  // namespace p5
