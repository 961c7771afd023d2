#pragma once
#include <string>
#include <vector>

#include "report/checks.h"

namespace p5::cli {

struct CheckFlags {
  std::vector<std::string> paths;  // asm files, or directories searched for *.asm
  bool update = false;             // rewrite failing expected values with the results
  bool json = false;               // one JSON document instead of the text lines
  bool strict = false;             // warnings fail the run (exit code 2)
  double slow = 0;                 // note RUN lines that take longer (seconds; 0: never)
  double timeout = 0;              // stop a RUN line's run after this long (seconds; 0: never)
  size_t max_checks = kDefaultMaxCheckLines;  // RUN and CHECK lines per file
};

// `p5sim check`: runs each file's RUN lines (this binary with --json), evaluates the CHECK
// lines under them, prints `file:line: error: ...` per failure and `N passed, M failed`
// (with `, N updated` and `, N warnings` when there are any).
int check_command(const CheckFlags& f);

}  // namespace p5::cli
