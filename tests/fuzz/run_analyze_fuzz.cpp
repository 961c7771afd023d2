// Arbitrary code bytes through `p5sim run` and `p5sim analyze` end to end (NASM, loader,
// executor, timing model, views), in the process: the exit code is 0, 2 or 3; with --json
// stdout is one valid JSON document, holding `error` exactly when the exit code is not 0;
// an analysis that stopped prints no report, only its diagnostic.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "command_line.h"
#include "fuzz_input_file.h"

namespace {

[[noreturn]] void broken(const char* invariant, const p5::fuzz::CommandResult& r) {
  std::fprintf(stderr, "invariant broken: %s (exit %d)\nstdout:\n%s\nstderr:\n%s\n", invariant,
               r.exit_code, r.out.c_str(), r.err.c_str());
  std::abort();
}

// The bytes as a NASM source of `db` lines.
std::string source_of(const uint8_t* code, size_t size) {
  std::string text = "start:\n";
  for (size_t i = 0; i < size; ++i)
    text += fmt::format("{}0x{:02x}{}", i % 16 ? "," : "db ", code[i], i % 16 == 15 ? "\n" : "");
  return text + "\n";
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  p5::fuzz::act_as_p5sim_when_asked(*argc, *argv);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  // The first byte picks the command and its flags; the rest is the code.
  const uint8_t pick = data[0];
  const bool analyze = pick & 1, json = pick & 2;
  const std::string source = source_of(data + 1, size - 1);
  const std::string path =
      p5::fuzz::input_file(reinterpret_cast<const uint8_t*>(source.data()), source.size(), ".asm");
  std::vector<std::string> args = {analyze ? "analyze" : "run", path, "--max-steps", "20000"};
  if (json) args.push_back("--json");
  if (pick & 4) args.push_back("--strict-memory");
  if (analyze) {
    args.insert(args.end(), {"--iterations", "8"});
    if (pick & 8) args.push_back("--perfect-dcache");
    if (pick & 16) args.push_back(json ? "--memory" : "--pairs");
    if (pick & 32) args.push_back("--timeline");
    if ((pick & 0xC0) == 0xC0) args.push_back("--bottlenecks");
  } else if (pick & 8) {
    args.push_back("--trace");
  }
  const p5::fuzz::CommandResult r = p5::fuzz::run_p5sim(args);
  std::remove(path.c_str());

  if (r.exit_code != 0 && r.exit_code != 2 && r.exit_code != 3) broken("exit code in {0, 2, 3}", r);
  if (r.exit_code != 0 && r.err.find("error: ") == std::string::npos)
    broken("a failure says why on stderr", r);
  if (json) {
    nlohmann::json doc;
    try {
      doc = nlohmann::json::parse(r.out);  // throws on anything but exactly one document
    } catch (const nlohmann::json::exception&) {
      broken("one valid JSON document on stdout", r);
    }
    if (doc.contains("error") != (r.exit_code != 0)) broken("`error` exactly on failure", r);
    if (r.exit_code != 0 && doc.contains("summary")) broken("no report on error", r);
  } else if (analyze && r.exit_code != 0 && !r.out.empty()) {
    broken("no report on error", r);
  }
  return 0;
}
