// The p5sim command line. Exit codes: 0 success, 1 check failed or pixels differ,
// 2 usage or input error, 3 simulation aborted.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <iostream>

#include "driver/run_report.h"
#include "driver/run_session.h"

namespace {

constexpr int kExitOk = 0;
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

int run_command(p5::RunOptions options, const std::vector<std::string>& regs,
                const std::vector<std::string>& mems, bool trace, bool json) {
  for (const auto& r : regs) {
    auto a = split_assignment(r);
    auto value = a ? parse_u32(a->second) : std::nullopt;
    if (!value) {
      fmt::print(stderr, "error: --reg expects NAME=VALUE, got '{}'\n", r);
      return kExitInput;
    }
    options.regs.emplace_back(a->first, *value);
  }
  for (const auto& m : mems) {
    auto a = split_assignment(m);
    auto addr = a ? parse_u32(a->first) : std::nullopt;
    if (!addr) {
      fmt::print(stderr, "error: --mem expects ADDR=FILE, got '{}'\n", m);
      return kExitInput;
    }
    options.mem_files.emplace_back(*addr, a->second);
  }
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
    const bool bad_input =
        last.stop == p5::StopReason::Unsupported || last.stop == p5::StopReason::InvalidOpcode;
    return bad_input ? kExitInput : kExitAborted;
  }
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

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitInput;
  }
  if (run_cmd->parsed()) return run_command(run, regs, mems, trace, json);
  return kExitInput;
}
