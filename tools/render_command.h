#pragma once
#include <string>
#include <vector>

namespace p5::cli {

// Exit codes of every command (DESIGN.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitMismatch = 1;
inline constexpr int kExitInput = 2;
inline constexpr int kExitAborted = 3;

struct RenderFlags {
  std::vector<std::string> loops;
  std::string scene = "quad0", texture = "xor", png, heatmap, memory_heatmap, out_dir;
  std::vector<double> rotate;
  double distance = 3;
  bool json = false, prestep = false, pursey = false, perfect_dcache = false;
};

// `p5sim render`: one loop in detail, or several as one table.
int render_command(const RenderFlags& f);

}  // namespace p5::cli
