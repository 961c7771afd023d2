#pragma once
#include <vector>

#include "decode/decoder.h"
#include "decode/program.h"

namespace p5 {

// Every instruction of an assembled file in address order, preamble and unreachable code
// included, data directives (db, dd, times ... db, resb, incbin) excluded: the static
// instruction indices of `p5sim analyze`.
struct StaticCode {
  std::vector<Insn> insns;
  std::vector<int> lines;  // source line of each
};
StaticCode static_code(const Program& p, const Decoder& d);

// Whether the code has a backward direct jmp/jcc/loop (a loop rather than a block).
bool has_backward_branch(const StaticCode& code);

}  // namespace p5
