// The predecode cache takes instructions decoded elsewhere (the static code of
// `p5sim analyze`) instead of decoding their bytes a second time.
#include "exec/predecode_cache.h"

#include <gtest/gtest.h>

#include "support/nasm_snippet.h"

namespace p5 {
namespace {

using test::load_snippet;
using test::run_snippet;

// The program's first instruction, decoded from its image and marked by its text.
std::vector<Insn> shared_first(const test::Loaded& l) {
  const Program& p = *l.program;
  std::vector<Insn> code{Decoder().decode(p.origin(), p.image())};
  code[0].text = "shared";
  return code;
}

TEST(PredecodeCache, ExecutesASharedInstructionWhoseBytesMemoryHolds) {
  auto l = load_snippet("start: mov eax, 7\n ret");
  const std::vector<Insn> code = shared_first(l);
  l.executor->share_decoded(code);
  EXPECT_EQ(l.executor->insn_at(l.program->origin())->text, "shared");
  EXPECT_EQ(run_snippet(l).stop, StopReason::Returned);
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Eax), 7u);
}

// Code loaded over the image (--mem), or written before it runs: memory's bytes win.
TEST(PredecodeCache, DecodesBytesThatAreNotTheSharedInstructions) {
  auto l = load_snippet("start: mov eax, 7\n ret");
  std::vector<Insn> code = shared_first(l);
  code[0].bytes[1] ^= 1;
  l.executor->share_decoded(code);
  EXPECT_EQ(l.executor->insn_at(l.program->origin())->text, "mov eax, 7");
}

}  // namespace
}  // namespace p5
