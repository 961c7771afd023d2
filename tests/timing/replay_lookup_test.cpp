// What lets a loop's slots replay: a fetch that changes nothing is found free, and the pair
// memo keeps an entry for every pair a loop issues. Loops over many code lines (the FP
// matrix rows take 217 bytes) depend on both to form a steady trace.
#include <gtest/gtest.h>

#include <vector>

#include "support/timing_harness.h"
#include "timing/memory_hierarchy.h"
#include "timing/replay/memory_replay.h"
#include "timing/replay/pair_memo.h"

namespace p5 {
namespace {

using test::code_machine;

constexpr Addr kCode = 0x400000;
constexpr Addr kWay = 4096;  // code lines this far apart share a set (9.2)

// Eight code lines, each alone in its set: after one pass every fetch is free, and a
// second pass leaves the code epoch as it was.
TEST(FreeFetch, EveryLineMostRecentlyUsedInItsSetIsFree) {
  MemoryHierarchy h(code_machine());
  for (Addr line = 0; line < 8; ++line) h.fetch(kCode + 32 * line, 4, 100 * line);
  const uint64_t epoch = MemoryReplay::code_epoch(h);
  for (Addr line = 0; line < 8; ++line) {
    EXPECT_TRUE(MemoryReplay::free_fetch(h, kCode + 32 * line, 4)) << line;
    EXPECT_EQ(h.fetch(kCode + 32 * line, 4, 1000).icache, 0);
  }
  EXPECT_EQ(MemoryReplay::code_epoch(h), epoch);
}

// Two lines of one set: going back to the older one is a hit that changes the LRU order,
// so the epoch changes and the other line is no longer free.
TEST(FreeFetch, AHitThatChangesTheLruOrderChangesTheEpoch) {
  MemoryHierarchy h(code_machine());
  h.fetch(kCode, 4, 0);
  h.fetch(kCode + kWay, 4, 100);
  EXPECT_FALSE(MemoryReplay::free_fetch(h, kCode, 4));
  const uint64_t epoch = MemoryReplay::code_epoch(h);
  EXPECT_EQ(h.fetch(kCode, 4, 200).icache, 0);  // a hit
  EXPECT_NE(MemoryReplay::code_epoch(h), epoch);
  EXPECT_TRUE(MemoryReplay::free_fetch(h, kCode, 4));
  EXPECT_FALSE(MemoryReplay::free_fetch(h, kCode + kWay, 4));
}

// An instruction across two lines is free only when both are.
TEST(FreeFetch, AnInstructionAcrossTwoLinesNeedsBoth) {
  MemoryHierarchy h(code_machine());
  h.fetch(kCode, 4, 0);
  EXPECT_FALSE(MemoryReplay::free_fetch(h, kCode + 30, 4));
  h.fetch(kCode + 30, 4, 100);
  EXPECT_TRUE(MemoryReplay::free_fetch(h, kCode + 30, 4));
}

// A loop of 200 instructions (under 1 KiB of code) ending in a branch: on the second pass
// every pair finds the entry the first pass made, the branch's two candidates included.
TEST(PairMemoTable, EveryPairOfALoopUnder1KiBKeepsItsEntry) {
  const MachineConfig m = test::l1_machine();
  std::vector<Insn> code(201);
  Addr at = kCode;
  for (size_t i = 0; i < code.size(); ++i) {
    code[i].addr = at;
    code[i].length = static_cast<uint8_t>(2 + i % 4);
    at += code[i].length;
  }
  ASSERT_LT(code[200].addr - kCode, 1024u);
  const Insn& branch = code[199];
  PairMemoTable table;
  ExecutedCode executed;
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t i = 0; i + 1 < 200; ++i)
      EXPECT_EQ(table.lookup(code[i], code[i + 1], executed, m).seen, pass == 1) << i;
    EXPECT_EQ(table.lookup(branch, code[0], executed, m).seen, pass == 1);    // taken
    EXPECT_EQ(table.lookup(branch, code[200], executed, m).seen, pass == 1);  // not taken
  }
}

// A third candidate of one U takes the way used less recently.
TEST(PairMemoTable, AThirdCandidateReplacesTheOneNotUsedLast) {
  const MachineConfig m = test::l1_machine();
  std::vector<Insn> code(4);
  for (size_t i = 0; i < code.size(); ++i) code[i].addr = kCode + 16 * static_cast<Addr>(i);
  PairMemoTable table;
  ExecutedCode executed;
  table.lookup(code[0], code[1], executed, m);
  table.lookup(code[0], code[2], executed, m);
  table.lookup(code[0], code[1], executed, m);  // code[2] is now the one not used last
  table.lookup(code[0], code[3], executed, m);
  EXPECT_TRUE(table.lookup(code[0], code[1], executed, m).seen);
  EXPECT_FALSE(table.lookup(code[0], code[2], executed, m).seen);
}

}  // namespace
}  // namespace p5
