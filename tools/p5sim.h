#pragma once

namespace p5::cli {

// The p5sim command line: parses argv, runs the subcommand, prints its output on stdout and
// its diagnostics on stderr. Returns the exit code: 0 success, 1 check failed or pixels
// differ, 2 usage or input error, 3 simulation aborted.
int run_command_line(int argc, char** argv);

}  // namespace p5::cli
