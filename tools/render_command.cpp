#include "tools/render_command.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "driver/render_session.h"
#include "report/json_report.h"
#include "tools/cli_numbers.h"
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

// An error in the options (kind Usage) or in an input file named by them (kind Input).
Diag option_error(std::string message, std::vector<std::string> notes = {},
                  DiagKind kind = DiagKind::Usage) {
  return Diag{"", 0, std::move(message), std::move(notes), kind, std::nullopt};
}

// The scene, texture, rasterizer options and machine shared by every loop of the command.
struct Inputs {
  RenderOptions options;
  wl::Palette palette = wl::gray_palette();
  std::optional<wl::Placement> placement;  // where a mesh scene sits; none on the screen
  uint64_t pixels = 0;                     // what the reference rasterizer draws
};

// "file:12: message" (load_obj's errors) as a Diag.
Diag obj_error(const std::string& path, const std::string& e) {
  Diag d{path, 0, e.substr(std::min(e.size(), path.size() + 2)), {}, DiagKind::Input, std::nullopt};
  int line = 0;
  const char* begin = e.data() + path.size() + 1;
  const char* end = e.data() + e.size();
  if (e.size() > path.size() && e[path.size()] == ':') {
    auto [p, ec] = std::from_chars(begin, end, line);
    if (ec == std::errc() && p + 2 <= end && p[0] == ':' && p[1] == ' ') {
      d.line = line;
      d.message = std::string(p + 2, end);
    }
  }
  return d;
}

// The options that make sense only together, and the values in range.
std::optional<Diag> validate(const RenderFlags& f) {
  for (double a : f.rotate)
    if (!std::isfinite(a) || std::fabs(a) > wl::kMaxDegrees)
      return option_error(
          fmt::format("--rotate: {} is not an angle within +-{} degrees", a, wl::kMaxDegrees));
  if (f.distance && (!std::isfinite(*f.distance) || std::fabs(*f.distance) > wl::kMaxCoordinate))
    return option_error(fmt::format("--distance: {} is not a finite distance within +-{}",
                                   *f.distance, wl::kMaxCoordinate));
  for (const auto& [flag, value] : {std::pair{"--png", &f.png}, std::pair{"--heatmap", &f.heatmap},
                                    std::pair{"--memory-heatmap", &f.memory_heatmap}}) {
    if (value->empty()) continue;
    if (f.loops.size() > 1)
      return option_error(
          fmt::format("{} writes one loop's picture, and {} loops are given", flag, f.loops.size()),
          {"with several --loop, --out DIR writes LOOP.png, LOOP-heatmap.png and "
           "LOOP-memory.png for each"});
    if (!f.out_dir.empty())
      return option_error(
          fmt::format("{} and --out both name the pictures: give one of them", flag));
  }
  return std::nullopt;
}

std::optional<Diag> prepare(const RenderFlags& f, Inputs& in) {
  if (auto d = validate(f)) return d;
  RenderOptions& o = in.options;
  const bool placed = !f.rotate.empty() || f.distance;
  const bool builtin = wl::builtin_scene(f.scene).has_value();
  if (builtin) {
    in.placement = wl::builtin_placement(f.scene);
    if (placed && !in.placement)
      return option_error(
          fmt::format("scene {} is made on the screen: --rotate and --distance do not "
                      "apply to it",
                      f.scene),
          {"they place cube, mesh and OBJ files"});
  } else if (std::filesystem::is_regular_file(f.scene)) {
    in.placement = wl::Placement{};
  } else {
    return option_error(
        fmt::format("no scene '{}' (built in: {})", f.scene, fmt::join(wl::scene_names(), ", ")),
        {}, DiagKind::Input);
  }
  if (in.placement) {
    if (f.rotate.size() == 3) {
      in.placement->rotate_x = f.rotate[0];
      in.placement->rotate_y = f.rotate[1];
      in.placement->rotate_z = f.rotate[2];
    }
    if (f.distance) in.placement->distance = *f.distance;
  }
  if (builtin) {
    o.scene = *wl::builtin_scene(f.scene, placed ? in.placement : std::nullopt);
  } else {
    auto mesh = wl::load_obj(f.scene, f.max_faces);
    if (auto* e = std::get_if<std::string>(&mesh)) return obj_error(f.scene, *e);
    o.scene = {f.scene, "OBJ file", {}, {}};
    o.scene.triangles = wl::project(std::get<wl::Mesh>(mesh), *in.placement, &o.scene.culled);
  }
  if (auto tex = wl::builtin_texture(f.texture)) {
    o.texture = *tex;
  } else {
    auto png = wl::read_texture_png(f.texture);
    if (auto* e = std::get_if<std::string>(&png))
      return option_error(
          "texture " + *e,
          {fmt::format("built-in textures: {}", fmt::join(wl::texture_names(), ", "))},
          DiagKind::Input);
    o.texture = std::get<wl::PalettedTexture>(png).texture;
    in.palette = std::get<wl::PalettedTexture>(png).palette;
  }
  o.raster.prestep = f.prestep;
  if (f.pursey) o.raster.formula = wl::DeltaFormula::Pursey;
  o.machine = f.machine.config();
  if (f.max_steps) o.max_steps_per_span = f.max_steps;
  o.max_memory_mib = f.max_memory_mib;
  for (const wl::Triangle& t : o.scene.triangles)
    wl::draw_texture_triangle(
        t, o.raster, [&](const wl::Span& s) { in.pixels += static_cast<uint64_t>(s.width); });
  return std::nullopt;
}

// Why the scene draws no pixel, for a warning; empty when it draws some.
std::string nothing_drawn(const Inputs& in, const std::string& scene) {
  if (in.pixels) return {};
  const wl::Culled& c = in.options.scene.culled;
  const size_t drawable = in.options.scene.triangles.size();
  const int faces = c.back_faces + c.behind_camera + c.off_screen + static_cast<int>(drawable);
  if (faces == 0) return fmt::format("scene {} has no triangles", scene);
  if (c.back_faces == faces)
    return fmt::format(
        "scene {} draws nothing: all {} faces face away from the camera (a face is drawn "
        "when its corners run clockwise on the screen; reverse their order, or turn the "
        "model with --rotate)",
        scene, faces);
  if (c.behind_camera == faces)
    return fmt::format(
        "scene {} draws nothing: all {} faces are behind the camera (nearer than z = {}; the "
        "camera looks along +z: move the model with --distance)",
        scene, faces, wl::kNearPlane);
  return fmt::format(
      "scene {} draws nothing: of its {} faces, {} face away from the camera, {} are behind "
      "it and {} are off the screen",
      scene, faces, c.back_faces, c.behind_camera, c.off_screen + static_cast<int>(drawable));
}

// One loop's render and everything reported about it.
struct Outcome {
  std::string loop;
  int code = kExitOk;
  std::optional<Diag> error;  // the loop could not be assembled, or its run aborted
  RenderSession::Result result;
  std::optional<wl::TexelError> texel;  // only when the pixels match the reference
  std::vector<uint8_t> frame;
  nlohmann::json analysis;  // the span routines' analyze report (iterations are scanlines)
  nlohmann::json memory;    // the memory hierarchy's counters
  // Steady ticks per pixel with every data access an L1 hit: the figure the loops' headers
  // derive, beside the memory system's.
  double ticks_per_pixel_all_in_l1 = 0;
};

nlohmann::json parameters_json(const RenderFlags& f, const Inputs& in) {
  const RenderOptions& o = in.options;
  nlohmann::json p = {{"scene", o.scene.name},
                      {"texture", f.texture},
                      {"prestep", f.prestep},
                      {"formula", f.pursey ? "pursey" : "longest_scanline"},
                      {"max_steps", o.max_steps_per_span},
                      {"max_memory_mib", o.max_memory_mib},
                      {"max_faces", f.max_faces}};
  f.machine.add_parameters(p);
  if (in.placement) {
    p["rotate"] = {in.placement->rotate_x, in.placement->rotate_y, in.placement->rotate_z};
    p["distance"] = in.placement->distance;
  } else {
    p["rotate"] = nullptr;
    p["distance"] = nullptr;
  }
  return p;
}

Outcome render_loop(const std::string& loop, const Inputs& in) {
  Outcome out{loop};
  RenderOptions o = in.options;
  o.loop_file = loop_path(loop);
  auto created = RenderSession::create(o);
  if (auto* d = std::get_if<Diag>(&created)) {
    out.error = *d;
    out.code = diag_exit_code(d->kind);
    return out;
  }
  auto& session = *std::get<std::unique_ptr<RenderSession>>(created);
  auto rendered = session.render();
  if (auto* d = std::get_if<Diag>(&rendered)) {
    out.error = *d;
    out.code = diag_exit_code(d->kind);
    return out;
  }
  out.result = std::get<RenderSession::Result>(rendered);
  // The texel error measures the span kind's arithmetic: it stands for the loop only when
  // the loop drew what its reference span draws.
  if (!out.result.mismatched_pixels)
    out.texel = wl::texel_error(o.scene, o.raster, session.reference_kind());
  out.frame = session.simulated().pixels;
  out.memory = memory_json(session.pipeline().memory().counters());
  const nlohmann::json parameters = {{"file", o.loop_file}, {"entry", "span"}};
  out.analysis = analysis_json(session.analysis(), session.code().lines, parameters, o.machine, false);
  if (out.result.mismatched_pixels) out.code = kExitMismatch;
  return out;
}

// The robust ends of a heatmap's scale: the 1st and 99th percentile of the drawn pixels.
struct Scale {
  Cycle low = 0, high = 1;
};
Scale scale_of(const std::vector<Cycle>& per_pixel, const std::vector<uint8_t>& drawn) {
  std::vector<Cycle> v;
  for (size_t i = 0; i < per_pixel.size(); ++i)
    if (drawn[i]) v.push_back(per_pixel[i]);
  if (v.empty()) return {};
  auto at = [&](double q) {
    auto k = v.begin() +
             static_cast<std::ptrdiff_t>(std::llround(q * static_cast<double>(v.size() - 1)));
    std::nth_element(v.begin(), k, v.end());
    return *k;
  };
  Scale s{at(0.01), at(0.99)};
  if (s.high <= s.low) s.high = s.low + 1;
  return s;
}

// Heatmap palette: 0 undrawn, 1 the legend's text, 2..255 blue through red to yellow.
constexpr uint8_t kUndrawn = 0, kText = 1, kCold = 2, kHot = 255;
wl::Palette heat_palette() {
  wl::Palette p;
  p[kUndrawn] = {48, 48, 48};
  p[kText] = {255, 255, 255};
  for (int k = kCold; k <= kHot; ++k) {
    const int i = (k - kCold) * 255 / (kHot - kCold);
    const int r = std::min(255, i * 2), g = std::max(0, i * 2 - 255), b = std::max(0, 160 - i * 2);
    p[static_cast<size_t>(k)] = {uint8_t(r), uint8_t(g), uint8_t(b)};
  }
  return p;
}

uint8_t heat(Cycle c, const Scale& s) {
  if (c <= s.low) return kCold;
  if (c >= s.high) return kHot;
  return static_cast<uint8_t>(kCold + (c - s.low) * (kHot - kCold) / (s.high - s.low));
}

// Digits 0-9 in 3x5 pixels, a row per 3 bits.
constexpr uint8_t kDigits[10][5] = {
    {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1},
    {7, 4, 7, 1, 7}, {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7}};

// The number at (x, y), its digits 6x10 pixels each with a 2-pixel gap.
void draw_number(std::vector<uint8_t>& image, int x, int y, Cycle n) {
  for (char ch : std::to_string(n)) {
    for (int row = 0; row < 10; ++row)
      for (int col = 0; col < 6; ++col)
        if (kDigits[ch - '0'][row / 2] & (4 >> (col / 2)))
          image[static_cast<size_t>((y + row) * 320 + x + col)] = kText;
    x += 8;
  }
}
int number_width(Cycle n) { return static_cast<int>(std::to_string(n).size()) * 8 - 2; }

// The frame, then a legend: the colour bar from the scale's low end (left) to its high end
// (right), with the low, middle and high values under it.
constexpr int kLegendRows = 24;
std::string write_heatmap(const std::string& path, const std::vector<Cycle>& per_pixel,
                          const std::vector<uint8_t>& drawn, const Scale& s) {
  constexpr int kW = wl::Frame::kWidth, kH = wl::Frame::kHeight;
  std::vector<uint8_t> image(static_cast<size_t>(kW * (kH + kLegendRows)), kUndrawn);
  for (size_t i = 0; i < per_pixel.size(); ++i)
    if (drawn[i]) image[i] = heat(per_pixel[i], s);
  for (int y = kH + 2; y < kH + 10; ++y)
    for (int x = 0; x < kW; ++x)
      image[static_cast<size_t>(y * kW + x)] =
          static_cast<uint8_t>(kCold + x * (kHot - kCold) / (kW - 1));
  const Cycle middle = (s.low + s.high) / 2;
  draw_number(image, 1, kH + 12, s.low);
  draw_number(image, (kW - number_width(middle)) / 2, kH + 12, middle);
  draw_number(image, kW - 1 - number_width(s.high), kH + 12, s.high);
  return wl::write_indexed_png(path, kW, kH + kLegendRows, image, heat_palette());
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

constexpr const char* kTexelNotMeasured =
    "not measured: the loop's pixels differ from its reference span's";

nlohmann::json workload_json(const Outcome& out, const Inputs& in) {
  const RenderOptions& o = in.options;
  if (out.error)
    return {{"loop", out.loop},
            {"scene", o.scene.name},
            {"triangles", o.scene.triangles.size()},
            {"error", error_json(*out.error)}};
  const auto& r = out.result;
  nlohmann::json widths = nlohmann::json::object(), stalls = nlohmann::json::object();
  for (size_t w = 1; w < r.width_histogram.size(); ++w)
    if (r.width_histogram[w]) widths[std::to_string(w)] = r.width_histogram[w];
  for (int k = 0; k < kStallReasonCount; ++k)
    stalls[std::string(stall_info(static_cast<StallReason>(k)).key)] = r.stalls_per_pixel[static_cast<size_t>(k)];
  nlohmann::json w = {
      {"loop", out.loop},
      {"scene", o.scene.name},
      {"triangles", o.scene.triangles.size()},
      {"triangle_cycles", r.triangle_cycles},
      {"scanlines", r.scanlines},
      {"warmup_scanlines", out.analysis["summary"]["warmup"].get<uint32_t>()},
      {"pixels", r.pixels},
      {"mismatched_pixels", r.mismatched_pixels},
      {"cycles", r.cycles},
      {"ticks_per_pixel", r.ticks_per_pixel},
      {"ticks_per_pixel_cold", r.ticks_per_pixel_cold},
      {"ticks_per_pixel_all_in_l1", out.ticks_per_pixel_all_in_l1},
      {"loop_ticks_per_pixel", r.fit ? nlohmann::json(r.fit->per_pixel) : nlohmann::json()},
      {"setup_ticks_per_scanline", r.fit ? nlohmann::json(r.fit->per_scanline) : nlohmann::json()},
      {"texel_error_mean", out.texel ? nlohmann::json(out.texel->mean) : nlohmann::json()},
      {"texel_error_max", out.texel ? nlohmann::json(out.texel->max) : nlohmann::json()},
      {"pair_rate", r.pair_rate},
      {"stalls_per_pixel", stalls},
      {"scanline_width_histogram", widths},
      {"memory", out.memory}};
  if (!r.fit) w["fit_note"] = r.no_fit;
  if (!out.texel) w["texel_error_note"] = kTexelNotMeasured;
  return w;
}

// The scanline widths present, one by one when they are few, else in ten-odd equal ranges.
std::string widths_text(const std::vector<uint64_t>& h) {
  size_t lo = 0, hi = 0;
  for (size_t w = 1; w < h.size(); ++w)
    if (h[w]) (lo ? lo : lo = w), hi = w;
  if (!lo) return " none";
  const size_t step = hi - lo < 16 ? 1 : (hi - lo + 12) / 12;
  std::string out;
  for (size_t from = lo; from <= hi; from += step) {
    const size_t to = std::min(hi, from + step - 1);
    uint64_t n = 0;
    for (size_t w = from; w <= to; ++w) n += h[w];
    out += step == 1 ? fmt::format(" {}:{}", from, n) : fmt::format(" {}-{}:{}", from, to, n);
  }
  return out;
}

void print_detail(const Outcome& out, const RenderFlags& f, const Inputs& in) {
  const RenderOptions& o = in.options;
  const auto& r = out.result;
  fmt::print("loop {}, scene {} ({} triangles: {}), texture {}\n", out.loop, o.scene.name,
             o.scene.triangles.size(), o.scene.description, f.texture);
  fmt::print("scanlines {}, pixels {}, mismatching pixels {}\n", r.scanlines, r.pixels, r.mismatched_pixels);
  if (r.triangle_cycles)
    fmt::print("per-triangle setup: {} cycles over {} triangles (not in ticks per pixel)\n",
               r.triangle_cycles, r.triangles);
  const std::string fit = r.fit ? fmt::format("fitted: {:.2f} per pixel + {:.2f} per scanline",
                                              r.fit->per_pixel, r.fit->per_scanline)
                                : "no per-pixel and per-scanline fit: " + r.no_fit;
  fmt::print("ticks per pixel {:.2f} steady, {:.2f} with the cold start ({})\n", r.ticks_per_pixel,
             r.ticks_per_pixel_cold, fit);
  if (!o.machine.perfect_dcache)
    fmt::print("ticks per pixel with every data access an L1 hit: {:.2f}\n", out.ticks_per_pixel_all_in_l1);
  fmt::print("scanline widths:{}\n", widths_text(r.width_histogram));
  if (out.texel)
    fmt::print("texel error against an ideal float mapper: mean {:.3f}, max {:.3f} texels\n",
               out.texel->mean, out.texel->max);
  else
    fmt::print("texel error against an ideal float mapper: {}\n", kTexelNotMeasured);
  std::string stalls;
  for (int k = 0; k < kStallReasonCount; ++k)
    if (r.stalls_per_pixel[static_cast<size_t>(k)] >= 0.005)
      stalls += fmt::format(" {} {:.2f}", stall_info(static_cast<StallReason>(k)).key,
                            r.stalls_per_pixel[static_cast<size_t>(k)]);
  fmt::print("pair rate {:.1f}%, stall cycles per pixel:{}\n", 100 * r.pair_rate, stalls.empty() ? " none" : stalls);
  if (!f.heatmap.empty()) {
    const Scale s = scale_of(r.cycles_per_pixel, r.drawn);
    fmt::print("heatmap {}: blue = {} up to yellow = {} cycles per pixel (1st to 99th percentile), "
               "gray = not "
               "drawn\n",
               f.heatmap, s.low, s.high);
  }
  if (!f.memory_heatmap.empty()) {
    const Scale s = scale_of(r.memory_cycles_per_pixel, r.drawn);
    fmt::print(
        "memory heatmap {}: blue = {} up to yellow = {} memory stall cycles per pixel (1st to 99th "
        "percentile; a scanline's average), gray = not drawn\n",
        f.memory_heatmap, s.low, s.high);
  }
}

void print_table(const std::vector<Outcome>& outs, const Inputs& in) {
  fmt::print("scene {} ({} triangles), {} pixels drawn per loop\n", in.options.scene.name,
             in.options.scene.triangles.size(), in.pixels);
  fmt::print("{:<22} {:>10} {:>11} {:>9} {:>9} {:>9} {:<24} {:>11}\n", "loop", "mismatched", "ticks/pixel",
             "all in L1", "in loop", "pair rate", "main stall per pixel", "texel error");
  for (const Outcome& out : outs) {
    const std::string name = std::filesystem::path(out.loop).stem().string();
    if (out.error) {
      fmt::print("{:<22} (failed: {})\n", name, out.error->message);
      continue;
    }
    const auto& r = out.result;
    fmt::print("{:<22} {:>10} {:>11.2f} {:>9.2f} {:>9} {:>8.1f}% {:<24} {:>11}\n", name,
               r.mismatched_pixels, r.ticks_per_pixel, out.ticks_per_pixel_all_in_l1,
               r.fit ? fmt::format("{:.2f}", r.fit->per_pixel) : "-", 100 * r.pair_rate,
               main_stall(r), out.texel ? fmt::format("{:.3f}", out.texel->mean) : "-");
  }
}

// The pictures of one loop: the paths --png, --heatmap and --memory-heatmap or --out give.
int write_pictures(const Outcome& out, const RenderFlags& f, const Inputs& in) {
  const std::string stem = std::filesystem::path(out.loop).stem().string();
  const bool dir = !f.out_dir.empty();
  const std::string png = dir ? f.out_dir + "/" + stem + ".png" : f.png;
  const std::string heat = dir ? f.out_dir + "/" + stem + "-heatmap.png" : f.heatmap;
  const std::string memory = dir ? f.out_dir + "/" + stem + "-memory.png" : f.memory_heatmap;
  const auto& r = out.result;
  int code = kExitOk;
  for (const std::string& e :
       {png.empty() ? std::string() : wl::write_indexed_png(png, 320, 200, out.frame, in.palette),
        heat.empty() ? std::string()
                     : write_heatmap(heat, r.cycles_per_pixel, r.drawn,
                                     scale_of(r.cycles_per_pixel, r.drawn)),
        memory.empty() ? std::string()
                       : write_heatmap(memory, r.memory_cycles_per_pixel, r.drawn,
                                       scale_of(r.memory_cycles_per_pixel, r.drawn))})
    if (!e.empty()) {
      fmt::print(stderr, "error: {}\n", e);
      code = kExitInput;
    }
  return code;
}

}  // namespace

CLI::App* add_render_subcommand(CLI::App& app, RenderFlags& f) {
  auto* rc = app.add_subcommand("render", "draw a scene with a loop; compare with the reference");
  rc->add_option("--loop", f.loops,
                 "asm file with a `span` routine, or a name in asm/ (repeat for a table)")
      ->required();
  rc->add_option("--scene", f.scene, "built-in scene or an OBJ file (default quad0)");
  rc->add_option("--rotate", f.rotate, "rotation X,Y,Z in degrees of cube, mesh or an OBJ file")
      ->delimiter(',')
      ->expected(3)
      ->check(real_number());
  rc->add_option_function<double>(
        "--distance", [&f](const double& d) { f.distance = d; },
        "distance along +z of cube, mesh or an OBJ file (OBJ default 3)")
      ->check(real_number());
  rc->add_option("--texture", f.texture,
                 "checker, xor, noise, or a 256x256 8-bit PNG (default xor)");
  rc->add_option("--png", f.png, "write the simulated frame");
  rc->add_option("--heatmap", f.heatmap, "write the cycles spent per pixel");
  rc->add_option("--memory-heatmap", f.memory_heatmap,
                 "write the memory stall cycles per pixel (misses, write buffers)");
  rc->add_option("--out", f.out_dir,
                 "write LOOP.png, LOOP-heatmap.png and LOOP-memory.png here, for every loop");
  rc->add_option(
        "--max-steps", f.max_steps,
        fmt::format("stop with an error when a span call runs this many steps (default {})",
                    RenderOptions::kDefaultMaxStepsPerSpan))
      ->check(whole_number(1, ~uint64_t{0}))
      ->type_name("N");
  add_memory_limit(*rc, f.max_memory_mib);
  rc->add_option("--max-faces", f.max_faces,
                 fmt::format("triangles an OBJ file may hold, at most (default {})",
                             wl::kDefaultMaxFaces))
      ->check(whole_number(1, 100'000'000))
      ->type_name("N");
  rc->add_flag("--prestep", f.prestep, "pre-step u and v (fatmap section 15)");
  rc->add_flag("--pursey", f.pursey, "Mark Pursey's delta formula (section 8)");
  f.machine.add_to(*rc);
  rc->add_flag("--json", f.json, "the report as JSON");
  return rc;
}

int render_command(const RenderFlags& f) {
  Inputs in;
  nlohmann::json doc = {{"schema", kJsonSchemaVersion}, {"p5sim_version", P5SIM_VERSION}};
  if (auto d = prepare(f, in)) {
    fmt::print(stderr, "{}", d->format());
    if (f.json) {
      doc["error"] = error_json(*d);
      std::cout << json_text(doc);
    }
    return diag_exit_code(d->kind);
  }
  const std::string nothing = nothing_drawn(in, f.scene);
  if (!nothing.empty()) fmt::print(stderr, "warning: {}\n", nothing);
  std::vector<Outcome> outs;
  int code = kExitOk;
  for (const std::string& loop : f.loops) {
    outs.push_back(render_loop(loop, in));
    Outcome& out = outs.back();
    if (out.error) fmt::print(stderr, "{}", out.error->format());
    if (out.result.mismatched_pixels)
      fmt::print(stderr, "error: {}: {} pixels differ from the reference rasterizer\n", loop,
                 out.result.mismatched_pixels);
    if (!out.error)
      out.ticks_per_pixel_all_in_l1 = in.options.machine.perfect_dcache
                                          ? out.result.ticks_per_pixel
                                          : ticks_per_pixel_all_in_l1(loop, in);
    code = std::max(code, out.code);
  }
  const bool table = f.loops.size() > 1;
  if (!f.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(f.out_dir, ec);
    if (ec) {
      fmt::print(stderr, "error: --out {}: {}\n", f.out_dir, ec.message());
      return kExitInput;
    }
  }
  for (const Outcome& out : outs)
    if (!out.error) code = std::max(code, write_pictures(out, f, in));
  if (f.json) {
    // One loop: the analyze report of its span routine plus `workload`; several: one
    // `workloads` entry each, with its `summary`. A failed loop's entry has its `error`.
    doc["machine"] = machine_json(in.options.machine);
    if (!table && !outs[0].error) doc = outs[0].analysis;
    nlohmann::json parameters = parameters_json(f, in);
    if (table)
      parameters["loops"] = f.loops;
    else
      parameters["loop"] = loop_path(f.loops[0]);
    doc["parameters"] = parameters;
    if (!nothing.empty()) doc["warnings"] = {nothing};
    nlohmann::json loops = nlohmann::json::array();
    for (const Outcome& out : outs) {
      nlohmann::json w = workload_json(out, in);
      if (table && !out.error) w["summary"] = out.analysis["summary"];
      loops.push_back(w);
    }
    if (table) {
      doc["workloads"] = loops;
    } else {
      doc["workload"] = loops[0];
      if (outs[0].error) doc["error"] = error_json(*outs[0].error);
    }
    std::cout << json_text(doc);
  } else if (table) {
    print_table(outs, in);
  } else if (!outs[0].error) {
    print_detail(outs[0], f, in);
  }
  return code;
}

}  // namespace p5::cli
