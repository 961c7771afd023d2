#include "core/diag.h"

namespace p5 {

std::string Diag::format() const {
  std::string out;
  if (!file.empty()) {
    out += file;
    out += ':';
    if (line > 0) out += std::to_string(line) + ':';
    out += ' ';
  }
  out += "error: " + message + "\n";
  for (const auto& n : notes) {
    if (!file.empty()) out += file + ':' + (line > 0 ? std::to_string(line) + ':' : "") + ' ';
    out += "note: " + n + "\n";
  }
  return out;
}

}  // namespace p5
