#include "support/nasm_snippet.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

namespace p5::test {

Program assemble_snippet(const std::string& text) {
  char path[] = "/tmp/p5sim-test-XXXXXX.asm";
  int fd = mkstemps(path, 4);
  if (fd < 0) throw std::runtime_error("mkstemps failed");
  close(fd);
  { std::ofstream(path) << text << "\n"; }
  auto result = assemble(path);
  std::remove(path);
  if (auto* d = std::get_if<Diag>(&result)) {
    ADD_FAILURE() << "snippet does not assemble: " << d->format();
    throw std::runtime_error("snippet does not assemble");
  }
  return std::get<Program>(std::move(result));
}

Loaded load_snippet(const std::string& text, Memory::Mode mode) {
  Loaded l;
  l.program = std::make_unique<Program>(assemble_snippet(text));
  l.memory = std::make_unique<Memory>(mode);
  l.memory->map(l.program->origin(), static_cast<uint32_t>(l.program->image().size() + 1));
  l.memory->load(l.program->origin(), l.program->image());
  l.memory->map(kInitialEsp - 0x10000, 0x10000);
  l.executor = std::make_unique<Executor>(*l.memory, p54c());
  l.executor->cpu().reg(Gpr::Esp) = kInitialEsp;
  l.executor->enter(l.program->symbol("start").value_or(l.program->origin()));
  return l;
}

Step run_snippet(Loaded& l) { return l.executor->run(); }

}  // namespace p5::test
