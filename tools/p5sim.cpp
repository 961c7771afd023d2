// The p5sim command line. Exit codes: 0 success, 1 check failed or pixels differ,
// 2 usage or input error, 3 simulation aborted.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "driver/analyze_session.h"
#include "driver/render_session.h"
#include "driver/run_report.h"
#include "driver/run_session.h"
#include "report/json_report.h"
#include "report/text_views.h"
#include "workloads/png_io.h"
#include "workloads/texel_error.h"
#include "workloads/textures.h"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitMismatch = 1;
constexpr int kExitInput = 2;
constexpr int kExitAborted = 3;

// A 32-bit number in C notation (0x10, 16, 020).
std::optional<uint32_t> parse_u32(const std::string& text) {
  try {
    size_t used = 0;
    unsigned long long v = std::stoull(text, &used, 0);
    if (used != text.size() || v > 0xFFFFFFFFull) return std::nullopt;
    return static_cast<uint32_t>(v);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// "NAME=VALUE" for --reg and "ADDR=FILE" for --mem.
std::optional<std::pair<std::string, std::string>> split_assignment(const std::string& s) {
  auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == s.size()) return std::nullopt;
  return std::pair{s.substr(0, eq), s.substr(eq + 1)};
}

// --reg and --mem values into RunOptions; false (after printing why) when malformed.
bool parse_run_inputs(p5::RunOptions& options, const std::vector<std::string>& regs,
                      const std::vector<std::string>& mems) {
  for (const auto& r : regs) {
    auto a = split_assignment(r);
    auto value = a ? parse_u32(a->second) : std::nullopt;
    if (!value) {
      fmt::print(stderr, "error: --reg expects NAME=VALUE, got '{}'\n", r);
      return false;
    }
    options.regs.emplace_back(a->first, *value);
  }
  for (const auto& m : mems) {
    auto a = split_assignment(m);
    auto addr = a ? parse_u32(a->first) : std::nullopt;
    if (!addr) {
      fmt::print(stderr, "error: --mem expects ADDR=FILE, got '{}'\n", m);
      return false;
    }
    options.mem_files.emplace_back(*addr, a->second);
  }
  return true;
}

int exit_code_for(p5::StopReason stop) {
  const bool bad_input = stop == p5::StopReason::Unsupported || stop == p5::StopReason::InvalidOpcode;
  return bad_input ? kExitInput : kExitAborted;
}

int run_command(p5::RunOptions options, const std::vector<std::string>& regs,
                const std::vector<std::string>& mems, bool trace, bool json) {
  if (!parse_run_inputs(options, regs, mems)) return kExitInput;
  auto created = p5::RunSession::create(options);
  if (auto* d = std::get_if<p5::Diag>(&created)) {
    fmt::print(stderr, "{}", d->format());
    return kExitInput;
  }
  auto& session = *std::get<std::unique_ptr<p5::RunSession>>(created);
  auto& ex = session.executor();
  p5::Step last = session.run([&](const p5::Step& s) {
    if (trace) fmt::print("{}\n", p5::format_trace_line(session.program(), ex.cpu(), s));
  });
  std::optional<p5::Diag> error;
  if (p5::is_abort(last.stop)) error = session.abort_diag(last);
  if (json) {
    std::cout << p5::run_json(ex.cpu(), ex.steps(), last, error).dump(2) << "\n";
  } else {
    fmt::print("{}", p5::format_run_text(ex.cpu(), ex.steps(), last));
  }
  if (error) {
    fmt::print(stderr, "{}", error->format());
    return exit_code_for(last.stop);
  }
  return kExitOk;
}

struct AnalyzeFlags {
  bool pairs = false, timeline = false, bottlenecks = false, ticks_only = false, json = false;
};

// One analysis run; a Diag (exit code in `code`) when the input or the run failed.
struct AnalyzeRun {
  std::unique_ptr<p5::AnalyzeSession> session;
  std::optional<p5::Diag> error;
  int code = kExitOk;
};
AnalyzeRun analyze_once(const p5::AnalyzeOptions& o) {
  AnalyzeRun r;
  auto created = p5::AnalyzeSession::create(o);
  if (auto* d = std::get_if<p5::Diag>(&created)) {
    r.error = *d;
    r.code = kExitInput;
    return r;
  }
  r.session = std::move(std::get<std::unique_ptr<p5::AnalyzeSession>>(created));
  p5::Step last = r.session->run();
  if (p5::is_abort(last.stop)) {
    r.error = r.session->session().abort_diag(last);
    r.code = exit_code_for(last.stop);
  }
  return r;
}

// --bottlenecks: each effect made free in turn, and what it saves per iteration.
struct Ablation {
  const char* name;
  void (*apply)(p5::MachineConfig&);
};
constexpr Ablation kAblations[] = {
    {"agi", [](p5::MachineConfig& m) { m.agi = false; }},
    {"branch prediction", [](p5::MachineConfig& m) { m.perfect_btb = true; }},
    {"prefix decode", [](p5::MachineConfig& m) { m.prefix_clocks = 0; }},
    {"first-execution pairing", [](p5::MachineConfig& m) { m.first_execution_rule = false; }},
};

nlohmann::json parameters_json(const p5::AnalyzeSession& s) {
  const auto& o = s.options();
  nlohmann::json regs = nlohmann::json::object();
  for (const auto& [name, value] : o.run.regs) regs[name] = value;
  return {{"file", o.run.file},      {"entry", o.run.entry.empty() ? "start" : o.run.entry},
          {"mode", s.is_loop() ? "loop" : "block"}, {"iterations", o.iterations},
          {"warmup", s.warmup()},    {"registers", regs},
          {"max_steps", o.run.max_steps}, {"strict_memory", o.run.strict_memory}};
}

int analyze_command(p5::AnalyzeOptions options, const std::vector<std::string>& regs,
                    const std::vector<std::string>& mems, const AnalyzeFlags& f) {
  if (!parse_run_inputs(options.run, regs, mems)) return kExitInput;
  AnalyzeRun base = analyze_once(options);
  if (!base.session) {
    fmt::print(stderr, "{}", base.error->format());
    return base.code;
  }
  const p5::Analysis& a = base.session->analysis();
  nlohmann::json bottlenecks = nlohmann::json::object();
  if (f.bottlenecks) {
    for (const Ablation& ab : kAblations) {
      p5::AnalyzeOptions o = options;
      ab.apply(o.run.machine);
      AnalyzeRun r = analyze_once(o);
      if (r.session)
        bottlenecks[ab.name] = a.ticks_per_iteration() - r.session->analysis().ticks_per_iteration();
    }
  }
  if (f.ticks_only) {
    fmt::print("{:.2f}\n", a.ticks_per_iteration());
  } else if (f.json) {
    nlohmann::json doc = p5::analysis_json(a, base.session->code().lines,
                                           parameters_json(*base.session), options.run.machine,
                                           true);
    if (f.bottlenecks) doc["bottlenecks"] = bottlenecks;
    if (base.error) doc["error"] = {{"message", base.error->message}, {"line", base.error->line}};
    std::cout << doc.dump(2) << "\n";
  } else {
    fmt::print("{} ({} mode)\n\n{}\n{}", options.run.file, base.session->is_loop() ? "loop" : "block",
               p5::summary_text(a), p5::instruction_info_text(a));
    if (f.pairs) fmt::print("\n{}", p5::pairs_text(a));
    if (f.timeline) fmt::print("\n{}", p5::timeline_text(a));
    if (f.bottlenecks) {
      fmt::print("\nBottlenecks: cycles per iteration saved if the effect were free\n");
      for (const auto& [name, saved] : bottlenecks.items())
        fmt::print("  {:<26} {:>6.2f}\n", name, saved.get<double>());
    }
  }
  if (base.error) {
    fmt::print(stderr, "{}", base.error->format());
    return base.code;
  }
  if (a.iterations_done() < options.iterations)
    fmt::print(stderr, "note: the code stopped after {} of {} iterations\n", a.iterations_done(),
               options.iterations);
  return kExitOk;
}

struct RenderFlags {
  std::string loop, scene = "quad0", texture = "xor", png, heatmap;
  std::vector<double> rotate;
  double distance = 3;
  bool json = false, prestep = false, pursey = false;
};

// A loop is a file, or the name of one in asm/ ("tmap_6tick").
std::string loop_path(const std::string& name) {
  if (std::filesystem::exists(name)) return name;
  return std::string(P5SIM_ASM_DIR) + "/" + name + ".asm";
}

// Blue through red to yellow: where the cycles go.
p5::workloads::Palette heat_palette() {
  p5::workloads::Palette p;
  for (int i = 0; i < 256; ++i) {
    const int r = std::min(255, i * 2), g = std::max(0, i * 2 - 255), b = std::max(0, 160 - i * 2);
    p[static_cast<size_t>(i)] = {uint8_t(r), uint8_t(g), uint8_t(b)};
  }
  return p;
}

nlohmann::json stalls_json(const p5::RenderSession::Result& r) {
  nlohmann::json j = nlohmann::json::object();
  for (int k = 0; k < p5::kStallReasonCount; ++k)
    j[std::string(p5::stall_info(static_cast<p5::StallReason>(k)).key)] = r.stalls_per_pixel[static_cast<size_t>(k)];
  return j;
}

int render_command(const RenderFlags& f) {
  p5::RenderOptions o;
  o.loop_file = loop_path(f.loop);
  if (auto scene = p5::workloads::builtin_scene(f.scene)) {
    o.scene = *scene;
  } else if (std::filesystem::exists(f.scene)) {
    auto mesh = p5::workloads::load_obj(f.scene);
    if (auto* e = std::get_if<std::string>(&mesh)) {
      // "file:12: message" becomes "file:12: error: message".
      const size_t colon = e->find(": ", f.scene.size());
      fmt::print(stderr, "{}: error: {}\n", e->substr(0, colon), e->substr(colon + 2));
      return kExitInput;
    }
    p5::workloads::Placement pl;
    if (f.rotate.size() == 3) pl = {f.rotate[0], f.rotate[1], f.rotate[2], f.distance};
    pl.distance = f.distance;
    o.scene = {f.scene, "OBJ file", p5::workloads::project(std::get<p5::workloads::Mesh>(mesh), pl)};
  } else {
    fmt::print(stderr, "error: no scene '{}' (built in: {})\n", f.scene,
               fmt::join(p5::workloads::scene_names(), ", "));
    return kExitInput;
  }
  p5::workloads::Palette palette = p5::workloads::gray_palette();
  if (auto tex = p5::workloads::builtin_texture(f.texture)) {
    o.texture = *tex;
  } else {
    auto png = p5::workloads::read_texture_png(f.texture);
    if (auto* e = std::get_if<std::string>(&png)) {
      fmt::print(stderr, "error: texture {} (built in: {})\n", *e, fmt::join(p5::workloads::texture_names(), ", "));
      return kExitInput;
    }
    o.texture = std::get<p5::workloads::PalettedTexture>(png).texture;
    palette = std::get<p5::workloads::PalettedTexture>(png).palette;
  }
  o.raster.prestep = f.prestep;
  if (f.pursey) o.raster.formula = p5::workloads::DeltaFormula::Pursey;
  auto created = p5::RenderSession::create(o);
  if (auto* d = std::get_if<p5::Diag>(&created)) {
    fmt::print(stderr, "{}", d->format());
    return kExitInput;
  }
  auto& session = *std::get<std::unique_ptr<p5::RenderSession>>(created);
  auto rendered = session.render();
  if (auto* d = std::get_if<p5::Diag>(&rendered)) {
    fmt::print(stderr, "{}", d->format());
    return kExitAborted;
  }
  const auto& r = std::get<p5::RenderSession::Result>(rendered);
  const auto error = p5::workloads::texel_error(o.scene, o.raster, session.reference_kind());
  if (!f.png.empty()) {
    const std::string e = p5::workloads::write_indexed_png(f.png, 320, 200, session.simulated().pixels, palette);
    if (!e.empty()) { fmt::print(stderr, "error: {}\n", e); return kExitInput; }
  }
  p5::Cycle hottest = 1;
  for (p5::Cycle c : r.cycles_per_pixel) hottest = std::max(hottest, c);
  if (!f.heatmap.empty()) {
    // The frame, then a 12-row legend strip from 0 (left) to the hottest pixel (right).
    std::vector<uint8_t> heat(320 * 212, 0);
    for (size_t i = 0; i < r.cycles_per_pixel.size(); ++i)
      heat[i] = static_cast<uint8_t>(std::min<p5::Cycle>(255, r.cycles_per_pixel[i] * 255 / hottest));
    for (int y = 200; y < 212; ++y)
      for (int x = 0; x < 320; ++x) heat[static_cast<size_t>(y * 320 + x)] = static_cast<uint8_t>(x * 255 / 319);
    const std::string e = p5::workloads::write_indexed_png(f.heatmap, 320, 212, heat, heat_palette());
    if (!e.empty()) { fmt::print(stderr, "error: {}\n", e); return kExitInput; }
  }
  if (f.json) {
    nlohmann::json widths = nlohmann::json::object();
    for (size_t w = 1; w < r.width_histogram.size(); ++w)
      if (r.width_histogram[w]) widths[std::to_string(w)] = r.width_histogram[w];
    nlohmann::json doc = {
        {"schema", p5::kJsonSchemaVersion},
        {"parameters", {{"loop", o.loop_file}, {"scene", o.scene.name}, {"texture", f.texture},
                        {"prestep", f.prestep}, {"formula", f.pursey ? "pursey" : "longest_scanline"}}},
        {"machine", p5::machine_json(o.machine)},
        {"workload", {{"triangles", o.scene.triangles.size()}, {"triangle_cycles", r.triangle_cycles},
                      {"scanlines", r.scanlines},
                      {"pixels", r.pixels}, {"mismatched_pixels", r.mismatched_pixels},
                      {"cycles", r.cycles}, {"ticks_per_pixel", r.ticks_per_pixel},
                      {"loop_ticks_per_pixel", r.loop_ticks_per_pixel},
                      {"overhead_per_scanline", r.overhead_per_scanline},
                      {"texel_error_mean", error.mean}, {"texel_error_max", error.max},
                      {"pair_rate", r.pair_rate}, {"stalls_per_pixel", stalls_json(r)},
                      {"scanline_widths", widths}}}};
    std::cout << doc.dump(2) << "\n";
  } else {
    fmt::print("loop {}, scene {} ({} triangles: {}), texture {}\n", o.loop_file, o.scene.name,
               o.scene.triangles.size(), o.scene.description, f.texture);
    fmt::print("scanlines {}, pixels {}, mismatching pixels {}\n", r.scanlines, r.pixels, r.mismatched_pixels);
    if (r.triangle_cycles)
      fmt::print("per-triangle setup: {} cycles over {} triangles (not in ticks per pixel)\n",
                 r.triangle_cycles, r.triangles);
    fmt::print("ticks per pixel {:.2f} (fitted: {:.2f} per pixel + {:.2f} per scanline)\n",
               r.ticks_per_pixel, r.loop_ticks_per_pixel, r.overhead_per_scanline);
    std::string widths;
    for (size_t w = 1; w < r.width_histogram.size() && w <= 8; ++w)
      widths += fmt::format(" {}:{}", w, r.width_histogram[w]);
    fmt::print("scanline widths (1-8):{}\n", widths);
    fmt::print("texel error against an ideal float mapper: mean {:.3f}, max {:.3f} texels\n",
               error.mean, error.max);
    std::string stalls;
    for (int k = 0; k < p5::kStallReasonCount; ++k)
      if (r.stalls_per_pixel[static_cast<size_t>(k)] >= 0.005)
        stalls += fmt::format(" {} {:.2f}", p5::stall_info(static_cast<p5::StallReason>(k)).key,
                              r.stalls_per_pixel[static_cast<size_t>(k)]);
    fmt::print("pair rate {:.1f}%, stall cycles per pixel:{}\n", 100 * r.pair_rate,
               stalls.empty() ? " none" : stalls);
    if (!f.heatmap.empty())
      fmt::print("heatmap {}: blue = 0 up to yellow = {} cycles per pixel\n", f.heatmap, hottest);
  }
  if (r.mismatched_pixels) {
    fmt::print(stderr, "error: {} pixels differ from the reference rasterizer\n", r.mismatched_pixels);
    return kExitMismatch;
  }
  return kExitOk;
}

// `p5sim list`: what the names given to --loop, --scene, --texture and --cpu can be.
int list_command() {
  fmt::print("loops (asm/; render needs a `span` routine):\n");
  std::vector<std::string> loops;
  for (const auto& e : std::filesystem::directory_iterator(P5SIM_ASM_DIR))
    if (e.path().extension() == ".asm") loops.push_back(e.path().stem().string());
  std::sort(loops.begin(), loops.end());
  for (const auto& l : loops) fmt::print("  {}\n", l);
  fmt::print("scenes:\n");
  for (const auto& name : p5::workloads::scene_names())
    fmt::print("  {:<8} {}\n", name, p5::workloads::builtin_scene(name)->description);
  fmt::print("textures:\n  {}\nmachine presets:\n  p54c     Pentium P54C (the default)\n",
             fmt::join(p5::workloads::texture_names(), ", "));
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"p5sim: cycle-approximate Intel Pentium (P54C) pipeline simulator"};
  app.require_subcommand(1);

  p5::RunOptions run;
  std::vector<std::string> regs, mems;
  bool trace = false, json = false;
  auto* run_cmd = app.add_subcommand("run", "execute a NASM file functionally");
  run_cmd->add_option("file", run.file, "NASM source (32-bit, no org: p5sim loads it at 0x400000)")
      ->required();
  run_cmd->add_option("--entry", run.entry, "label to start at (default: start, else the first byte)");
  run_cmd->add_option("--reg", regs, "initial register value, e.g. --reg eax=0x10 (repeatable)");
  run_cmd->add_option("--mem", mems, "load a file into memory, e.g. --mem 0x10000=tex.bin");
  run_cmd->add_option("--max-steps", run.max_steps, "stop with an error after this many steps");
  run_cmd->add_flag("--strict-memory", run.strict_memory,
                    "fault on unmapped memory instead of reading zeros");
  run_cmd->add_flag("--trace", trace, "print every executed instruction");
  run_cmd->add_flag("--json", json, "print the result as JSON");

  p5::AnalyzeOptions analyze;
  std::vector<std::string> a_regs, a_mems;
  AnalyzeFlags a_flags;
  std::string cpu = "p54c";
  bool perfect_btb = false, no_agi = false, no_pairing = false, perfect_dcache = false;
  auto* an = app.add_subcommand("analyze", "predict the timing of a loop or block");
  an->add_option("file", analyze.run.file, "NASM source")->required();
  an->add_option("--entry", analyze.run.entry, "label to start at (default: start)");
  an->add_option("--reg", a_regs, "initial register value, e.g. --reg ebp=320");
  an->add_option("--mem", a_mems, "load a file into memory, e.g. --mem 0x500000=tex.raw");
  an->add_option("--iterations", analyze.iterations, "loop iterations or block repetitions")
      ->check(CLI::PositiveNumber);
  an->add_option("--warmup", analyze.warmup, "iterations left out of the steady state (default min(10, N/4))");
  an->add_option("--timeline-max-iterations", analyze.timeline_iterations,
                 "iterations shown by --timeline and in --json (default 16)");
  an->add_option("--max-steps", analyze.run.max_steps, "stop with an error after this many steps");
  an->add_option("--cpu", cpu, "machine preset")->check(CLI::IsMember({"p54c"}));
  an->add_flag("--strict-memory", analyze.run.strict_memory, "fault on unmapped memory");
  an->add_flag("--perfect-btb", perfect_btb, "every branch predicted right");
  an->add_flag("--no-agi", no_agi, "address generation interlocks cost nothing");
  an->add_flag("--no-pairing", no_pairing, "never pair (what pairing buys)");
  an->add_flag("--perfect-dcache", perfect_dcache, "every data access hits L1 (the model has no caches yet)");
  an->add_flag("--pairs", a_flags.pairs, "one row per issue clock of a steady iteration");
  an->add_flag("--timeline", a_flags.timeline, "cycle grid of the first iterations");
  an->add_flag("--bottlenecks", a_flags.bottlenecks, "rerun with each effect free");
  an->add_flag("--ticks-only", a_flags.ticks_only, "print only the steady ticks per iteration");
  an->add_flag("--json", a_flags.json, "the report as JSON");

  RenderFlags rf;
  auto* rc = app.add_subcommand("render", "draw a scene with a loop; compare with the reference");
  rc->add_option("--loop", rf.loop, "asm file with a `span` routine, or a name in asm/")->required();
  rc->add_option("--scene", rf.scene, "built-in scene or an OBJ file (default quad0)");
  rc->add_option("--rotate", rf.rotate, "OBJ rotation X,Y,Z in degrees")->delimiter(',')->expected(3);
  rc->add_option("--distance", rf.distance, "OBJ distance from the camera (default 3)");
  rc->add_option("--texture", rf.texture, "checker, xor, noise, or a 256x256 8-bit PNG (default xor)");
  rc->add_option("--png", rf.png, "write the simulated frame");
  rc->add_option("--heatmap", rf.heatmap, "write the cycles spent per pixel");
  rc->add_flag("--prestep", rf.prestep, "pre-step u and v (fatmap section 15)");
  rc->add_flag("--pursey", rf.pursey, "Mark Pursey's delta formula (section 8)");
  rc->add_flag("--json", rf.json, "the report as JSON");

  auto* list = app.add_subcommand("list", "loops, scenes, textures and machine presets");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitInput;
  }
  if (run_cmd->parsed()) return run_command(run, regs, mems, trace, json);
  if (rc->parsed()) return render_command(rf);
  if (list->parsed()) return list_command();
  if (an->parsed()) {
    analyze.run.machine.perfect_btb = perfect_btb;
    analyze.run.machine.agi = !no_agi;
    analyze.run.machine.pairing = !no_pairing;
    analyze.run.machine.perfect_dcache = perfect_dcache;
    return analyze_command(analyze, a_regs, a_mems, a_flags);
  }
  return kExitInput;
}
