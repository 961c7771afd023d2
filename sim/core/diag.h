#pragma once
#include <string>
#include <vector>

namespace p5 {

// An error for the user, printed as `file:line: error: message` plus `note:` lines.
struct Diag {
  std::string file;  // empty when the error has no source position
  int line = 0;      // 0 when unknown
  std::string message;
  std::vector<std::string> notes;

  std::string format() const;
};

}  // namespace p5
