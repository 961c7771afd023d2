#pragma once
// For targets that run the p5sim command line in their own process: its stdout and stderr
// caught in files, and the fuzzer binary standing in for p5sim when `check` runs it again
// for a RUN line.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "tools/p5sim.h"

namespace p5::fuzz {

struct CommandResult {
  int exit_code = 0;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::stringstream text;
  text << std::ifstream(path, std::ios::binary).rdbuf();
  return text.str();
}

inline CommandResult run_p5sim(const std::vector<std::string>& args) {
  std::vector<std::string> storage = {"p5sim"};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);

  const std::string stem = "/tmp/p5sim-fuzz-" + std::to_string(getpid());
  const std::string out_path = stem + ".out", err_path = stem + ".err";
  std::cout.flush();
  std::fflush(nullptr);
  const int saved_out = dup(STDOUT_FILENO), saved_err = dup(STDERR_FILENO);
  const int out_fd = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const int err_fd = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  if (saved_out < 0 || saved_err < 0 || out_fd < 0 || err_fd < 0) std::abort();
  dup2(out_fd, STDOUT_FILENO);
  dup2(err_fd, STDERR_FILENO);
  CommandResult r;
  r.exit_code = p5::cli::run_command_line(static_cast<int>(storage.size()), argv.data());
  std::cout.flush();
  std::fflush(nullptr);
  dup2(saved_out, STDOUT_FILENO);
  dup2(saved_err, STDERR_FILENO);
  for (int fd : {saved_out, saved_err, out_fd, err_fd}) close(fd);
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  std::remove(out_path.c_str());
  std::remove(err_path.c_str());
  return r;
}

// `p5sim check` runs its own executable for each RUN line: started with a subcommand, the
// fuzzer binary is p5sim.
inline void act_as_p5sim_when_asked(int argc, char** argv) {
  if (argc < 2) return;
  const std::string_view first = argv[1];
  for (std::string_view sub : {"run", "analyze", "render", "check", "list"})
    if (first == sub) std::exit(p5::cli::run_command_line(argc, argv));
}

}  // namespace p5::fuzz
