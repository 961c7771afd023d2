#pragma once
#include "exec/executor.h"
#include "timing/pipeline.h"

namespace p5 {

// The simulator's hot loop: the executor runs each instruction into the pipeline's step
// buffer (Pipeline::next_step: the pipeline holds its U candidate there without a copy),
// and the pipeline takes the step as part of `iteration`, read at every feed. Stops at
// the first step that stopped (it is not fed) or when `go_on(step)`, asked after each
// feed, says no; returns that step. A template, so that the caller's `go_on` is inlined
// into the loop.
template <class GoOn>
const Step& drive(Executor& ex, Pipeline& pipeline, const uint32_t& iteration, GoOn&& go_on) {
  for (;;) {
    Step& s = pipeline.next_step();
    ex.step(s);
    if (s.stop != StopReason::None) [[unlikely]]
      return s;
    pipeline.feed(s, iteration);
    if (!go_on(s)) [[unlikely]]
      return s;
  }
}

}  // namespace p5
