// Every loop in asm/ with a `span` routine draws every built-in scene pixel for pixel as its
// reference span does (the check `p5sim render` and tools/run make), and the check catches
// a loop that is off.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

#include "driver/render_session.h"
#include "support/render_loops.h"
#include "workloads/span_contract.h"
#include "workloads/texel_error.h"
#include "workloads/textures.h"

namespace p5 {
namespace {

namespace fs = std::filesystem;

const fs::path kAsmDir = fs::path(P5SIM_SOURCE_DIR) / "asm";

std::vector<std::string> render_loops() { return test::render_loops(kAsmDir); }
using test::read_text;

struct Rendered {
  std::string error;  // a Diag, formatted, when the render could not start or aborted
  RenderSession::Result result;
  MemoryCounters memory;
};

// The scene with the CLI's default texture, xor, on the p54c-120 (or the given machine).
Rendered render(const fs::path& loop, const std::string& scene, MachineConfig machine = p54c(),
                workloads::Screen screen = {}) {
  RenderOptions o;
  o.loop_file = loop.string();
  o.scene = *workloads::builtin_scene(scene, std::nullopt, screen);
  o.texture = *workloads::builtin_texture("xor");
  o.machine = machine;
  auto created = RenderSession::create(std::move(o));
  if (auto* d = std::get_if<Diag>(&created)) return {d->format(), {}, {}};
  auto& session = *std::get<std::unique_ptr<RenderSession>>(created);
  auto rendered = session.render();
  if (auto* d = std::get_if<Diag>(&rendered)) return {d->format(), {}, {}};
  return {"", std::get<RenderSession::Result>(rendered), session.pipeline().memory().counters()};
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

// At 1024x768 the floor's scanlines reach 512 pixels and the mesh's 19.
class RenderLoopAt1024x768 : public ::testing::TestWithParam<LoopAndScene> {};

TEST_P(RenderLoopAt1024x768, DrawsTheSceneExactlyAsItsReferenceSpan) {
  const auto& [loop, scene] = GetParam();
  const workloads::Screen screen{1024, 768};
  const Rendered r = render(kAsmDir / (loop + ".asm"), scene, p54c(), screen);
  ASSERT_EQ(r.error, "");
  EXPECT_GT(r.result.pixels, 0u);
  EXPECT_EQ(r.result.mismatched_pixels, 0u);
  EXPECT_EQ(r.result.screen, screen);
  EXPECT_EQ(r.result.drawn.size(), 1024u * 768u);
}

INSTANTIATE_TEST_SUITE_P(AsmLoops, RenderLoopAt1024x768,
                         ::testing::Combine(::testing::ValuesIn(render_loops()),
                                            ::testing::Values("mesh", "floor")),
                         [](const ::testing::TestParamInfo<LoopAndScene>& info) {
                           return std::get<0>(info.param) + "_on_" + std::get<1>(info.param);
                         });

// The seed's C inner loop (asm/tmap_seed_c.c), compiled by GCC, on every scene.
class RenderCLoop : public ::testing::TestWithParam<std::string> {};

TEST_P(RenderCLoop, DrawsTheSceneExactlyAsItsReferenceSpan) {
  const Rendered r = render(kAsmDir / "tmap_seed_c.c", GetParam());
  ASSERT_EQ(r.error, "");
  EXPECT_GT(r.result.pixels, 0u);
  EXPECT_EQ(r.result.mismatched_pixels, 0u);
}

INSTANTIATE_TEST_SUITE_P(SeedC, RenderCLoop, ::testing::ValuesIn(workloads::scene_names()));

// The span contract is written three times, for NASM, C and the harness: every variable
// and base must have the same address in each.
TEST(RenderLoops, TheContractsOfNasmCAndTheHarnessAgree) {
  namespace contract = workloads::contract;
  const std::map<std::string, uint32_t> harness = {{"TEXTURE_BASE", contract::kTexture},
                                                   {"FRAME_BASE", contract::kFrame},
                                                   {"SPAN_VARS", contract::kVars},
                                                   {"span_dest", contract::kSpanDest},
                                                   {"span_width", contract::kSpanWidth},
                                                   {"left_u", contract::kLeftU},
                                                   {"left_v", contract::kLeftV},
                                                   {"dudx", contract::kDudx},
                                                   {"dvdx", contract::kDvdx},
                                                   {"du", contract::kDu},
                                                   {"dv", contract::kDv},
                                                   {"texture", contract::kTextureVar},
                                                   {"table", contract::kTableVar},
                                                   {"table_length", contract::kTableLength},
                                                   {"span_y", contract::kSpanY},
                                                   {"left_w", contract::kLeftW},
                                                   {"left_uw", contract::kLeftUW},
                                                   {"left_vw", contract::kLeftVW},
                                                   {"dwdx", contract::kDwdx},
                                                   {"duwdx", contract::kDuwdx},
                                                   {"dvwdx", contract::kDvwdx}};
  // NASM: `name equ SPAN_VARS + n` or `name equ 0x...`; C: `#define name 0x...` or
  // `#define name P5SIM_SPAN_VAR(type, n)`.
  std::map<std::string, uint32_t> nasm, c;
  std::istringstream inc(read_text(kAsmDir / "span_contract.inc"));
  for (std::string line; std::getline(inc, line);) {
    std::istringstream w(line);
    std::string name, equ, value, plus, offset;
    if (!(w >> name >> equ >> value) || equ != "equ") continue;
    nasm[name] = value == "SPAN_VARS" && (w >> plus >> offset)
                     ? nasm["SPAN_VARS"] + static_cast<uint32_t>(std::stoul(offset))
                     : static_cast<uint32_t>(std::stoul(value, nullptr, 16));
  }
  const std::regex base(R"(^#define (\w+) 0x([0-9A-Fa-f]+)$)"),
      var(R"(^#define (\w+) P5SIM_SPAN_VAR\([^,]+, (\d+)\)$)");
  std::istringstream header(read_text(kAsmDir / "span_contract.h"));
  for (std::string line; std::getline(header, line);) {
    std::smatch m;
    if (std::regex_match(line, m, base))
      c[m[1]] = static_cast<uint32_t>(std::stoul(m[2], nullptr, 16));
    else if (std::regex_match(line, m, var))
      c[m[1]] = c["SPAN_VARS"] + static_cast<uint32_t>(std::stoul(m[2]));
  }
  for (const auto& [name, addr] : harness) {
    EXPECT_EQ(nasm[name], addr) << name << " in span_contract.inc";
    EXPECT_EQ(c[name], addr) << name << " in span_contract.h";
  }
}

// The scene drawn with asm/triangle.c calling the loop per scanline, all in the simulator.
std::variant<RenderSession::WholeTriangles, std::string>
render_whole(const fs::path& loop, const fs::path& triangle, const std::string& scene) {
  RenderOptions o;
  o.loop_file = loop.string();
  o.linked_files = {triangle.string()};
  o.triangle_file = triangle.string();
  o.scene = *workloads::builtin_scene(scene);
  o.texture = *workloads::builtin_texture("xor");
  auto created = RenderSession::create(std::move(o));
  if (auto* d = std::get_if<Diag>(&created)) return d->format();
  auto drawn = std::get<std::unique_ptr<RenderSession>>(created)->render_whole_triangles();
  if (auto* d = std::get_if<Diag>(&drawn)) return d->format();
  return std::get<RenderSession::WholeTriangles>(drawn);
}

// Every affine loop (and the seed's C loop) under the triangle routine draws what the
// reference rasterizer draws.
class RenderWholeTriangles : public ::testing::TestWithParam<LoopAndScene> {};

TEST_P(RenderWholeTriangles, DrawTheSceneExactlyAsTheReference) {
  const auto& [loop, scene] = GetParam();
  const fs::path file = kAsmDir / (loop + (loop == "tmap_seed_c" ? ".c" : ".asm"));
  const auto r = render_whole(file, kAsmDir / "triangle.c", scene);
  ASSERT_TRUE(std::holds_alternative<RenderSession::WholeTriangles>(r)) << std::get<std::string>(r);
  const auto& w = std::get<RenderSession::WholeTriangles>(r);
  EXPECT_GT(w.pixels, 0u);
  EXPECT_EQ(w.mismatched_pixels, 0u);
}

std::vector<std::string> affine_loops() {
  std::vector<std::string> loops = {"tmap_seed_c"};
  for (const std::string& l : render_loops())
    if (l.find("persp") == std::string::npos) loops.push_back(l);
  return loops;
}

INSTANTIATE_TEST_SUITE_P(AffineLoops, RenderWholeTriangles,
                         ::testing::Combine(::testing::ValuesIn(affine_loops()),
                                            ::testing::Values("mesh", "floor", "quad45", "random")),
                         [](const ::testing::TestParamInfo<LoopAndScene>& info) {
                           return std::get<0>(info.param) + "_on_" + std::get<1>(info.param);
                         });

// The seed's C loop and the six-tick loop on every built-in scene.
INSTANTIATE_TEST_SUITE_P(EveryScene, RenderWholeTriangles,
                         ::testing::Combine(::testing::Values("tmap_seed_c", "tmap_6tick"),
                                            ::testing::ValuesIn(workloads::scene_names())),
                         [](const ::testing::TestParamInfo<LoopAndScene>& info) {
                           return std::get<0>(info.param) + "_on_" + std::get<1>(info.param);
                         });

// The seed's point: on small triangles the per-triangle and per-scanline setup costs more
// than the pixels; on long scanlines little.
TEST(WholeTriangleClaims, TheSetupDominatesSmallTrianglesAndNotLongScanlines) {
  for (const auto& [scene, least, most] :
       {std::tuple{"mesh", 4.0, 20.0}, std::tuple{"floor", 1.0, 1.3}}) {
    const Rendered span_only = render(kAsmDir / "tmap_6tick.asm", scene);
    const auto whole = render_whole(kAsmDir / "tmap_6tick.asm", kAsmDir / "triangle.c", scene);
    ASSERT_TRUE(std::holds_alternative<RenderSession::WholeTriangles>(whole));
    const auto& w = std::get<RenderSession::WholeTriangles>(whole);
    const double ratio = static_cast<double>(w.cycles) / static_cast<double>(w.pixels) /
                         span_only.result.ticks_per_pixel_cold;
    EXPECT_GT(ratio, least) << scene;
    EXPECT_LT(ratio, most) << scene;
  }
}

// A triangle routine that presteps when it is not asked to is caught.
TEST(WholeTriangleClaims, ATriangleRoutineWithTheWrongPrestepMismatches) {
  const fs::path dir = fs::path(::testing::TempDir()) / "p5sim_broken_triangle";
  fs::create_directories(dir);
  fs::copy_file(kAsmDir / "span_contract.h", dir / "span_contract.h",
                fs::copy_options::overwrite_existing);
  std::string text = read_text(kAsmDir / "triangle.c");
  const size_t at = text.find("if (tri_prestep)");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 16, "if (!tri_prestep)");
  std::ofstream(dir / "triangle.c") << text;
  const auto r = render_whole(kAsmDir / "tmap_6tick.asm", dir / "triangle.c", "quad45");
  ASSERT_TRUE(std::holds_alternative<RenderSession::WholeTriangles>(r));
  EXPECT_GT(std::get<RenderSession::WholeTriangles>(r).mismatched_pixels, 1000u);
}

TEST(RenderLoops, IncludeEveryFatmapSpanLoop) {
  const std::vector<std::string> loops = render_loops();
  for (const char* loop :
       {"tmap_6tick", "tmap_palmer_rtl", "tmap_palmer_ltr", "tmap_lookup_dword", "tmap_persp_fdiv",
        "tmap_persp16", "tmap_persp8", "tmap_persp4", "tmap_persp_unrolled"})
    EXPECT_NE(std::find(loops.begin(), loops.end(), loop), loops.end()) << loop;
}

// A copy of loop `name` (beside asm/'s includes) with its first `from` made `to`.
fs::path broken_loop(const std::string& name, const std::string& from, const std::string& to) {
  const fs::path dir = fs::path(::testing::TempDir()) / "p5sim_broken_loop";
  fs::create_directories(dir);
  for (const auto& entry : fs::directory_iterator(kAsmDir))
    if (entry.path().extension() == ".inc")
      fs::copy_file(entry.path(), dir / entry.path().filename(),
                    fs::copy_options::overwrite_existing);
  std::string text = read_text(kAsmDir / (name + ".asm"));
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "the loop changed: cannot derive the broken one";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const fs::path broken = dir / (name + "_broken.asm");
  std::ofstream(broken) << text;
  return broken;
}

// Palmer's left-to-right loop with `adc edx, ebp` made `add`: the carry out of u's fraction
// no longer reaches u's whole part, so u advances only by whole texels.
TEST(RenderLoops, ALoopThatDropsACarryMismatches) {
  const Rendered r =
      render(broken_loop("tmap_palmer_ltr", "adc     edx, ebp", "add     edx, ebp"), "quad0");
  ASSERT_EQ(r.error, "");
  EXPECT_GT(r.result.mismatched_pixels, 1000u);
}

// The perspective loop without its half before the first FISTP rounds u to the nearest
// integer, not down: about half the floor's pixels read the next texel.
TEST(RenderLoops, APerspectiveLoopThatRoundsToNearestMismatches) {
  const Rendered r =
      render(broken_loop("tmap_persp_fdiv", "fsub    dword [half]\n        fistp   dword [texel_u]",
                         "fistp   dword [texel_u]"),
             "floor");
  ASSERT_EQ(r.error, "");
  EXPECT_GT(r.result.mismatched_pixels, 5000u);
}

// The unrolled perspective loop with a wrong step: a segment of 5 to 8 pixels shifting its
// ends' difference by 2, not 3 (its end is 8 pixels on), steps twice too far.
TEST(RenderLoops, AnUnrolledPerspectiveLoopWithAWrongStepMismatches) {
  const Rendered r = render(broken_loop("tmap_persp_unrolled", "dd 0, 0, 1, 2, 2, 3, 3, 3, 3,",
                                        "dd 0, 0, 1, 2, 2, 2, 3, 3, 3,"),
                            "mesh");
  ASSERT_EQ(r.error, "");
  EXPECT_GT(r.result.mismatched_pixels, 50u);
}

// The same loop rounding up instead of toward zero: every conversion is off.
TEST(RenderLoops, AnUnrolledPerspectiveLoopWithAnotherRoundingMismatches) {
  const Rendered r =
      render(broken_loop("tmap_persp_unrolled", "equ 0x0C7F", "equ 0x087F"), "floor");
  ASSERT_EQ(r.error, "");
  EXPECT_GT(r.result.mismatched_pixels, 1000u);
}

// --- The seed's cache claims (sections 19-20), as relations on the p54c-120 ---

MachineConfig all_in_l1() {
  MachineConfig m = p54c();
  m.perfect_dcache = true;
  return m;
}

// What the memory system adds to a loop's ticks per pixel on a scene.
double memory_cost(const std::string& loop, const std::string& scene) {
  const Rendered real = render(kAsmDir / (loop + ".asm"), scene);
  const Rendered ideal = render(kAsmDir / (loop + ".asm"), scene, all_in_l1());
  EXPECT_EQ(real.error, "");
  EXPECT_EQ(ideal.error, "");
  return real.result.ticks_per_pixel - ideal.result.ticks_per_pixel;
}

double ticks_per_pixel(const std::string& loop, const std::string& scene) {
  const Rendered r = render(kAsmDir / (loop + ".asm"), scene);
  EXPECT_EQ(r.error, "");
  return r.result.ticks_per_pixel;
}

// Section 20: walking the texture vertically (the 90-degree quad) fills a line for nearly
// every texel of a linear texture; 8x4 tiles keep a column's texels in few lines. Same
// arithmetic (16:16) in both loops.
TEST(MemoryClaims, OnTheNinetyDegreeQuadTheTiledTextureBeatsTheLinearOne) {
  EXPECT_LT(ticks_per_pixel("tmap_tiled", "quad90"), 0.5 * ticks_per_pixel("tmap_16_16", "quad90"));
  // Walked horizontally the linear layout is the better one: a tile row holds 8 texels.
  EXPECT_GT(memory_cost("tmap_tiled", "quad0"), memory_cost("tmap_16_16", "quad0"));
}

// Section 19: reading each destination line before writing it makes the writes L1 hits.
// On long scanlines that saves more than the line reads cost; on the mesh's 1-2 pixel
// scanlines it does not.
TEST(MemoryClaims, CacheWarmingPaysOffOnLongScanlinesOnly) {
  EXPECT_LT(memory_cost("tmap_cache_warm", "quad0"), memory_cost("tmap_6tick", "quad0"));
  EXPECT_GT(memory_cost("tmap_cache_warm", "mesh"), memory_cost("tmap_6tick", "mesh"));
}

// Section 19: four pixels in one aligned dword make one write miss instead of four, and the
// write buffers keep up: the write-miss cost per pixel falls to a quarter or less.
TEST(MemoryClaims, DwordWritesCutTheWriteMissesPerPixelToAQuarter) {
  const Rendered bytes = render(kAsmDir / "tmap_6tick.asm", "quad0");
  const Rendered dwords = render(kAsmDir / "tmap_dword_write.asm", "quad0");
  ASSERT_EQ(bytes.error, "");
  ASSERT_EQ(dwords.error, "");
  const double byte_misses = static_cast<double>(bytes.memory.write_misses) / bytes.result.pixels;
  const double dword_misses =
      static_cast<double>(dwords.memory.write_misses) / dwords.result.pixels;
  EXPECT_NEAR(dword_misses, byte_misses / 4, 0.02);
  const size_t wb = static_cast<size_t>(StallReason::WriteBuffer);
  EXPECT_GT(bytes.result.stalls_per_pixel[wb], 0.5);
  EXPECT_LE(dwords.result.stalls_per_pixel[wb], bytes.result.stalls_per_pixel[wb] / 4);
}

// Renders `scene` with a loop given as source text, stopping each call after max_steps.
std::variant<RenderSession::Result, Diag>
render_text(const std::string& source, const workloads::Scene& scene, uint64_t max_steps = 10'000) {
  // ctest runs each test in a process of its own, in parallel: one file per process.
  const fs::path path = fs::temp_directory_path() /
                        ("p5sim-render-session-test-" + std::to_string(getpid()) + ".asm");
  std::ofstream(path) << source;
  RenderOptions o;
  o.loop_file = path.string();
  o.scene = scene;
  o.texture = *workloads::builtin_texture("xor");
  o.max_steps_per_span = max_steps;
  auto created = RenderSession::create(std::move(o));
  if (auto* d = std::get_if<Diag>(&created)) return *d;
  auto rendered = std::get<std::unique_ptr<RenderSession>>(created)->render();
  fs::remove(path);
  return rendered;
}

Diag render_error(const std::string& source) {
  auto r = render_text(source, *workloads::builtin_scene("quad0"));
  EXPECT_TRUE(std::holds_alternative<Diag>(r)) << source;
  return std::holds_alternative<Diag>(r) ? std::get<Diag>(r) : Diag{};
}

// --- The perspective family on the floor (the issue's relations) ---

TEST(PerspectiveClaims, OneDividePerSixteenPixelsIsThreeTimesFasterAndAsExact) {
  const Rendered per_pixel = render(kAsmDir / "tmap_persp_fdiv.asm", "floor");
  const Rendered per_16 = render(kAsmDir / "tmap_persp16.asm", "floor");
  ASSERT_EQ(per_pixel.error, "");
  ASSERT_EQ(per_16.error, "");
  EXPECT_GE(per_pixel.result.ticks_per_pixel, 3 * per_16.result.ticks_per_pixel);
  const workloads::RasterOptions o;
  const auto floor = *workloads::builtin_scene("floor");
  const double affine =
      workloads::texel_error(floor, o, workloads::SpanKind::Fixed16_16).perspective_mean;
  const double segments =
      workloads::texel_error(floor, o, workloads::SpanKind::Perspective16).perspective_mean;
  EXPECT_LE(segments, affine / 10);
  EXPECT_LT(segments, 0.1);
}

// Shorter segments and the rounding conversion at 53-bit precision bring u and v closer to
// the perspective-correct ones.
TEST(PerspectiveClaims, FourPixelSegmentsAreCloserToThePerspectiveMapperThanSixteen) {
  const workloads::RasterOptions o;
  for (const char* name : {"floor", "tunnel"}) {
    const auto scene = *workloads::builtin_scene(name);
    EXPECT_LT(
        workloads::texel_error(scene, o, workloads::SpanKind::Perspective4Magic).perspective_mean,
        workloads::texel_error(scene, o, workloads::SpanKind::Perspective16).perspective_mean)
        << name;
  }
}

// The best loop of the family (asm/tmap_persp_unrolled.asm) beats persp16 on the long
// scanlines of the floor and on the mesh's short ones, and stays as close to the
// perspective mapper on the floor.
TEST(PerspectiveClaims, TheUnrolledLoopBeatsSixteenPixelSegmentsOnTheFloorAndTheMesh) {
  for (const char* scene : {"floor", "mesh"}) {
    const Rendered unrolled = render(kAsmDir / "tmap_persp_unrolled.asm", scene);
    const Rendered per_16 = render(kAsmDir / "tmap_persp16.asm", scene);
    ASSERT_EQ(unrolled.error, "");
    ASSERT_EQ(per_16.error, "");
    EXPECT_LT(unrolled.result.ticks_per_pixel, per_16.result.ticks_per_pixel / 1.3) << scene;
    const Rendered unrolled_l1 = render(kAsmDir / "tmap_persp_unrolled.asm", scene, all_in_l1());
    const Rendered per_16_l1 = render(kAsmDir / "tmap_persp16.asm", scene, all_in_l1());
    EXPECT_LT(unrolled_l1.result.ticks_per_pixel, per_16_l1.result.ticks_per_pixel / 1.7) << scene;
  }
  const workloads::RasterOptions o;
  const auto floor = *workloads::builtin_scene("floor");
  EXPECT_LT(
      workloads::texel_error(floor, o, workloads::SpanKind::Perspective16Unrolled).perspective_mean,
      workloads::texel_error(floor, o, workloads::SpanKind::Perspective16).perspective_mean +
          0.005);
}

// A divide's clocks that the integer work does not hide: all but its issue clock with a
// divide per pixel (asm/tmap_persp_fdiv.asm's derivation: FLD ST(0) waits 38), a few
// with the divide started before 16 pixels; the affine loops divide nothing.
TEST(PerspectiveClaims, TheDividesAndTheirClocksNotHiddenAreCounted) {
  const Rendered per_pixel = render(kAsmDir / "tmap_persp_fdiv.asm", "floor");
  const Rendered per_16 = render(kAsmDir / "tmap_persp16.asm", "floor");
  const Rendered affine = render(kAsmDir / "tmap_16_16.asm", "floor");
  ASSERT_EQ(per_pixel.error, "");
  EXPECT_EQ(per_pixel.result.divides, per_pixel.result.pixels);
  EXPECT_EQ(per_pixel.result.divide_exposed_clocks, 38 * per_pixel.result.divides);
  ASSERT_GT(per_16.result.divides, 0u);
  EXPECT_GT(per_16.result.pixels, 8 * per_16.result.divides);
  EXPECT_LT(per_16.result.divide_exposed_clocks, 8 * per_16.result.divides);
  EXPECT_EQ(affine.result.divides, 0u);
}

TEST(RenderSession, ASpanThatNeverReturnsStopsAtTheStepLimitOfItsCall) {
  for (const char* source : {"span: jmp span\n", "span: call span\n"}) {
    const Diag d = render_error(source);
    EXPECT_EQ(d.kind, DiagKind::StepLimit) << source;
    EXPECT_EQ(d.message, "span did not return after 10000 steps");
    ASSERT_FALSE(d.notes.empty());
    EXPECT_EQ(d.notes.back(), "while drawing the scanline y=0 x=0 width=320");
  }
}

TEST(RenderSession, ASpanFallingOffItsCodeSaysSo) {
  const Diag off = render_error("span: mov eax, 1\n");
  EXPECT_EQ(off.kind, DiagKind::FetchFault);
  EXPECT_EQ(off.message, "span ran past the end of its code");
  // pop eax / ret returns to the dword above the return address: zero.
  const Diag away = render_error("span: pop eax\n ret\n");
  EXPECT_EQ(away.kind, DiagKind::FetchFault);
  EXPECT_EQ(away.message, "span jumped to 0x00000000, outside its code");
}

TEST(RenderSession, ASpanExecutingHltSaysSo) {
  const Diag d = render_error("span: hlt\n");
  EXPECT_EQ(d.kind, DiagKind::Halted);
  EXPECT_EQ(d.message, "span executed hlt (a render routine returns with ret)");
  EXPECT_EQ(diag_exit_code(d.kind), 3);
}

TEST(RenderSession, AnUnsupportedInstructionInASpanIsAnInputError) {
  const Diag d = render_error("span: cmove eax, ebx\n ret\n");
  EXPECT_EQ(d.kind, DiagKind::UnsupportedInstruction);
  EXPECT_EQ(diag_exit_code(d.kind), 2);
}

TEST(RenderSession, TheFittedCostNeverHasANegativeSetup) {
  // On the quads the free line's setup is negative (the long scanlines miss more per pixel).
  for (const char* scene : {"quad45", "quad90"}) {
    const Rendered r = render(kAsmDir / "tmap_6tick.asm", scene);
    ASSERT_EQ(r.error, "");
    ASSERT_TRUE(r.result.fit) << scene;
    EXPECT_GE(r.result.fit->per_scanline, 0) << scene;
    EXPECT_GT(r.result.fit->per_pixel, 0) << scene;
  }
}

TEST(RenderSession, TheFittedCostIsLeftOutWhenEveryScanlineHasOneWidth) {
  // One row: a single scanline, one width.
  const workloads::Scene flat{
      "flat", "one row", {{{{0, 0, 0, 0}, {100, 0, 6400, 0}, {50, 1, 0, 6400}}}}, {}};
  auto r = render_text("%include \"" + (kAsmDir / "span_contract.inc").string() + "\"\nspan: ret\n",
                       flat);
  ASSERT_TRUE(std::holds_alternative<RenderSession::Result>(r));
  const auto& result = std::get<RenderSession::Result>(r);
  EXPECT_FALSE(result.fit);
  EXPECT_EQ(result.no_fit, "every scanline is 100 pixels wide");
}

TEST(RenderSession, EachPixelCarriesTheCyclesUpToItsOwnWrite) {
  const Rendered r = render(kAsmDir / "tmap_6tick.asm", "quad0", [] {
    MachineConfig m = p54c();
    m.perfect_dcache = true;
    return m;
  }());
  ASSERT_EQ(r.error, "");
  // quad0's spans do not overlap: the pixels' cycles add up to the spans'.
  Cycle sum = 0;
  std::map<Cycle, int> values;
  for (size_t i = 0; i < r.result.cycles_per_pixel.size(); ++i) {
    sum += r.result.cycles_per_pixel[i];
    if (r.result.drawn[i]) ++values[r.result.cycles_per_pixel[i]];
  }
  EXPECT_EQ(sum, r.result.cycles);
  // Most pixels cost the six ticks of the inner loop, not their scanline's average.
  ASSERT_FALSE(values.empty());
  const auto most =
      std::max_element(values.begin(), values.end(),
                       [](const auto& a, const auto& b) { return a.second < b.second; });
  EXPECT_EQ(most->first, 6u);
}

}  // namespace
}  // namespace p5
