#pragma once
#include <cstdint>

#include "timing/fp_scoreboard.h"
#include "timing/issue_record.h"
#include "timing/slot_member.h"

namespace p5 {

// Models: the FP pipeline as P5-TIMING 12 gives it. FADD/FSUB/FMUL and FILD start one
// per clock and give their result 3 clocks after they start (12.1); an FMUL does not start
// in the clock after another (12.2); FDIV takes 19/33/39 clocks by the precision control
// (FIDIV 3 more) and FSQRT 70, overlapping integer instructions after their first clock
// and blocking every FP instruction but in their last 2 (12.3); MUL/IMUL wait for a divide
// in flight (12.12); FST/FIST need their value one clock before they start (12.6); FXCH
// renames and never waits (12.5), and an FP instruction paired with FXCH followed by a
// non-FP instruction costs a clock (12.5, 4.3); FNSTSW reads the status word 4 clocks
// after an FP instruction ends (12.8). An instruction's EX clocks (timing_table.def) are
// the clocks nothing else issues.
// Does not model: safe-instruction recognition (12.8: P5-TIMING gives the P5's exponent
// limits no number); the FP unit's progress during a data-cache stall (the board counts
// the slots' own clocks); the overlap of the transcendental and other long instructions
// (they hold EX for their clocks); FPTAN and FSINCOS out of range (they are timed as if
// they pushed).

// The clocks the slot of u (and v) waits before EX for the FP rules, `after` clocks after
// the last slot ended (its other front stalls); the stall entries go to r.
uint16_t fp_wait(const Insn& u, const Insn* v, const FpScoreboard& fp, uint16_t after,
                 SlotRecord& r);
// The board after the slot of u (and v), which started `start` clocks after the last
// slot ended and held EX `length` clocks.
void fp_advance(FpScoreboard& fp, const SlotMember& u, const SlotMember* v, uint16_t start,
                uint16_t length);
// The clocks a divide or square root runs in the FP unit, at the precision control the
// board holds (12.3); 0 for every other instruction.
uint8_t fp_unit_clocks(const Insn& u, const FpScoreboard& fp);
// Instructions that load the control word, whose precision times later divides: their
// slots are not remembered, since a replay would keep the precision they loaded once.
bool sets_fp_precision(const Insn& in);

}  // namespace p5
