#pragma once
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/diag.h"
#include "decode/decoder.h"
#include "decode/program.h"

namespace p5 {

// Every instruction of an assembled file in address order, preamble and unreachable code
// included, data directives (db, dd, times ... db, resb, incbin) excluded: the static
// instruction indices of `p5sim analyze`.
struct StaticCode {
  std::vector<Insn> insns;
  std::vector<int> lines;  // source line of each
  // The source file of each, when the program has several files; empty otherwise.
  std::vector<std::string> files;
};
StaticCode static_code(const Program& p, const Decoder& d);

// The address of the code's last backward direct jmp/jcc/loop in address order, if it has
// one (a loop rather than a block). Setup code comes before the loop it sets up, so the
// last backward branch closes the innermost loop of a file like asm/'s.
std::optional<Addr> last_backward_branch(const StaticCode& code);

// The branch whose executions count the iterations of `p5sim analyze`, and the rule that
// chose it (for the report).
struct LoopChoice {
  std::optional<Addr> branch;  // none: block mode
  std::string rule;
};
// In order: the last backward branch to `loop_label` (--loop-label), the last backward
// branch between the source's `; P5SIM-BEGIN name` and `; P5SIM-END` lines (as llvm-mca's
// region markers), else last_backward_branch. A Diag when the label or the region does not
// name a loop.
std::variant<LoopChoice, Diag> choose_loop(const Program& p, const StaticCode& code,
                                           const std::string& loop_label);

}  // namespace p5
