#pragma once
#include <cstdint>

#include "core/types.h"

namespace p5 {

// What RDTSC reads: the timing model's clock when one runs (Pipeline::now()), else the
// number of instructions executed. This is the one place where execution reads timing,
// an exception to DESIGN rule 1 (exec runs ahead of timing and never reads it): the value
// RDTSC returns is the clock itself, which only the timing model knows. It is read when
// RDTSC executes, so it counts the clocks of the instructions issued before it.
class TimeStampCounter {
 public:
  // Counts executed instructions: there is no timing model.
  TimeStampCounter() = default;
  // Reads the clock that clock points to, which must outlive the counter.
  explicit TimeStampCounter(const Cycle* clock) : clock_(clock) {}

  // The counter after steps executed instructions.
  uint64_t read(uint64_t steps) const { return clock_ ? *clock_ : steps; }

 private:
  const Cycle* clock_ = nullptr;
};

}  // namespace p5
