#pragma once
#include "decode/insn.h"

namespace p5 {

// Fills Insn's timing facts (pair class, clocks, cycle class, decode prefixes, AGI sets)
// from ../shared/reference/P5-TIMING.md sections 2, 3.10, 3.11, 3.15, 4.1, 6, 7.1 and 11:
// the op's row of timing_table.def, then the rules for the forms a row cannot tell apart
// (the accumulator of TEST, a count of 1, an operand size) and for prefixes.
void classify_timing(Insn& in);

}  // namespace p5
