#include "tools/render_command.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "driver/render_session.h"
#include "report/json_report.h"
#include "workloads/png_io.h"
#include "workloads/texel_error.h"
#include "workloads/textures.h"

namespace p5::cli {
namespace {

namespace wl = workloads;

// A loop is a file, or the name of one in asm/ ("tmap_6tick").
std::string loop_path(const std::string& name) {
  if (std::filesystem::exists(name)) return name;
  return std::string(P5SIM_ASM_DIR) + "/" + name + ".asm";
}

// Blue through red to yellow: where the cycles go.
wl::Palette heat_palette() {
  wl::Palette p;
  for (int i = 0; i < 256; ++i) {
    const int r = std::min(255, i * 2), g = std::max(0, i * 2 - 255), b = std::max(0, 160 - i * 2);
    p[static_cast<size_t>(i)] = {uint8_t(r), uint8_t(g), uint8_t(b)};
  }
  return p;
}

// The scene, texture and rasterizer options shared by every loop of the command.
struct Inputs {
  RenderOptions options;
  wl::Palette palette = wl::gray_palette();
};

int prepare(const RenderFlags& f, Inputs& in) {
  RenderOptions& o = in.options;
  if (auto scene = wl::builtin_scene(f.scene)) {
    o.scene = *scene;
  } else if (std::filesystem::exists(f.scene)) {
    auto mesh = wl::load_obj(f.scene);
    if (auto* e = std::get_if<std::string>(&mesh)) {
      // "file:12: message" becomes "file:12: error: message".
      const size_t colon = e->find(": ", f.scene.size());
      fmt::print(stderr, "{}: error: {}\n", e->substr(0, colon), e->substr(colon + 2));
      return kExitInput;
    }
    wl::Placement pl;
    if (f.rotate.size() == 3) pl = {f.rotate[0], f.rotate[1], f.rotate[2], f.distance};
    pl.distance = f.distance;
    o.scene = {f.scene, "OBJ file", wl::project(std::get<wl::Mesh>(mesh), pl)};
  } else {
    fmt::print(stderr, "error: no scene '{}' (built in: {})\n", f.scene, fmt::join(wl::scene_names(), ", "));
    return kExitInput;
  }
  if (auto tex = wl::builtin_texture(f.texture)) {
    o.texture = *tex;
  } else {
    auto png = wl::read_texture_png(f.texture);
    if (auto* e = std::get_if<std::string>(&png)) {
      fmt::print(stderr, "error: texture {} (built in: {})\n", *e, fmt::join(wl::texture_names(), ", "));
      return kExitInput;
    }
    o.texture = std::get<wl::PalettedTexture>(png).texture;
    in.palette = std::get<wl::PalettedTexture>(png).palette;
  }
  o.raster.prestep = f.prestep;
  o.machine.perfect_dcache = f.perfect_dcache;
  if (f.pursey) o.raster.formula = wl::DeltaFormula::Pursey;
  return kExitOk;
}

// One loop's render and everything reported about it.
struct Outcome {
  std::string loop;
  int code = kExitOk;
  RenderSession::Result result;
  wl::TexelError error;
  std::vector<uint8_t> frame;
  nlohmann::json analysis;  // the span routines' analyze report (iterations are scanlines)
  nlohmann::json memory;    // the memory hierarchy's counters
  // Steady ticks per pixel with every data access an L1 hit: the figure the loops' headers
  // derive, beside the memory system's.
  double ticks_per_pixel_all_in_l1 = 0;
};

Outcome render_loop(const std::string& loop, const Inputs& in) {
  Outcome out{loop};
  RenderOptions o = in.options;
  o.loop_file = loop_path(loop);
  auto created = RenderSession::create(o);
  if (auto* d = std::get_if<Diag>(&created)) {
    fmt::print(stderr, "{}", d->format());
    out.code = kExitInput;
    return out;
  }
  auto& session = *std::get<std::unique_ptr<RenderSession>>(created);
  auto rendered = session.render();
  if (auto* d = std::get_if<Diag>(&rendered)) {
    fmt::print(stderr, "{}", d->format());
    out.code = diag_exit_code(d->kind);
    return out;
  }
  out.result = std::get<RenderSession::Result>(rendered);
  out.error = wl::texel_error(o.scene, o.raster, session.reference_kind());
  out.frame = session.simulated().pixels;
  out.memory = memory_json(session.pipeline().memory().counters());
  const nlohmann::json parameters = {{"file", o.loop_file}, {"entry", "span"}};
  out.analysis = analysis_json(session.analysis(), session.code().lines, parameters, o.machine, false);
  if (out.result.mismatched_pixels) {
    fmt::print(stderr, "error: {}: {} pixels differ from the reference rasterizer\n", loop,
               out.result.mismatched_pixels);
    out.code = kExitMismatch;
  }
  return out;
}

Cycle hottest(const std::vector<Cycle>& per_pixel) {
  Cycle h = 1;
  for (Cycle c : per_pixel) h = std::max(h, c);
  return h;
}

// The frame, then a 12-row legend strip from 0 (left) to the hottest pixel (right).
std::string write_heatmap(const std::string& path, const std::vector<Cycle>& per_pixel) {
  const Cycle top = hottest(per_pixel);
  std::vector<uint8_t> heat(320 * 212, 0);
  for (size_t i = 0; i < per_pixel.size(); ++i)
    heat[i] = static_cast<uint8_t>(std::min<Cycle>(255, per_pixel[i] * 255 / top));
  for (int y = 200; y < 212; ++y)
    for (int x = 0; x < 320; ++x) heat[static_cast<size_t>(y * 320 + x)] = static_cast<uint8_t>(x * 255 / 319);
  return wl::write_indexed_png(path, 320, 212, heat, heat_palette());
}

std::string main_stall(const RenderSession::Result& r) {
  size_t best = 0;
  for (size_t k = 1; k < r.stalls_per_pixel.size(); ++k)
    if (r.stalls_per_pixel[k] > r.stalls_per_pixel[best]) best = k;
  if (r.stalls_per_pixel[best] < 0.005) return "-";
  return fmt::format("{} {:.2f}", stall_info(static_cast<StallReason>(best)).key, r.stalls_per_pixel[best]);
}

// The loop's steady ticks per pixel with all data in L1 (the loop ran fine once already).
double ticks_per_pixel_all_in_l1(const std::string& loop, const Inputs& in) {
  RenderOptions o = in.options;
  o.loop_file = loop_path(loop);
  o.machine.perfect_dcache = true;
  auto created = RenderSession::create(o);
  if (!std::holds_alternative<std::unique_ptr<RenderSession>>(created)) return 0;
  auto rendered = std::get<std::unique_ptr<RenderSession>>(created)->render();
  auto* r = std::get_if<RenderSession::Result>(&rendered);
  return r ? r->ticks_per_pixel : 0;
}

nlohmann::json workload_json(const Outcome& out, const RenderOptions& o) {
  const auto& r = out.result;
  nlohmann::json widths = nlohmann::json::object(), stalls = nlohmann::json::object();
  for (size_t w = 1; w < r.width_histogram.size(); ++w)
    if (r.width_histogram[w]) widths[std::to_string(w)] = r.width_histogram[w];
  for (int k = 0; k < kStallReasonCount; ++k)
    stalls[std::string(stall_info(static_cast<StallReason>(k)).key)] = r.stalls_per_pixel[static_cast<size_t>(k)];
  return {{"loop", out.loop},
          {"scene", o.scene.name},
          {"triangles", o.scene.triangles.size()},
          {"triangle_cycles", r.triangle_cycles},
          {"scanlines", r.scanlines},
          {"warmup_scanlines", out.analysis.empty() ? 0 : out.analysis["summary"]["warmup"].get<uint32_t>()},
          {"pixels", r.pixels},
          {"mismatched_pixels", r.mismatched_pixels},
          {"cycles", r.cycles},
          {"ticks_per_pixel", r.ticks_per_pixel},
          {"ticks_per_pixel_cold", r.ticks_per_pixel_cold},
          {"ticks_per_pixel_all_in_l1", out.ticks_per_pixel_all_in_l1},
          {"loop_ticks_per_pixel", r.loop_ticks_per_pixel},
          {"setup_ticks_per_scanline", r.overhead_per_scanline},
          {"texel_error_mean", out.error.mean},
          {"texel_error_max", out.error.max},
          {"pair_rate", r.pair_rate},
          {"stalls_per_pixel", stalls},
          {"scanline_width_histogram", widths},
          {"memory", out.memory}};
}

void print_detail(const Outcome& out, const RenderFlags& f, const RenderOptions& o) {
  const auto& r = out.result;
  fmt::print("loop {}, scene {} ({} triangles: {}), texture {}\n", out.loop, o.scene.name,
             o.scene.triangles.size(), o.scene.description, f.texture);
  fmt::print("scanlines {}, pixels {}, mismatching pixels {}\n", r.scanlines, r.pixels, r.mismatched_pixels);
  if (r.triangle_cycles)
    fmt::print("per-triangle setup: {} cycles over {} triangles (not in ticks per pixel)\n",
               r.triangle_cycles, r.triangles);
  fmt::print("ticks per pixel {:.2f} steady, {:.2f} with the cold start (fitted: {:.2f} per pixel + "
             "{:.2f} per scanline)\n",
             r.ticks_per_pixel, r.ticks_per_pixel_cold, r.loop_ticks_per_pixel, r.overhead_per_scanline);
  if (!o.machine.perfect_dcache)
    fmt::print("ticks per pixel with every data access an L1 hit: {:.2f}\n", out.ticks_per_pixel_all_in_l1);
  std::string widths;
  for (size_t w = 1; w < r.width_histogram.size() && w <= 8; ++w) widths += fmt::format(" {}:{}", w, r.width_histogram[w]);
  fmt::print("scanline widths (1-8):{}\n", widths);
  fmt::print("texel error against an ideal float mapper: mean {:.3f}, max {:.3f} texels\n", out.error.mean,
             out.error.max);
  std::string stalls;
  for (int k = 0; k < kStallReasonCount; ++k)
    if (r.stalls_per_pixel[static_cast<size_t>(k)] >= 0.005)
      stalls += fmt::format(" {} {:.2f}", stall_info(static_cast<StallReason>(k)).key,
                            r.stalls_per_pixel[static_cast<size_t>(k)]);
  fmt::print("pair rate {:.1f}%, stall cycles per pixel:{}\n", 100 * r.pair_rate, stalls.empty() ? " none" : stalls);
  if (!f.heatmap.empty())
    fmt::print("heatmap {}: blue = 0 up to yellow = {} cycles per pixel\n", f.heatmap, hottest(r.cycles_per_pixel));
  if (!f.memory_heatmap.empty())
    fmt::print("memory heatmap {}: blue = 0 up to yellow = {} memory stall cycles per pixel\n", f.memory_heatmap,
               hottest(r.memory_cycles_per_pixel));
}

void print_table(const std::vector<Outcome>& outs, const RenderOptions& o) {
  fmt::print("scene {} ({} triangles), {} pixels drawn per loop\n", o.scene.name, o.scene.triangles.size(),
             outs.empty() ? 0 : outs.front().result.pixels);
  fmt::print("{:<22} {:>10} {:>11} {:>9} {:>9} {:>9} {:<24} {:>11}\n", "loop", "mismatched", "ticks/pixel",
             "all in L1", "in loop", "pair rate", "main stall per pixel", "texel error");
  for (const Outcome& out : outs) {
    if (out.code == kExitInput || out.code == kExitAborted) {
      fmt::print("{:<22} {}\n", out.loop, "(failed, see above)");
      continue;
    }
    const auto& r = out.result;
    fmt::print("{:<22} {:>10} {:>11.2f} {:>9.2f} {:>9.2f} {:>8.1f}% {:<24} {:>11.3f}\n",
               std::filesystem::path(out.loop).stem().string(), r.mismatched_pixels, r.ticks_per_pixel,
               out.ticks_per_pixel_all_in_l1, r.loop_ticks_per_pixel, 100 * r.pair_rate, main_stall(r), out.error.mean);
  }
}

}  // namespace

int render_command(const RenderFlags& f) {
  Inputs in;
  if (int code = prepare(f, in); code != kExitOk) return code;
  std::vector<Outcome> outs;
  int code = kExitOk;
  for (const std::string& loop : f.loops) {
    outs.push_back(render_loop(loop, in));
    Outcome& out = outs.back();
    out.ticks_per_pixel_all_in_l1 = in.options.machine.perfect_dcache || out.frame.empty()
                                        ? out.result.ticks_per_pixel
                                        : ticks_per_pixel_all_in_l1(loop, in);
    code = std::max(code, outs.back().code);
  }
  const bool table = f.loops.size() > 1;
  if (!f.out_dir.empty()) std::filesystem::create_directories(f.out_dir);
  for (const Outcome& out : outs) {
    if (out.frame.empty()) continue;
    const std::string stem = std::filesystem::path(out.loop).stem().string();
    const std::string png = !f.out_dir.empty() ? f.out_dir + "/" + stem + ".png" : table ? "" : f.png;
    const std::string heat = !f.out_dir.empty() ? f.out_dir + "/" + stem + "-heatmap.png" : table ? "" : f.heatmap;
    const std::string memory = !f.out_dir.empty() ? f.out_dir + "/" + stem + "-memory.png" : table ? "" : f.memory_heatmap;
    for (const std::string& e :
         {png.empty() ? std::string() : wl::write_indexed_png(png, 320, 200, out.frame, in.palette),
          heat.empty() ? std::string() : write_heatmap(heat, out.result.cycles_per_pixel),
          memory.empty() ? std::string() : write_heatmap(memory, out.result.memory_cycles_per_pixel)})
      if (!e.empty()) {
        fmt::print(stderr, "error: {}\n", e);
        code = std::max(code, kExitInput);
      }
  }
  if (f.json) {
    const nlohmann::json parameters = {{"scene", in.options.scene.name}, {"texture", f.texture},
                                       {"prestep", f.prestep},
                                       {"formula", f.pursey ? "pursey" : "longest_scanline"}};
    // One loop: the analyze report of its span routine plus `workload`; several: one
    // `workloads` entry each, with its `summary`.
    nlohmann::json doc = {{"schema", kJsonSchemaVersion}, {"p5sim_version", P5SIM_VERSION},
                          {"machine", machine_json(in.options.machine)}};
    if (!table && !outs.empty() && !outs[0].analysis.empty()) doc = outs[0].analysis;
    doc["parameters"] = parameters;
    nlohmann::json loops = nlohmann::json::array();
    for (const Outcome& out : outs) {
      nlohmann::json w = workload_json(out, in.options);
      if (table && !out.analysis.empty()) w["summary"] = out.analysis["summary"];
      loops.push_back(w);
    }
    if (table) doc["workloads"] = loops;
    else if (!loops.empty()) doc["workload"] = loops[0];
    std::cout << json_text(doc);
  } else if (table) {
    print_table(outs, in.options);
  } else if (!outs.empty() && !outs[0].frame.empty()) {
    print_detail(outs[0], f, in.options);
  }
  return code;
}

}  // namespace p5::cli
