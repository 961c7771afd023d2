#pragma once
#include <cstdint>

namespace p5 {

// What the memory hierarchy counted over a run, for the --memory summary.
struct MemoryCounters {
  uint64_t reads = 0, read_misses = 0, writes = 0, write_misses = 0;
  uint64_t l2_hits = 0, l2_misses = 0, writebacks = 0;
  uint64_t misaligned = 0, code_fills = 0, code_writes = 0;
  bool operator==(const MemoryCounters&) const = default;  // every counter, new ones too
};

}  // namespace p5
