// Clocks of pairs and the pipeline's accounting (P5-TIMING.md sections 4.1, 4.2, 16).
// Rows are "<cycle> <pipe> <rule>" (see timing_harness.h); the tests look at the second
// run (index 1) of the code.
#include "timing/pipeline.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "support/timing_harness.h"

namespace p5 {
namespace {

using test::issue;
using test::Slots;
using test::stall;

constexpr int kTwice = 2;
constexpr int kRepeat = 1;

// --- Imperfect pairing (4.1, 4.2) ---

struct PairCost {
  const char* u;
  const char* v;
  unsigned clocks;
};

void PrintTo(const PairCost& c, std::ostream* os) { *os << c.u << " / " << c.v; }

class PipelinePairCost : public testing::TestWithParam<PairCost> {};

// P5-TIMING 4.2 (Agner Table 4.1): a pair occupies both pipes for its cost by the cycle
// classes of its members (register-only or MOV 1, read/modify 2, read/modify/write 3);
// the next slot starts after it.
TEST_P(PipelinePairCost, PairTakesTheClocksOfTheCostTable) {
  const PairCost& c = GetParam();
  const auto t = issue(fmt::format("start: {}\n {}\n nop", c.u, c.v), test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U paired", "0 V", fmt::format("{} U no_next", c.clocks)}));
  EXPECT_EQ(r[0].ex_clocks, c.clocks);
  EXPECT_EQ(r[1].ex_clocks, c.clocks);
}

constexpr const char* kUReg = "mov ecx, edx";
constexpr const char* kURm = "add eax, [0x1000]";
constexpr const char* kURmw = "add [0x1000], ebx";
constexpr const char* kVReg = "mov esi, edi";
// V's operand in another bank than U's (bits 2-4 differ): no bank conflict (4.4).
constexpr const char* kVRm = "add ebp, [0x2004]";
constexpr const char* kVRmw = "add [0x2004], edx";

INSTANTIATE_TEST_SUITE_P(Table, PipelinePairCost,
                         testing::Values(PairCost{kUReg, kVReg, 1}, PairCost{kUReg, kVRm, 2},
                                         PairCost{kUReg, kVRmw, 3}, PairCost{kURm, kVReg, 2},
                                         PairCost{kURm, kVRm, 2}, PairCost{kURm, kVRmw, 3},
                                         PairCost{kURmw, kVReg, 3}, PairCost{kURmw, kVRm, 4},
                                         PairCost{kURmw, kVRmw, 5}));

// P5-TIMING 4.2: the clocks a pair waits for its slower member beyond that member's own
// clocks are imperfect-pairing stalls: two read/modify/write instructions take 5, two
// more than either alone.
TEST(PipelineTiming, TwoReadModifyWritePairsWaitTwoClocksForTheSequencing) {
  const auto t = issue("start: add [0x1000], ebx\n add [0x2004], edx", test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].ex_clocks, 5);
  EXPECT_EQ(stall(r[0], StallReason::MultiCycle), 2u);
  EXPECT_EQ(stall(r[0], StallReason::ImperfectPair), 2u);

  const auto balanced =
      issue("start: add eax, [0x1000]\n add ebp, [0x2004]", test::l1_machine(), kTwice);
  EXPECT_EQ(stall(balanced.run(kRepeat)[0], StallReason::ImperfectPair), 0u);
}

// The clocks of each instruction alone: tests/timing/instruction_clocks_test.cpp.
// REP string instructions: tests/timing/rep_string_test.cpp.

// --- Accounting invariants (16; DESIGN.md: every lost cycle has a named reason) ---

// A loop with AGI, RAW, prefix, multi-cycle, imperfect-pair and misprediction stalls.
constexpr const char* kEverything = R"(
    start: mov ecx, 4
    top:   mov esi, [0x1000]
           mov ebx, [esi]
           add eax, [0x1004]
           add [0x1008], ebx
           mov ax, 1
           mul ecx
           shl edx, cl
           add [0x100c], eax
           add [0x1010], edx
           dec ecx
           jnz top
           nop)";

// Total clocks = issue slots + the sum of all stall cycles, with memory in L1 and with the
// p54c-120 memory system (whose misses add stalls of their own).
TEST(PipelineTiming, TotalCyclesAreSlotsPlusStalls) {
  for (const MachineConfig& m : {test::l1_machine(), p54c()}) {
    const auto t = issue(kEverything, m, kTwice);
    uint64_t slots = 0;
    for (const IssueRecord& r : t.records) slots += r.pipe == Pipe::U ? 1 : 0;
    EXPECT_EQ(slots, t.pipeline->slots());
    EXPECT_GT(t.stall_cycles(), 0u);
    EXPECT_EQ(t.pipeline->now(), t.pipeline->slots() + t.stall_cycles());
  }
}

// Each slot starts where the previous one ended plus its own front-end stalls (flush,
// AGI, prefix, code fetch) and lasts 1 clock plus its multi-cycle, imperfect-pair and data
// memory stalls; a V record shares its U partner's cycle. With all memory in L1 and with
// the p54c-120 memory system.
class PipelineSlots : public testing::TestWithParam<bool> {};
TEST_P(PipelineSlots, EachSlotStartsWhenThePreviousEndsPlusItsStalls) {
  const auto t = issue(kEverything, GetParam() ? p54c() : test::l1_machine(), kTwice);
  Cycle end = 0;
  const IssueRecord* u = nullptr;
  for (const IssueRecord& r : t.records) {
    if (r.pipe == Pipe::V) {
      ASSERT_NE(u, nullptr);
      EXPECT_EQ(r.partner, static_cast<int64_t>(u->seq));
      EXPECT_EQ(r.start, u->start);
      EXPECT_EQ(r.ex_clocks, u->ex_clocks);
      continue;
    }
    const uint32_t front = stall(r, StallReason::Mispredict) + stall(r, StallReason::Misapplied) +
                           stall(r, StallReason::Agi) + stall(r, StallReason::Prefix) +
                           stall(r, StallReason::Icache) + stall(r, StallReason::Smc);
    const uint32_t body = stall(r, StallReason::MultiCycle) + stall(r, StallReason::ImperfectPair) +
                          stall(r, StallReason::Dcache) + stall(r, StallReason::WriteBuffer) +
                          stall(r, StallReason::Bank) + stall(r, StallReason::Misaligned);
    EXPECT_EQ(r.start, end + front) << r.insn->text;
    EXPECT_EQ(r.ex_clocks, 1 + body) << r.insn->text;
    end = r.start + r.ex_clocks;
    u = &r;
  }
  EXPECT_EQ(end, t.pipeline->now());
}
INSTANTIATE_TEST_SUITE_P(Memory, PipelineSlots, testing::Values(false, true),
                         [](const auto& p) { return p.param ? "p54c_120" : "all_in_l1"; });

// RDTSC reads the pipeline's clock when the executor's clock is bound to Pipeline::now():
// the clocks of the slots issued before it executes (mov 1 + imul 9, 11), not the step
// count.
TEST(PipelineTiming, RdtscReadsThePipelineClock) {
  auto l = test::load_snippet("start: mov ecx, 3\n imul ecx\n nop\n rdtsc\n hlt");
  Pipeline pipeline(test::l1_machine());
  l.executor->set_time_stamp_counter(TimeStampCounter(&pipeline.now()));
  bool seen = false;
  for (;;) {
    const Step s = l.executor->step();
    if (s.stop != StopReason::None) break;
    if (s.insn->op == Op::Rdtsc) {
      seen = true;
      EXPECT_EQ(l.executor->cpu().reg(Gpr::Eax), pipeline.now());
      EXPECT_EQ(l.executor->cpu().reg(Gpr::Edx), 0u);
    }
    pipeline.feed(s, 0);
  }
  ASSERT_TRUE(seen);
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Eax), 10u);
}

}  // namespace
}  // namespace p5
