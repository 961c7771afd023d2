#pragma once
#include <optional>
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

// The address of the code's last backward direct jmp/jcc/loop in address order, if it has
// one (a loop rather than a block). Setup code comes before the loop it sets up, so the
// last backward branch closes the innermost loop of a file like asm/'s.
std::optional<Addr> last_backward_branch(const StaticCode& code);

}  // namespace p5
