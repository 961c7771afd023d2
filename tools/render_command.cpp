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
#include "report/render_report.h"
#include "tools/cli_numbers.h"
#include "workloads/png_io.h"
#include "workloads/span_contract.h"
#include "workloads/textures.h"

namespace p5::cli {
namespace {

namespace wl = workloads;

// A loop is a file, or the name of one in asm/ ("tmap_6tick", "tmap_seed_c"): its .asm, else
// its .c.
std::string loop_path(const std::string& name) {
  if (std::filesystem::exists(name)) return name;
  const std::string in_asm = std::string(P5SIM_ASM_DIR) + "/" + name;
  return std::filesystem::exists(in_asm + ".c") && !std::filesystem::exists(in_asm + ".asm")
             ? in_asm + ".c"
             : in_asm + ".asm";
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

// "WxH" within what the frame buffer's room in the memory map holds.
std::variant<wl::Screen, Diag> parse_size(const std::string& text) {
  wl::Screen s;
  const char* end = text.data() + text.size();
  auto [x, e1] = std::from_chars(text.data(), end, s.width);
  const bool parsed = e1 == std::errc() && x < end && (*x == 'x' || *x == 'X') &&
                      std::from_chars(x + 1, end, s.height) == std::from_chars_result{end, {}};
  if (!parsed)
    return option_error(fmt::format("--size: '{}' is not WIDTHxHEIGHT, such as 640x480", text));
  const auto bytes = static_cast<uint64_t>(std::max(s.width, 0)) * std::max(s.height, 0);
  if (s.width < wl::kMinScreenSide || s.height < wl::kMinScreenSide ||
      s.width > wl::kMaxScreenSide || s.height > wl::kMaxScreenSide ||
      bytes > wl::contract::kFrameBytes)
    return option_error(
        fmt::format("--size: {}x{} does not fit: each side {} to {} pixels, and at most {} "
                    "pixels in all (the frame buffer's room at 0x{:08x})",
                    s.width, s.height, wl::kMinScreenSide, wl::kMaxScreenSide,
                    wl::contract::kFrameBytes, wl::contract::kFrame),
        {"1024x768 and 1280x800 fit"});
  return s;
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
                                    std::pair{"--memory-heatmap", &f.memory_heatmap},
                                    std::pair{"--error-image", &f.error_image}}) {
    if (value->empty()) continue;
    if (f.loops.size() > 1)
      return option_error(
          fmt::format("{} writes one loop's picture, and {} loops are given", flag, f.loops.size()),
          {"with several --loop, --out DIR writes LOOP.png, LOOP-heatmap.png, "
           "LOOP-memory.png and LOOP-error.png for each"});
    if (!f.out_dir.empty())
      return option_error(
          fmt::format("{} and --out both name the pictures: give one of them", flag));
  }
  return std::nullopt;
}

std::optional<Diag> prepare(const RenderFlags& f, Inputs& in) {
  if (auto d = validate(f)) return d;
  const auto size = parse_size(f.size);
  if (auto* d = std::get_if<Diag>(&size)) return *d;
  const wl::Screen screen = std::get<wl::Screen>(size);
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
    o.scene = *wl::builtin_scene(f.scene, placed ? in.placement : std::nullopt, screen);
  } else {
    auto mesh = wl::load_obj(f.scene, f.max_faces);
    if (auto* e = std::get_if<std::string>(&mesh)) return obj_error(f.scene, *e);
    o.scene = {f.scene, "OBJ file", {}, {}, screen};
    o.scene.triangles =
        wl::project(std::get<wl::Mesh>(mesh), *in.placement, screen, &o.scene.culled);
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
  o.raster.clip_to(screen);
  o.raster.prestep = f.prestep;
  if (f.pursey) o.raster.formula = wl::DeltaFormula::Pursey;
  o.machine = f.machine.config();
  if (f.max_steps) o.max_steps_per_span = f.max_steps;
  o.max_memory_mib = f.max_memory_mib;
  o.build = f.build;
  o.linked_files = f.link;
  o.triangle_file = f.triangle;
  for (const wl::Triangle& t : o.scene.triangles)
    wl::draw_texture_triangle(
        t, o.raster, [&](const wl::Span& s) { in.pixels += static_cast<uint64_t>(s.width); });
  return std::nullopt;
}

// The pictures of one loop: the paths --png, --heatmap, --memory-heatmap and --error-image
// or --out give.
PicturePaths picture_paths(const std::string& loop, const RenderFlags& f) {
  if (f.out_dir.empty()) return {f.png, f.heatmap, f.memory_heatmap, f.error_image};
  const std::string stem = f.out_dir + "/" + std::filesystem::path(loop).stem().string();
  return {stem + ".png", stem + "-heatmap.png", stem + "-memory.png", stem + "-error.png"};
}

int write_pictures(const LoopRender& out, const RenderFlags& f, const Inputs& in) {
  const PicturePaths to = picture_paths(out.loop, f);
  const auto& r = out.result;
  int code = kExitOk;
  auto report = [&](const std::string& e) {
    if (e.empty()) return;
    fmt::print(stderr, "error: {}\n", e);
    code = kExitInput;
  };
  if (!to.frame.empty())
    report(wl::write_indexed_png(to.frame, out.frame.width, out.frame.height, out.frame.pixels,
                                 in.palette));
  if (!to.heatmap.empty()) report(write_heatmap(to.heatmap, r.cycles_per_pixel, r.drawn, r.screen));
  if (!to.memory_heatmap.empty())
    report(write_heatmap(to.memory_heatmap, r.memory_cycles_per_pixel, r.drawn, r.screen));
  // The error image measures the loop's reference span, so only when the loop matches it;
  // the mismatch is the error then, and its exit code the run's.
  if (!to.error_image.empty() && out.texel)
    report(write_error_image(to.error_image, out.texel->perspective_per_pixel, r.drawn, r.screen));
  else if (!f.error_image.empty())
    fmt::print(stderr,
               "warning: {}: no texel-error image: {}'s pixels differ from its reference "
               "span's\n",
               f.error_image, out.loop);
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
  rc->add_option("--size", f.size,
                 "WxH of the screen; the built-in scenes fill it (default 320x200)")
      ->type_name("WxH");
  rc->add_option("--texture", f.texture,
                 "checker, xor, noise, or a 256x256 8-bit PNG (default xor)");
  rc->add_option("--png", f.png, "write the simulated frame");
  rc->add_option("--heatmap", f.heatmap, "write the clocks spent per pixel");
  rc->add_option("--memory-heatmap", f.memory_heatmap,
                 "write the memory stall clocks per pixel (misses, write buffers)");
  rc->add_option("--error-image", f.error_image,
                 "write each pixel's texel error against the exact perspective mapper");
  rc->add_option("--out", f.out_dir,
                 "write LOOP.png, LOOP-heatmap.png, LOOP-memory.png and LOOP-error.png here, for "
                 "every loop");
  rc->add_option(
        "--max-steps", f.max_steps,
        fmt::format("stop with an error when a span call runs this many steps (default {})",
                    RenderOptions::kDefaultMaxStepsPerSpan))
      ->check(whole_number(1, ~uint64_t{0}))
      ->type_name("N");
  add_memory_limit(*rc, f.max_memory_mib);
  add_build_options(*rc, f.build);
  rc->add_option("--triangle", f.triangle,
                 "also draw the scene with this triangle routine (asm/triangle.c) calling the "
                 "loop per scanline, all in the simulator");
  rc->add_option("--link", f.link,
                 "a source file linked with every loop's (its helpers, in any language; "
                 "repeatable)");
  rc->add_option(
        "--max-faces", f.max_faces,
        fmt::format("triangles an OBJ file may hold, at most (default {})", wl::kDefaultMaxFaces))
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
  if (auto d = prepare(f, in)) {
    fmt::print(stderr, "{}", d->format());
    if (f.json) std::cout << json_text(error_document(*d));
    return diag_exit_code(d->kind);
  }
  const RenderOptions& o = in.options;
  const RenderInputs report{.scene = o.scene,
                            .texture = f.texture,
                            .pixels = in.pixels,
                            .machine = o.machine,
                            .raster = o.raster,
                            .placement = in.placement,
                            .max_steps_per_span = o.max_steps_per_span,
                            .max_memory_mib = o.max_memory_mib,
                            .max_faces = f.max_faces};
  const std::string nothing = nothing_drawn(report, f.scene);
  if (!nothing.empty()) fmt::print(stderr, "warning: {}\n", nothing);
  std::vector<LoopRender> outs;
  int code = kExitOk;
  for (const std::string& loop : f.loops) {
    RenderOptions with_loop = o;
    with_loop.loop_file = loop_path(loop);
    outs.push_back(render_loop(with_loop, loop));
    const LoopRender& out = outs.back();
    if (out.error) fmt::print(stderr, "{}", out.error->format());
    if (out.result.mismatched_pixels)
      fmt::print(stderr, "error: {}: {} pixels differ from the reference rasterizer\n", loop,
                 out.result.mismatched_pixels);
    const bool whole_mismatch = out.whole_triangle && out.whole_triangle->mismatched_pixels;
    if (whole_mismatch)
      fmt::print(stderr,
                 "error: {}: {} pixels differ from the reference rasterizer with the "
                 "triangle routine\n",
                 loop, out.whole_triangle->mismatched_pixels);
    code = std::max(code, out.error ? diag_exit_code(out.error->kind)
                          : out.result.mismatched_pixels || whole_mismatch ? kExitMismatch
                                                                           : kExitOk);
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
  for (const LoopRender& out : outs)
    if (!out.error) code = std::max(code, write_pictures(out, f, in));
  if (f.json) {
    std::vector<std::string> warnings;
    if (!nothing.empty()) warnings.push_back(nothing);
    std::cout << json_text(render_json(outs, report, warnings));
  } else if (table) {
    fmt::print("{}", render_table_text(outs, report));
  } else if (!outs[0].error) {
    fmt::print("{}", render_detail_text(outs[0], report, picture_paths(outs[0].loop, f)));
  }
  return code;
}

}  // namespace p5::cli
