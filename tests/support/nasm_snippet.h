#pragma once
#include <memory>
#include <string>

#include "decode/program.h"
#include "exec/executor.h"

namespace p5::test {

// Assembles inline NASM (as p5sim assembles a file: bits 32, org at the load address).
// Fails the current test with NASM's message when the text does not assemble.
Program assemble_snippet(const std::string& text);

// A program loaded into sandbox memory with an executor entered at its first byte (or
// at `start` when defined), ESP at the usual initial value.
struct Loaded {
  std::unique_ptr<Memory> memory;
  std::unique_ptr<Program> program;
  std::unique_ptr<Executor> executor;
};
Loaded load_snippet(const std::string& text, Memory::Mode mode = Memory::Mode::Sandbox);

// Runs a snippet until it returns or stops; returns the last step.
Step run_snippet(Loaded& l);

}  // namespace p5::test
