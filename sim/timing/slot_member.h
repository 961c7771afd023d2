#pragma once
#include <cstdint>

#include "exec/executor.h"
#include "timing/issue_record.h"

namespace p5 {

// What the pipeline keeps of an executed step: the U candidate waiting for its successor,
// or the V member of the slot being issued. The rules read a slot's members through it.
struct SlotMember {
  const Step* step = nullptr;  // its effects: accesses, branch outcome
  const Insn* insn = nullptr;
  Addr next_eip = 0;
  uint32_t iteration = 0;
  RepPart rep = RepPart::None;
  bool rep_continues = false;
  bool active = false;
  // Its start is already marked executed: a mark is never lost, so issue need not set it.
  bool marked = false;

  void take(const Step& s, uint32_t of_iteration, bool start_marked, RepPart part) {
    step = &s;
    insn = s.insn;
    next_eip = s.fx.next_eip;
    iteration = of_iteration;
    rep = part;
    rep_continues = s.fx.rep_continues;
    active = true;
    marked = start_marked;
  }
  bool taken() const { return step->fx.branch_taken; }
  uint8_t access_count() const { return step->fx.access_count; }
  const MemAccess& access(uint8_t i) const { return step->fx.accesses[i]; }
  bool wrote_code() const { return step->fx.wrote_code; }  // a line holding decoded code
};

// The part of a REP a step that starts an instruction runs: every iteration of a string
// instruction accesses memory, so a REP step without an access had ECX = 0.
inline RepPart rep_part_of(const Step& s) {
  if (s.insn->clocks_per_repeat == 0) [[likely]]
    return RepPart::None;
  return s.fx.access_count ? RepPart::First : RepPart::Empty;
}

}  // namespace p5
