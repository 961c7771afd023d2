#pragma once
#include "decode/insn.h"

namespace p5 {

// Fills Insn's timing facts (pair class, clocks, cycle class, decode prefixes) from
// ../shared/reference/P5-TIMING.md sections 2, 3.10, 3.11, 4.1, 7.1 and 11. A rule table
// in code rather than .def rows: several rows depend on operand details (the accumulator
// of TEST, a count of 1, a displacement together with an immediate).
void classify_timing(Insn& in);

}  // namespace p5
