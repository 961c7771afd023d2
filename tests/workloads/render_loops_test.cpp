// Every loop in asm/ with a `span` routine draws every built-in scene pixel for pixel as its
// reference span does (the check `p5sim render` and tools/run make), and the check catches
// a loop that is off.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "driver/render_session.h"
#include "workloads/textures.h"

namespace p5 {
namespace {

namespace fs = std::filesystem;

const fs::path kAsmDir = fs::path(P5SIM_SOURCE_DIR) / "asm";

std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The loops tools/run renders: the asm files with a line starting `span:`.
std::vector<std::string> render_loops() {
  std::vector<std::string> loops;
  for (const auto& entry : fs::directory_iterator(kAsmDir)) {
    if (entry.path().extension() != ".asm") continue;
    const std::string text = read_text(entry.path());
    if (text.rfind("span:", 0) == 0 || text.find("\nspan:") != std::string::npos)
      loops.push_back(entry.path().stem().string());
  }
  std::sort(loops.begin(), loops.end());
  return loops;
}

struct Rendered {
  std::string error;  // a Diag, formatted, when the session could not be made or aborted
  RenderSession::Result result;
};

// The scene with the CLI's default texture, xor.
Rendered render(const fs::path& loop, const std::string& scene) {
  RenderOptions o;
  o.loop_file = loop.string();
  o.scene = *workloads::builtin_scene(scene);
  o.texture = *workloads::builtin_texture("xor");
  auto created = RenderSession::create(std::move(o));
  if (auto* d = std::get_if<Diag>(&created)) return {d->format(), {}};
  auto rendered = std::get<std::unique_ptr<RenderSession>>(created)->render();
  if (auto* d = std::get_if<Diag>(&rendered)) return {d->format(), {}};
  return {"", std::get<RenderSession::Result>(rendered)};
}

using LoopAndScene = std::tuple<std::string, std::string>;

class RenderLoop : public ::testing::TestWithParam<LoopAndScene> {};

TEST_P(RenderLoop, DrawsTheSceneExactlyAsItsReferenceSpan) {
  const auto& [loop, scene] = GetParam();
  const Rendered r = render(kAsmDir / (loop + ".asm"), scene);
  ASSERT_EQ(r.error, "");
  EXPECT_GT(r.result.pixels, 0u);
  EXPECT_EQ(r.result.mismatched_pixels, 0u);
}

INSTANTIATE_TEST_SUITE_P(AsmLoops, RenderLoop,
                         ::testing::Combine(::testing::ValuesIn(render_loops()),
                                            ::testing::ValuesIn(workloads::scene_names())),
                         [](const ::testing::TestParamInfo<LoopAndScene>& info) {
                           return std::get<0>(info.param) + "_on_" + std::get<1>(info.param);
                         });

TEST(RenderLoops, IncludeEveryFatmapSpanLoop) {
  const std::vector<std::string> loops = render_loops();
  for (const char* loop : {"tmap_6tick", "tmap_palmer_rtl", "tmap_palmer_ltr", "tmap_lookup_dword"})
    EXPECT_NE(std::find(loops.begin(), loops.end(), loop), loops.end()) << loop;
}

// Palmer's left-to-right loop with `adc edx, ebp` made `add`: the carry out of u's fraction
// no longer reaches u's whole part, so u advances only by whole texels.
TEST(RenderLoops, ALoopThatDropsACarryMismatches) {
  const fs::path dir = fs::path(::testing::TempDir()) / "p5sim_broken_loop";
  fs::create_directories(dir);
  for (const auto& entry : fs::directory_iterator(kAsmDir))
    if (entry.path().extension() == ".inc")
      fs::copy_file(entry.path(), dir / entry.path().filename(), fs::copy_options::overwrite_existing);
  std::string text = read_text(kAsmDir / "tmap_palmer_ltr.asm");
  const std::string carry = "adc     edx, ebp";
  const size_t at = text.find(carry);
  ASSERT_NE(at, std::string::npos) << "the loop changed: cannot derive the broken one";
  text.replace(at, carry.size(), "add     edx, ebp");
  const fs::path broken = dir / "tmap_palmer_ltr_broken.asm";
  std::ofstream(broken) << text;

  const Rendered r = render(broken, "quad0");
  ASSERT_EQ(r.error, "");
  EXPECT_GT(r.result.mismatched_pixels, 1000u);
}

}  // namespace
}  // namespace p5
