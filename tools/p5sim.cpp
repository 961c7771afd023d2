#include "tools/p5sim.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "driver/ablations.h"
#include "driver/analyze_session.h"
#include "driver/run_session.h"
#include "report/analyze_report.h"
#include "report/json_report.h"
#include "tools/check_command.h"
#include "tools/cli_numbers.h"
#include "tools/machine_flags.h"
#include "tools/render_command.h"
#include "workloads/scene.h"
#include "workloads/textures.h"

namespace {

using p5::cli::kExitInput;
using p5::cli::kExitOk;
using p5::cli::whole_number;
constexpr uint64_t kMaxU32 = 0xFFFFFFFF, kMaxU64 = ~uint64_t{0};

// "NAME=VALUE" for --reg and "ADDR=FILE" for --mem.
std::optional<std::pair<std::string, std::string>> split_assignment(const std::string& s) {
  auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == s.size()) return std::nullopt;
  return std::pair{s.substr(0, eq), s.substr(eq + 1)};
}

// --reg and --mem values into RunOptions; the usage error when one is malformed.
std::optional<p5::Diag> parse_run_inputs(p5::RunOptions& options,
                                         const std::vector<std::string>& regs,
                                         const std::vector<std::string>& mems) {
  auto usage = [](std::string message) {
    return p5::Diag{"", 0, std::move(message), {}, p5::DiagKind::Usage};
  };
  for (const auto& r : regs) {
    auto a = split_assignment(r);
    if (!a) return usage(fmt::format("--reg expects NAME=VALUE, got '{}'", r));
    auto value = p5::cli::parse_reg_value(a->second);
    if (auto* e = std::get_if<std::string>(&value))
      return usage(fmt::format("--reg {}: {}", r, *e));
    options.regs.emplace_back(a->first, std::get<uint32_t>(value));
  }
  for (const auto& m : mems) {
    auto a = split_assignment(m);
    if (!a) return usage(fmt::format("--mem expects ADDR=FILE, got '{}'", m));
    auto addr = p5::cli::parse_whole(a->first, 0, 0xFFFFFFFF);
    if (auto* e = std::get_if<std::string>(&addr))
      return usage(fmt::format("--mem {}: the address {}", m, *e));
    options.mem_files.emplace_back(static_cast<uint32_t>(std::get<uint64_t>(addr)), a->second);
  }
  return std::nullopt;
}

// An error before anything ran: the diagnostic on stderr and, with --json, stdout's one
// document holding the `error` object.
int input_error(const p5::Diag& d, bool json) {
  if (json) std::cout << p5::json_text(p5::error_document(d));
  fmt::print(stderr, "{}", d.format());
  return p5::diag_exit_code(d.kind);
}

int run_command(p5::RunOptions options, const std::vector<std::string>& regs,
                const std::vector<std::string>& mems, p5::TraceOptions trace, bool json) {
  if (auto d = parse_run_inputs(options, regs, mems)) return input_error(*d, json);
  auto created = p5::RunSession::create(options);
  if (auto* d = std::get_if<p5::Diag>(&created)) return input_error(*d, json);
  trace.as_json = json;
  auto& session = *std::get<std::unique_ptr<p5::RunSession>>(created);
  const p5::RunOutcome o = p5::run_to_stop(
      session, options.file, trace, [](const std::string& line) { fmt::print("{}\n", line); });
  const p5::CpuState& cpu = session.executor().cpu();
  if (json)
    std::cout << p5::json_text(p5::run_json(cpu, o));
  else
    fmt::print("{}", p5::run_text(cpu, o));
  for (const p5::Diag& w : o.warnings) fmt::print(stderr, "{}", w.format("warning"));
  for (const std::string& n : o.notes) fmt::print(stderr, "note: {}\n", n);
  if (o.error) {
    fmt::print(stderr, "{}", o.error->format());
    return p5::diag_exit_code(o.error->kind);
  }
  return kExitOk;
}

struct AnalyzeFlags {
  bool ticks_only = false, json = false;
  p5::ViewChoice views;
  p5::cli::MachineFlags machine;
};

int analyze_command(p5::AnalyzeOptions options, const std::vector<std::string>& regs,
                    const std::vector<std::string>& mems, const AnalyzeFlags& f) {
  if (auto d = parse_run_inputs(options.run, regs, mems)) return input_error(*d, f.json);
  if (!f.views.needs(p5::ViewNeeds::TimelineRecords)) options.timeline_iterations = 0;
  const p5::AnalyzeRun base = p5::analyze(options);
  if (base.session)
    if (auto w = base.session->session().stack_warning())
      fmt::print(stderr, "{}", w->format("warning"));
  if (base.error) {
    // An aborted run has no figures to show: the error alone, as `run` gives it.
    if (f.json) {
      nlohmann::json doc = p5::error_document(*base.error);
      if (base.session) doc["parameters"] = base.session->parameters();
      std::cout << p5::json_text(doc);
    }
    fmt::print(stderr, "{}", base.error->format());
    return p5::diag_exit_code(base.error->kind);
  }
  const p5::AnalyzeSession& session = *base.session;
  const p5::Analysis& a = session.analysis();
  const bool ablate = f.views.needs(p5::ViewNeeds::AblationRuns);
  const std::vector<p5::Saving> bottlenecks =
      ablate ? p5::run_bottlenecks(options, a) : std::vector<p5::Saving>();
  const p5::ViewInputs in{a, session.code().lines, session.code().files,
                          session.pipeline().memory().counters(), ablate ? &bottlenecks : nullptr};
  if (f.ticks_only)
    fmt::print("{}", p5::ticks_only_text(a));
  else if (f.json)
    std::cout << p5::json_text(
        p5::analyze_json(in, f.views, session.parameters(), options.run.machine));
  else
    fmt::print("{}", p5::analyze_text(in, f.views, options.run.file, session.is_loop()));
  fmt::print(stderr, "{}", p5::analyze_notes(a, session.mem_over_code()));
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
    fmt::print("  {:<10} {}\n", name, p5::workloads::builtin_scene(name)->description);
  fmt::print("textures:\n  {}\nmachine presets:\n  p54c-120  Pentium P54C at 120 MHz with 256 KiB "
             "L2, as in fatmap.txt sections 19-20 (the default)\n",
             fmt::join(p5::workloads::texture_names(), ", "));
  return kExitOk;
}

}  // namespace

int p5::cli::run_command_line(int argc, char** argv) {
  CLI::App app{"p5sim: cycle-approximate Intel Pentium (P54C) pipeline simulator"};
  app.set_version_flag("--version", std::string("p5sim ") + P5SIM_VERSION);
  app.require_subcommand(1);

  p5::RunOptions run;
  std::vector<std::string> regs, mems;
  p5::TraceOptions trace;
  bool json = false;
  auto* run_cmd = app.add_subcommand("run", "execute a program functionally");
  std::vector<std::string> run_files, analyze_files;
  run_cmd
      ->add_option("files", run_files,
                   "source: .asm NASM (32-bit, no org: p5sim loads it at 0x400000), .s GNU as, "
                   ".S preprocessed GNU as, .c C; several are linked into one program")
      ->required();
  p5::cli::add_build_options(*run_cmd, run.build);
  run_cmd->add_option("--entry", run.entry,
                      "label to start at (default: start, else the first byte)");
  run_cmd->add_option("--reg", regs, "initial register value, e.g. --reg eax=0x10 (repeatable)");
  run_cmd->add_option("--mem", mems, "load a file into memory, e.g. --mem 0x10000=tex.bin");
  run_cmd->add_option("--max-steps", run.max_steps, "stop with an error after this many steps")
      ->check(whole_number(1, kMaxU64));
  p5::cli::add_memory_limit(*run_cmd, run.max_memory_mib);
  run_cmd->add_flag("--strict-memory", run.strict_memory,
                    "fault on unmapped memory instead of reading zeros");
  run_cmd->add_flag("--trace", trace.on, "print every executed instruction");
  run_cmd
      ->add_option(
          "--trace-max-lines", trace.max_lines,
          fmt::format("instructions --trace prints, at most (default {})", trace.max_lines))
      ->check(whole_number(1, kMaxU64))
      ->type_name("N");
  run_cmd->add_flag("--json", json, "print the result as JSON");

  p5::AnalyzeOptions analyze;
  std::vector<std::string> a_regs, a_mems;
  AnalyzeFlags a_flags;
  auto* an = app.add_subcommand("analyze", "predict the timing of a loop or block");
  an->add_option("files", analyze_files,
                 "source: .asm NASM, .s GNU as, .S, .c C; several are linked into one program")
      ->required();
  p5::cli::add_build_options(*an, analyze.run.build);
  an->add_option("--entry", analyze.run.entry, "label to start at (default: start)");
  an->add_option("--reg", a_regs, "initial register value, e.g. --reg ebp=320");
  an->add_option("--mem", a_mems, "load a file into memory, e.g. --mem 0x500000=tex.raw");
  an->add_option("--iterations", analyze.iterations, "loop iterations or block repetitions")
      ->check(whole_number(1, kMaxU32));
  an->add_option("--warmup", analyze.warmup,
                 "iterations left out of the steady state (default min(10, N/4))")
      ->check(whole_number(0, kMaxU32));
  an->add_option("--timeline-max-iterations", analyze.timeline_iterations,
                 "iterations shown by --timeline (default 16, at most 1000)")
      ->check(whole_number(0, 1000));
  an->add_option("--timeline-max-cycles", analyze.timeline_cycles,
                 "clocks shown by --timeline (default 100, at most 10000)")
      ->check(whole_number(1, 10000));
  an->add_option("--loop-label", analyze.loop_label,
                 "the backward branch to this label defines an iteration");
  an->add_option("--max-steps", analyze.run.max_steps, "stop with an error after this many steps")
      ->check(whole_number(1, kMaxU64));
  an->add_flag("--strict-memory", analyze.run.strict_memory, "fault on unmapped memory");
  p5::cli::add_memory_limit(*an, analyze.run.max_memory_mib);
  a_flags.machine.add_to(*an);
  for (size_t i = 0; i < p5::analyze_views().size(); ++i) {
    const p5::View& v = p5::analyze_views()[i];
    if (!v.flag.empty())
      an->add_flag_callback(
          std::string(v.flag), [&a_flags, i] { a_flags.views.asked[i] = true; },
          std::string(v.help));
  }
  auto* ticks_only = an->add_flag("--ticks-only", a_flags.ticks_only,
                                  "print only the steady clocks per iteration");
  an->add_flag("--json", a_flags.json, "the report as JSON")->excludes(ticks_only);

  p5::cli::RenderFlags rf;
  auto* rc = p5::cli::add_render_subcommand(app, rf);

  p5::cli::CheckFlags cf;
  auto* ck =
      app.add_subcommand("check", "run the RUN lines of asm files and evaluate their CHECK lines");
  ck->add_option("paths", cf.paths, "asm files, or directories searched for *.asm")->required();
  ck->add_flag("--update", cf.update,
               "rewrite the expected values of failing checks with the results");
  ck->add_flag("--json", cf.json, "the results as one JSON document (messages, checks, runs)");
  ck->add_flag("--strict", cf.strict,
               "a warning (a misspelt RUN or CHECK line) fails the run with exit code 2");
  ck->add_option("--slow", cf.slow, "note each RUN line that takes longer than this many seconds")
      ->check(CLI::PositiveNumber);
  ck->add_option("--timeout", cf.timeout,
                 "stop a RUN line's run after this many seconds (a failure, exit code 3)")
      ->check(CLI::PositiveNumber);

  ck->add_option("--max-checks", cf.max_checks,
                 fmt::format("RUN and CHECK lines a file may hold, at most (default {})",
                             p5::kDefaultMaxCheckLines))
      ->check(whole_number(1, 100'000'000))
      ->type_name("N");

  auto* list = app.add_subcommand("list", "loops, scenes, textures and machine presets");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const bool json = std::any_of(argv + 1, argv + argc,
                                  [](const char* a) { return std::string_view(a) == "--json"; });
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    return input_error(
        {"", 0, e.what(), {"run with --help for more information"}, p5::DiagKind::Usage}, json);
  }
  // The first file names the program; the others are linked with it.
  auto take_files = [](p5::RunOptions& o, const std::vector<std::string>& files) {
    o.file = files.front();
    o.linked_files.assign(files.begin() + 1, files.end());
  };
  if (run_cmd->parsed()) {
    take_files(run, run_files);
    return run_command(run, regs, mems, trace, json);
  }
  if (rc->parsed()) return p5::cli::render_command(rf);
  if (list->parsed()) return list_command();
  if (ck->parsed()) return p5::cli::check_command(cf);
  if (an->parsed()) {
    take_files(analyze.run, analyze_files);
    analyze.run.machine = a_flags.machine.config();
    return analyze_command(analyze, a_regs, a_mems, a_flags);
  }
  return kExitInput;
}
