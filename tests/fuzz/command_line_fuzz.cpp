// Arbitrary command lines (the input's NUL-separated words) through p5sim in the process,
// run in a folder of small inputs of every kind: no crash, no undefined behaviour, an exit
// code of 0 to 3, and every failure says why (`check` prints its messages on stdout).
// Paths stay in the folder: a word with ".." or an absolute path would have p5sim read
// (or `check` run) whatever the host holds there, which tests the host, not p5sim.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "command_line.h"

namespace {

namespace fs = std::filesystem;

// The folder's files, rewritten before every command (`check --update` or `--png` may
// change them).
std::map<std::string, std::string>& inputs() {
  static std::map<std::string, std::string> files;
  return files;
}

void restore_inputs() {
  for (const auto& [name, text] : inputs()) std::ofstream(name, std::ios::binary) << text;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  p5::fuzz::act_as_p5sim_when_asked(*argc, *argv);
  const fs::path root = P5SIM_SOURCE_DIR;
  for (const auto& [name, from] :
       std::map<std::string, fs::path>{{"l.asm", root / "tests/cli/inputs/nested.asm"},
                                       {"q.obj", root / "tests/cli/inputs/quad.obj"},
                                       {"g.png", root / "tests/cli/inputs/gray256.png"},
                                       {"s.asm", root / "tests/cli/inputs/span_nop.asm"}})
    inputs()[name] = p5::fuzz::slurp(from.string());
  inputs()["c.asm"] = "; RUN: analyze --perfect-dcache\n"
                      "; CHECK: summary.ticks_per_iteration == 2 +- 0\n"
                      "; RUN: run --json\n"
                      "; CHECK: registers.ecx == 0\n"
                      "start: mov ecx, 10\n.l: dec ecx\n jnz .l\n ret\n";
  const fs::path folder =
      fs::temp_directory_path() / ("p5sim-fuzz-cli-" + std::to_string(getpid()));
  fs::create_directories(folder);
  fs::current_path(folder);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> args;
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  while (!rest.empty() && args.size() < 32) {
    const size_t nul = rest.find('\0');
    args.emplace_back(rest.substr(0, nul));
    rest = nul == std::string_view::npos ? std::string_view() : rest.substr(nul + 1);
  }
  for (const std::string& a : args)
    if (a.find("..") != std::string::npos || a.starts_with('/') ||
        a.find("=/") != std::string::npos)
      return 0;
  restore_inputs();
  const p5::fuzz::CommandResult r = p5::fuzz::run_p5sim(args);
  const bool said_why = (r.out + r.err).find("error") != std::string::npos;
  if (r.exit_code < 0 || r.exit_code > 3 || (r.exit_code != 0 && !said_why)) {
    std::fprintf(stderr, "exit %d\nstdout:\n%s\nstderr:\n%s\n", r.exit_code, r.out.c_str(),
                 r.err.c_str());
    std::abort();
  }
  return 0;
}
