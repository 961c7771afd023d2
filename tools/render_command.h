#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "driver/render_session.h"
#include "tools/machine_flags.h"

namespace CLI {
class App;
}

namespace p5::cli {

// Exit codes of every command (DESIGN.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitMismatch = 1;
inline constexpr int kExitInput = 2;
inline constexpr int kExitAborted = 3;

struct RenderFlags {
  std::vector<std::string> loops;
  std::string scene = "quad0", texture = "xor", png, heatmap, memory_heatmap, error_image, out_dir;
  std::string size = "320x200";    // WxH of the screen and frame buffer
  std::vector<double> rotate;      // empty: the scene's own
  std::optional<double> distance;  // none: the scene's own (3 for an OBJ file)
  uint64_t max_steps = 0;          // per span call; 0: the default
  uint32_t max_memory_mib = RenderOptions{}.max_memory_mib;
  size_t max_faces = workloads::kDefaultMaxFaces;  // of an OBJ file
  bool json = false, prestep = false, pursey = false;
  MachineFlags machine;           // as `p5sim analyze` takes it
  BuildOptions build;             // --cflags
  std::vector<std::string> link;  // files linked with every loop
  std::string triangle;           // --triangle: the triangle routine's file
};

// Declares `p5sim render` and its options on the app, filling f when parsed.
CLI::App* add_render_subcommand(CLI::App& app, RenderFlags& f);

// `p5sim render`: one loop in detail, or several as one table.
int render_command(const RenderFlags& f);

}  // namespace p5::cli
