#pragma once
#include "decode/insn.h"

namespace p5 {

// Models: the address generation interlock (P5-TIMING.md 6.1-6.5, 6.8): an instruction
// whose address registers were written in the previous clock waits one clock in D2.
// Does not model: anything PMMX-specific (6.6).

// Registers whose write by this instruction can stall a following address computation.
// ESP changes of PUSH/POP/CALL/RET (not RET n) are predicted and never cause an AGI (6.5).
RegSet agi_producer_writes(const Insn& in);

// Registers this instruction needs in D2: base and index (LEA included, 6.4), ESP for
// instructions that address the stack implicitly (6.5).
RegSet agi_consumer_uses(const Insn& in);

}  // namespace p5
