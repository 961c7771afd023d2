#include "report/render_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "report/json_report.h"
#include "workloads/png_io.h"

namespace p5 {
namespace {

namespace wl = workloads;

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

// Digits 0-9 and the decimal point in 3x5 pixels, a row per 3 bits.
constexpr uint8_t kDigits[10][5] = {
    {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1},
    {7, 4, 7, 1, 7}, {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7}};
constexpr uint8_t kPoint[5] = {0, 0, 0, 0, 2};

// A number's text at (x, y), each character 6x10 pixels with a 2-pixel gap.
void draw_label(std::vector<uint8_t>& image, int width, int x, int y, const std::string& text) {
  for (char ch : text) {
    const uint8_t* glyph = ch == '.' ? kPoint : kDigits[ch - '0'];
    for (int row = 0; row < 10; ++row)
      for (int col = 0; col < 6; ++col)
        if (glyph[row / 2] & (4 >> (col / 2)))
          image[static_cast<size_t>((y + row) * width + x + col)] = kText;
    x += 8;
  }
}
int label_width(const std::string& text) { return static_cast<int>(text.size()) * 8 - 2; }

// The frame's colours (kUndrawn or kCold..kHot per pixel), then a legend: the colour bar
// from kCold (left) to kHot (right), with the values of its ends and middle under it.
constexpr int kLegendRows = 24;
std::string draw_picture(const std::string& path, std::vector<uint8_t> image, wl::Screen screen,
                         const std::array<std::string, 3>& labels) {
  const int kW = screen.width, kH = screen.height;
  image.resize(static_cast<size_t>(kW * (kH + kLegendRows)), kUndrawn);
  for (int y = kH + 2; y < kH + 10; ++y)
    for (int x = 0; x < kW; ++x)
      image[static_cast<size_t>(y * kW + x)] =
          static_cast<uint8_t>(kCold + x * (kHot - kCold) / (kW - 1));
  draw_label(image, kW, 1, kH + 12, labels[0]);
  draw_label(image, kW, (kW - label_width(labels[1])) / 2, kH + 12, labels[1]);
  draw_label(image, kW, kW - 1 - label_width(labels[2]), kH + 12, labels[2]);
  return wl::write_indexed_png(path, kW, kH + kLegendRows, image, heat_palette());
}

// The texel-error image's scale: logarithmic from kLeastError (kCold) to kMostError (kHot)
// texels, two decades either side of one texel, so that pictures of different loops compare.
constexpr double kLeastError = 0.01, kMostError = 100;
uint8_t error_colour(double texels) {
  const double at = std::log10(std::clamp(texels, kLeastError, kMostError) / kLeastError) /
                    std::log10(kMostError / kLeastError);
  return static_cast<uint8_t>(kCold + std::lround(at * (kHot - kCold)));
}

std::string main_stall(const RenderResult& r) {
  size_t best = 0;
  for (size_t k = 1; k < r.stalls_per_pixel.size(); ++k)
    if (r.stalls_per_pixel[k] > r.stalls_per_pixel[best]) best = k;
  if (r.stalls_per_pixel[best] < 0.005) return "-";
  return fmt::format("{} {:.2f}", stall_info(static_cast<StallReason>(best)).key,
                     r.stalls_per_pixel[best]);
}

constexpr const char* kTexelNotMeasured =
    "not measured: the loop's pixels differ from its reference span's";

nlohmann::json workload_json(const LoopRender& out, const RenderInputs& in) {
  if (out.error)
    return {{"loop", out.loop},
            {"scene", in.scene.name},
            {"triangles", in.scene.triangles.size()},
            {"error", error_json(*out.error)}};
  const auto& r = out.result;
  nlohmann::json widths = nlohmann::json::object(), stalls = nlohmann::json::object();
  for (size_t w = 1; w < r.width_histogram.size(); ++w)
    if (r.width_histogram[w]) widths[std::to_string(w)] = r.width_histogram[w];
  for (int k = 0; k < kStallReasonCount; ++k)
    stalls[std::string(stall_info(static_cast<StallReason>(k)).key)] =
        r.stalls_per_pixel[static_cast<size_t>(k)];
  nlohmann::json w = {
      {"loop", out.loop},
      {"scene", in.scene.name},
      {"triangles", in.scene.triangles.size()},
      {"triangle_cycles", r.triangle_cycles},
      {"scanlines", r.scanlines},
      {"warmup_scanlines", out.analysis["summary"]["warmup"].get<uint32_t>()},
      {"pixels", r.pixels},
      {"mismatched_pixels", r.mismatched_pixels},
      {"cycles", r.cycles},
      {"ticks_per_pixel", r.ticks_per_pixel},
      {"ticks_per_pixel_cold", r.ticks_per_pixel_cold},
      {"ticks_per_pixel_all_in_l1", out.ticks_per_pixel_all_in_l1},
      {"whole_triangle_ticks_per_pixel",
       out.whole_triangle ? nlohmann::json(out.whole_triangle->ticks_per_pixel) : nlohmann::json()},
      {"whole_triangle_mismatched_pixels",
       out.whole_triangle ? nlohmann::json(out.whole_triangle->mismatched_pixels)
                          : nlohmann::json()},
      {"loop_ticks_per_pixel", r.fit ? nlohmann::json(r.fit->per_pixel) : nlohmann::json()},
      {"setup_ticks_per_scanline", r.fit ? nlohmann::json(r.fit->per_scanline) : nlohmann::json()},
      {"texel_error_mean", out.texel ? nlohmann::json(out.texel->mean) : nlohmann::json()},
      {"texel_error_max", out.texel ? nlohmann::json(out.texel->max) : nlohmann::json()},
      {"perspective_texel_error_mean",
       out.texel ? nlohmann::json(out.texel->perspective_mean) : nlohmann::json()},
      {"perspective_texel_error_max",
       out.texel ? nlohmann::json(out.texel->perspective_max) : nlohmann::json()},
      {"divides", r.divides},
      {"pixels_per_divide",
       r.divides ? nlohmann::json(static_cast<double>(r.pixels) / static_cast<double>(r.divides))
                 : nlohmann::json()},
      {"divide_exposed_clocks", r.divides
                                    ? nlohmann::json(static_cast<double>(r.divide_exposed_clocks) /
                                                     static_cast<double>(r.divides))
                                    : nlohmann::json()},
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

// Everything that decides the figures, with the loops: enough to rerun it.
nlohmann::json parameters_json(const std::vector<LoopRender>& outs, const RenderInputs& in) {
  nlohmann::json p = {
      {"scene", in.scene.name},
      {"size", fmt::format("{}x{}", in.scene.screen.width, in.scene.screen.height)},
      {"texture", in.texture},
      {"prestep", in.raster.prestep},
      {"formula", in.raster.formula == wl::DeltaFormula::Pursey ? "pursey" : "longest_scanline"},
      {"max_steps", in.max_steps_per_span},
      {"max_memory_mib", in.max_memory_mib},
      {"max_faces", in.max_faces}};
  add_machine_parameters(p, in.machine);
  if (outs.size() > 1) {
    p["loops"] = nlohmann::json::array();
    for (const LoopRender& out : outs) p["loops"].push_back(out.loop);
  } else {
    p["loop"] = outs[0].file;
  }
  if (in.placement) {
    p["rotate"] = {in.placement->rotate_x, in.placement->rotate_y, in.placement->rotate_z};
    p["distance"] = in.placement->distance;
  } else {
    p["rotate"] = nullptr;
    p["distance"] = nullptr;
  }
  return p;
}

// " at WxH" when the screen is not the default 320x200.
std::string screen_text(const wl::Scene& s) {
  return s.screen == wl::Screen{} ? "" : fmt::format(" at {}x{}", s.screen.width, s.screen.height);
}

}  // namespace

std::string nothing_drawn(const RenderInputs& in, const std::string& scene) {
  if (in.pixels) return {};
  const wl::Culled& c = in.scene.culled;
  const size_t drawable = in.scene.triangles.size();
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

std::string render_detail_text(const LoopRender& out, const RenderInputs& in,
                               const PicturePaths& pictures) {
  const auto& r = out.result;
  std::string text = fmt::format("loop {}, scene {}{} ({} triangles: {}), texture {}\n", out.loop,
                                 in.scene.name, screen_text(in.scene), in.scene.triangles.size(),
                                 in.scene.description, in.texture);
  text += fmt::format("scanlines {}, pixels {}, mismatching pixels {}\n", r.scanlines, r.pixels,
                      r.mismatched_pixels);
  if (r.triangle_cycles)
    text +=
        fmt::format("per-triangle setup: {} clocks over {} triangles (not in clocks per pixel)\n",
                    r.triangle_cycles, r.triangles);
  const std::string fit = r.fit ? fmt::format("fitted: {:.2f} per pixel + {:.2f} per scanline",
                                              r.fit->per_pixel, r.fit->per_scanline)
                                : "no per-pixel and per-scanline fit: " + r.no_fit;
  text += fmt::format("clocks per pixel {:.2f} steady, {:.2f} with the cold start ({})\n",
                      r.ticks_per_pixel, r.ticks_per_pixel_cold, fit);
  if (!in.machine.perfect_dcache)
    text += fmt::format("clocks per pixel with every data access an L1 hit: {:.2f}\n",
                        out.ticks_per_pixel_all_in_l1);
  if (out.whole_triangle)
    text += fmt::format(
        "clocks per pixel with the triangle routine in the simulator too: {:.2f} (every clock "
        "of the scene, the triangle setup and scanline walk included), mismatching pixels {}\n",
        out.whole_triangle->ticks_per_pixel, out.whole_triangle->mismatched_pixels);
  text += fmt::format("scanline widths:{}\n", widths_text(r.width_histogram));
  if (out.texel)
    text += fmt::format(
        "texel error against the exact affine mapper: mean {:.3f}, max {:.3f} texels; against "
        "the exact perspective mapper: mean {:.3f}, max {:.3f}\n",
        out.texel->mean, out.texel->max, out.texel->perspective_mean, out.texel->perspective_max);
  else
    text += fmt::format("texel error against the exact mappers: {}\n", kTexelNotMeasured);
  if (r.divides)
    text += fmt::format(
        "divides {}, one per {:.1f} pixels; {:.1f} clocks of each not hidden (the waits it "
        "caused)\n",
        r.divides, static_cast<double>(r.pixels) / static_cast<double>(r.divides),
        static_cast<double>(r.divide_exposed_clocks) / static_cast<double>(r.divides));
  std::string stalls;
  for (int k = 0; k < kStallReasonCount; ++k)
    if (r.stalls_per_pixel[static_cast<size_t>(k)] >= 0.005)
      stalls += fmt::format(" {} {:.2f}", stall_info(static_cast<StallReason>(k)).key,
                            r.stalls_per_pixel[static_cast<size_t>(k)]);
  text += fmt::format("pair rate {:.1f}%, stall clocks per pixel:{}\n", 100 * r.pair_rate,
                      stalls.empty() ? " none" : stalls);
  if (!pictures.heatmap.empty()) {
    const Scale s = scale_of(r.cycles_per_pixel, r.drawn);
    text += fmt::format(
        "heatmap {}: blue = {} up to yellow = {} clocks per pixel (1st to 99th percentile), "
        "gray = not drawn\n",
        pictures.heatmap, s.low, s.high);
  }
  if (!pictures.memory_heatmap.empty()) {
    const Scale s = scale_of(r.memory_cycles_per_pixel, r.drawn);
    text += fmt::format(
        "memory heatmap {}: blue = {} up to yellow = {} memory stall clocks per pixel (1st to 99th "
        "percentile; a scanline's average), gray = not drawn\n",
        pictures.memory_heatmap, s.low, s.high);
  }
  if (!pictures.error_image.empty() && out.texel)
    text += fmt::format(
        "texel-error image {}: texels from the exact perspective mapper, blue = {} or less, red "
        "= 1, yellow = {} or more, gray = not drawn\n",
        pictures.error_image, kLeastError, kMostError);
  return text;
}

std::string render_table_text(const std::vector<LoopRender>& outs, const RenderInputs& in) {
  std::string text =
      fmt::format("scene {}{} ({} triangles), {} pixels drawn per loop\n", in.scene.name,
                  screen_text(in.scene), in.scene.triangles.size(), in.pixels);
  // With --triangle, the whole triangle's clocks per pixel beside the span's (and its
  // mismatches after a slash when there are any).
  const bool whole = std::any_of(outs.begin(), outs.end(),
                                 [](const LoopRender& o) { return o.whole_triangle.has_value(); });
  text += fmt::format("{:<22} {:>10} {:>12} {:>9} {:>9} {:>9} {:<24} {:>14} {:>14} {:>8} {:>8}{}\n",
                      "loop", "mismatched", "clocks/pixel", "all in L1", "in loop", "pair rate",
                      "main stall per pixel", "affine err/max", "persp err/max", "px/div",
                      "div wait", whole ? fmt::format(" {:>10}", "triangle") : "");
  for (const LoopRender& out : outs) {
    const std::string name = std::filesystem::path(out.loop).stem().string();
    if (out.error) {
      text += fmt::format("{:<22} (failed: {})\n", name, out.error->message);
      continue;
    }
    const auto& r = out.result;
    // Mean and max texels from a yardstick.
    auto error = [&](double workloads::TexelError::*mean, double workloads::TexelError::*max) {
      return out.texel ? fmt::format("{:.3f}/{:.1f}", *out.texel.*mean, *out.texel.*max) : "-";
    };
    auto per_divide = [&](double v) {
      return r.divides ? fmt::format("{:.1f}", v / static_cast<double>(r.divides)) : "-";
    };
    std::string triangle;
    if (whole)
      triangle =
          fmt::format(" {:>10}", !out.whole_triangle ? std::string("-")
                                 : out.whole_triangle->mismatched_pixels
                                     ? fmt::format("{:.2f}/{}", out.whole_triangle->ticks_per_pixel,
                                                   out.whole_triangle->mismatched_pixels)
                                     : fmt::format("{:.2f}", out.whole_triangle->ticks_per_pixel));
    text += fmt::format(
        "{:<22} {:>10} {:>12.2f} {:>9.2f} {:>9} {:>8.1f}% {:<24} {:>14} {:>14} {:>8} {:>8}{}\n",
        name, r.mismatched_pixels, r.ticks_per_pixel, out.ticks_per_pixel_all_in_l1,
        r.fit ? fmt::format("{:.2f}", r.fit->per_pixel) : "-", 100 * r.pair_rate, main_stall(r),
        error(&workloads::TexelError::mean, &workloads::TexelError::max),
        error(&workloads::TexelError::perspective_mean, &workloads::TexelError::perspective_max),
        per_divide(static_cast<double>(r.pixels)),
        per_divide(static_cast<double>(r.divide_exposed_clocks)), triangle);
  }
  return text;
}

std::string write_heatmap(const std::string& path, const std::vector<Cycle>& per_pixel,
                          const std::vector<uint8_t>& drawn, workloads::Screen screen) {
  const Scale s = scale_of(per_pixel, drawn);
  std::vector<uint8_t> image(per_pixel.size(), kUndrawn);
  for (size_t i = 0; i < per_pixel.size(); ++i)
    if (drawn[i]) image[i] = heat(per_pixel[i], s);
  return draw_picture(
      path, std::move(image), screen,
      {std::to_string(s.low), std::to_string((s.low + s.high) / 2), std::to_string(s.high)});
}

std::string write_error_image(const std::string& path, const std::vector<float>& per_pixel,
                              const std::vector<uint8_t>& drawn, workloads::Screen screen) {
  std::vector<uint8_t> image(per_pixel.size(), kUndrawn);
  for (size_t i = 0; i < per_pixel.size(); ++i)
    if (drawn[i]) image[i] = error_colour(per_pixel[i]);
  return draw_picture(path, std::move(image), screen, {"0.01", "1", "100"});
}

nlohmann::json span_analysis_json(const Analysis& a, const std::vector<int>& lines,
                                  const std::string& loop_file, const MachineConfig& m) {
  nlohmann::json doc = report_document({{"file", loop_file}, {"entry", "span"}}, m);
  doc["summary"] = summary_json(a);
  doc["instructions"] = instructions_json(a, lines);
  return doc;
}

nlohmann::json render_json(const std::vector<LoopRender>& outs, const RenderInputs& in,
                           const std::vector<std::string>& warnings) {
  const bool table = outs.size() > 1;
  nlohmann::json doc = {{"schema", kJsonSchemaVersion},
                        {"p5sim_version", P5SIM_VERSION},
                        {"machine", machine_json(in.machine)}};
  if (!table && !outs[0].error) doc = outs[0].analysis;
  doc["parameters"] = parameters_json(outs, in);
  if (!warnings.empty()) doc["warnings"] = warnings;
  nlohmann::json loops = nlohmann::json::array();
  for (const LoopRender& out : outs) {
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
  return doc;
}

}  // namespace p5
