#pragma once
#include "core/machine_config.h"
#include "decode/insn.h"
#include "timing/pair_verdict.h"

namespace p5 {

// Models: whether two consecutive instructions issue together, U first
// (P5-TIMING.md 1.8, 2, 3.1-3.15). Does not model: the PMMX rules (3.12, 3.14 second
// part), trap-flag single-stepping (3.16).
//
// v_start_known says whether the length marks for the U instruction are in the code
// cache, i.e. whether the line where the V candidate starts has executed before (3.13).
PairVerdict can_pair(const Insn& u, const Insn& v, bool v_start_known, const MachineConfig& m);

}  // namespace p5
