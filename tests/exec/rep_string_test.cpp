// REP string instructions in the executor: one iteration per step, every iteration run
// from the instruction decoded for the first, as the P5's microcode runs them.
#include <gtest/gtest.h>

#include "exec/executor.h"
#include "support/nasm_snippet.h"

namespace p5 {
namespace {

using test::load_snippet;
using test::run_snippet;

// A REP STOSB that writes NOPs over its own two bytes and the six after them. A real P5
// finishes the REP from microcode once it has started; re-decoding the overwritten bytes
// would run a NOP and then a plain STOSB instead (W16 of the December review).
TEST(RepString, RepRunsToCompletionAfterOverwritingItself) {
  auto l = load_snippet("start: cld\n"
                        " mov edi, fill\n"
                        " mov ecx, 8\n"
                        " mov al, 0x90\n"
                        "fill: rep stosb\n"
                        " times 6 nop\n"
                        " ret");
  EXPECT_EQ(run_snippet(l).stop, StopReason::Returned);
  const Addr fill = *l.program->symbol("fill");
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Ecx), 0u);
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Edi), fill + 8);
  for (Addr a = fill; a < fill + 8; ++a) {
    uint64_t byte = 0;
    ASSERT_TRUE(l.executor->memory().read(a, 1, byte));
    EXPECT_EQ(byte, 0x90u);
  }
  // cld, three movs, eight iterations, six NOPs, ret.
  EXPECT_EQ(l.executor->steps(), 4u + 8u + 6u + 1u);
  // The bytes it wrote are what runs the next time: two NOPs where the REP was.
  const Insn* rewritten = l.executor->insn_at(fill);
  ASSERT_NE(rewritten, nullptr);
  EXPECT_EQ(rewritten->op, Op::Nop);
}

// Every step of the REP that overwrote itself is the REP: the pipeline sees one
// instruction iterating, not a new one.
TEST(RepString, EveryIterationIsTheInstructionDecodedFirst) {
  auto l = load_snippet("start: mov edi, fill\n"
                        " mov ecx, 4\n"
                        " mov al, 0x90\n"
                        "fill: rep stosb\n"
                        " times 2 nop\n"
                        " ret");
  for (int i = 0; i < 3; ++i) l.executor->step();
  const Step first = l.executor->step();
  ASSERT_EQ(first.insn->op, Op::Stos);
  Step s = first;
  int iterations = 1;
  while (s.fx.rep_continues) {
    s = l.executor->step();
    EXPECT_EQ(s.insn, first.insn);
    ++iterations;
  }
  EXPECT_EQ(iterations, 4);
}

// With ECX = 0 a REP is one step that touches no memory; the pipeline takes its base
// clocks alone from that (P5-TIMING 11: REP STOS 10+n with n = 0).
TEST(RepString, ZeroCountRepIsOneStepWithoutAccesses) {
  auto l = load_snippet("start: mov edi, 0x10000\n xor ecx, ecx\n rep movsd\n ret");
  l.executor->step();
  l.executor->step();
  const Step s = l.executor->step();
  ASSERT_EQ(s.insn->op, Op::Movs);
  EXPECT_EQ(s.fx.access_count, 0);
  EXPECT_FALSE(s.fx.rep_continues);
  EXPECT_EQ(s.fx.next_eip, s.insn->addr + s.insn->length);
}

// The direction a string step went, which the pipeline's REP MOVS bank rule needs
// (P5-TIMING 4.5), comes with its effects.
TEST(RepString, StringStepsTellTheirDirection) {
  auto l =
      load_snippet("start: std\n mov esi, 0x10010\n mov edi, 0x20010\n mov ecx, 2\n rep movsd\n"
                   " cld\n movsd\n ret");
  for (int i = 0; i < 4; ++i) l.executor->step();
  const Step down = l.executor->step();
  EXPECT_TRUE(down.fx.string_down);
  ASSERT_EQ(down.fx.access_count, 2);
  EXPECT_EQ(down.fx.accesses[0].addr, 0x10010u);
  EXPECT_FALSE(down.fx.accesses[0].write);
  EXPECT_EQ(down.fx.accesses[1].addr, 0x20010u);
  EXPECT_TRUE(down.fx.accesses[1].write);
  EXPECT_EQ(l.executor->step().fx.accesses[0].addr, 0x1000cu);
  l.executor->step();
  EXPECT_FALSE(l.executor->step().fx.string_down);
}

}  // namespace
}  // namespace p5
