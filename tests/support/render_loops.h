#pragma once
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace p5::test {

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The loops tools/run renders: the asm files of asm_dir with a line starting `span:`, by
// name without the extension, sorted.
inline std::vector<std::string> render_loops(const std::filesystem::path& asm_dir) {
  std::vector<std::string> loops;
  for (const auto& entry : std::filesystem::directory_iterator(asm_dir)) {
    if (entry.path().extension() != ".asm") continue;
    const std::string text = read_text(entry.path());
    if (text.rfind("span:", 0) == 0 || text.find("\nspan:") != std::string::npos)
      loops.push_back(entry.path().stem().string());
  }
  std::sort(loops.begin(), loops.end());
  return loops;
}

}  // namespace p5::test
