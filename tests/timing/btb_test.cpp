// Branch prediction (P5-TIMING.md section 8): the Btb unit on its own, then branches
// through the pipeline.
#include "timing/btb.h"

#include <gtest/gtest.h>

#include "support/timing_harness.h"

namespace p5 {
namespace {

using test::issue;
using test::Slots;
using test::stall;

constexpr Addr kKey = 0x00400010;
constexpr Addr kTarget = 0x00400100;

// --- The Btb unit ---

// What replay rests on: a set's version changes with its contents, and comes back when
// they do (a loop branch stepping down to state 2 at its exit, back up to 3 on the next
// pass); another set's version stays.
TEST(Btb, SetVersionFollowsTheSetsContents) {
  Btb btb(test::l1_machine());
  const Addr other = kKey + 1;  // the next set
  btb.update(kKey, true, kTarget);
  const uint64_t strong = btb.set_version(kKey), elsewhere = btb.set_version(other);
  btb.update(kKey, false, kTarget);
  EXPECT_NE(btb.set_version(kKey), strong);
  btb.update(kKey, true, kTarget);
  EXPECT_EQ(btb.set_version(kKey), strong);
  btb.update(kKey, true, kTarget + 4);  // state 3 again, another target
  EXPECT_NE(btb.set_version(kKey), strong);
  EXPECT_EQ(btb.set_version(other), elsewhere);
}

// P5-TIMING 8.3, 8.9: an entry is made only when a branch is taken.
TEST(Btb, NotTakenBranchGetsNoEntry) {
  Btb btb(test::l1_machine());
  EXPECT_FALSE(btb.lookup(kKey).hit);
  btb.update(kKey, false, kTarget);
  btb.update(kKey, false, kTarget);
  EXPECT_FALSE(btb.lookup(kKey).hit);
}

// P5-TIMING 8.2, 8.3: a new entry starts in state 3 (strongly taken); each not-taken
// steps down: 2 still predicts taken, 1 predicts not taken, 0 drops the entry.
TEST(Btb, EntryIsAllocatedStronglyTakenAndDroppedAtStateZero) {
  Btb btb(test::l1_machine());
  btb.update(kKey, true, kTarget);
  Btb::Prediction p = btb.lookup(kKey);
  EXPECT_TRUE(p.hit);
  EXPECT_TRUE(p.taken);
  EXPECT_EQ(p.target, kTarget);

  btb.update(kKey, false, kTarget);  // 3 -> 2
  EXPECT_TRUE(btb.lookup(kKey).taken);
  btb.update(kKey, false, kTarget);  // 2 -> 1
  p = btb.lookup(kKey);
  EXPECT_TRUE(p.hit);
  EXPECT_FALSE(p.taken);
  btb.update(kKey, false, kTarget);  // 1 -> 0: no entry
  EXPECT_FALSE(btb.lookup(kKey).hit);
}

// P5-TIMING 8.2: the counter saturates at 3 and climbs back by one per taken branch.
TEST(Btb, CounterSaturatesAndClimbsBackOnePerTakenBranch) {
  Btb btb(test::l1_machine());
  for (int i = 0; i < 5; ++i) btb.update(kKey, true, kTarget);  // stays at 3
  btb.update(kKey, false, kTarget);                             // 2
  btb.update(kKey, false, kTarget);                             // 1
  EXPECT_FALSE(btb.lookup(kKey).taken);
  btb.update(kKey, true, kTarget);  // 2
  EXPECT_TRUE(btb.lookup(kKey).taken);
  btb.update(kKey, false, kTarget);  // 1
  EXPECT_FALSE(btb.lookup(kKey).taken);
}

// P5-TIMING 8.10: the target is the one seen last (how RET and indirect jumps are
// predicted).
TEST(Btb, TargetIsTheLastOneTaken) {
  Btb btb(test::l1_machine());
  btb.update(kKey, true, kTarget);
  btb.update(kKey, true, kTarget + 0x40);
  EXPECT_EQ(btb.lookup(kKey).target, kTarget + 0x40);
}

// P5-TIMING 8.1, 8.5: four ways per set: four keys 64 bytes apart (same set) all stay;
// a fifth replaces exactly one of them.
TEST(Btb, FourWaysPerSet) {
  Btb btb(test::l1_machine());
  for (Addr i = 0; i < 4; ++i) btb.update(kKey + 64 * i, true, kTarget + i);
  for (Addr i = 0; i < 4; ++i) {
    const Btb::Prediction p = btb.lookup(kKey + 64 * i);
    EXPECT_TRUE(p.hit) << i;
    EXPECT_EQ(p.target, kTarget + i);
  }
  btb.update(kKey + 64 * 4, true, kTarget + 4);
  EXPECT_TRUE(btb.lookup(kKey + 64 * 4).hit);
  int kept = 0;
  for (Addr i = 0; i < 4; ++i) kept += btb.lookup(kKey + 64 * i).hit ? 1 : 0;
  EXPECT_EQ(kept, 3);
}

// P5-TIMING 8.5: the set index is bits 0-5 of the key and the tag the rest: keys that
// differ in the low 6 bits do not compete (eight of them all stay), and keys that differ
// only above bit 5 do not alias.
TEST(Btb, SetIndexIsTheLowSixBitsOfTheKey) {
  Btb btb(test::l1_machine());
  for (Addr i = 0; i < 8; ++i) btb.update(kKey + i, true, kTarget + i);
  for (Addr i = 0; i < 8; ++i) EXPECT_EQ(btb.lookup(kKey + i).target, kTarget + i) << i;

  Btb other(test::l1_machine());
  other.update(kKey, true, kTarget);
  EXPECT_FALSE(other.lookup(kKey + 64).hit);
  EXPECT_FALSE(other.lookup(kKey + 0x1000).hit);
}

// P5-TIMING 8.7: an entry that predicted a jump where there was none is weakened.
TEST(Btb, WeakenStepsTheEntryDown) {
  Btb btb(test::l1_machine());
  btb.update(kKey, true, kTarget);
  btb.weaken(kKey);  // 2
  EXPECT_TRUE(btb.lookup(kKey).taken);
  btb.weaken(kKey);  // 1
  EXPECT_FALSE(btb.lookup(kKey).taken);
  btb.weaken(kKey);  // 0
  EXPECT_FALSE(btb.lookup(kKey).hit);
}

// --- Branches through the pipeline ---

// The clocks a record's slot lost to a flush before it started (charged on the slot
// after the mispredicted branch, 8.11).
uint32_t flush_before(const test::IssueTrace& t, const IssueRecord& branch) {
  for (const IssueRecord& r : t.records)
    if (r.seq > branch.seq && r.pipe == Pipe::U) return stall(r, StallReason::Mispredict);
  return 0;
}

std::vector<bool> mispredictions(const std::vector<IssueRecord>& records) {
  std::vector<bool> out;
  for (const IssueRecord& r : records) out.push_back(r.mispredicted);
  return out;
}

// A two-pair loop: [mov/add] [dec/jnz]; the nop after it shows the exit penalty.
constexpr const char* kLoop = R"(
    start: mov ecx, 5
    top:   mov eax, 1
           add ebx, 2
           dec ecx
    back:  jnz top
           nop)";

// P5-TIMING 8.3, 8.5, 8.11: a taken branch without an entry is predicted not taken and
// costs 4 clocks in V. Its first entry is keyed by the first-execution pairing (the slot
// before the branch is [add]), the second by the repeated pairing ([mov/add]); from the
// third iteration on the branch is predicted and costs nothing.
TEST(BtbPrediction, NewTakenBranchMispredictsUntilItsEntryIsInPlace) {
  const auto t = issue(kLoop, test::l1_machine(), 1);
  const auto jnz = t.at("back");
  ASSERT_EQ(jnz.size(), 5u);
  EXPECT_EQ(mispredictions(jnz), (std::vector<bool>{true, true, false, false, true}));
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(jnz[i].pipe, Pipe::V);
    EXPECT_EQ(flush_before(t, jnz[i]), 4u) << i;
  }
  // Iterations 3 and 4: [mov/add] [dec/jnz] back to back.
  EXPECT_EQ(jnz[2].start + 2, jnz[3].start);
  EXPECT_EQ(flush_before(t, jnz[2]), 0u);
}

// P5-TIMING 8.2, 8.11: the loop exit is not taken while the entry says taken: a
// misprediction, 4 clocks for a Jcc in V.
TEST(BtbPrediction, LoopExitMispredicts) {
  const auto t = issue(kLoop, test::l1_machine(), 1);
  const auto jnz = t.at("back");
  const auto exit = t.at("back").back();
  EXPECT_TRUE(exit.mispredicted);
  EXPECT_EQ(exit.pipe, Pipe::V);
  const IssueRecord nop = t.records.back();
  EXPECT_EQ(nop.start, exit.start + 1 + 4);
  EXPECT_EQ(stall(nop, StallReason::Mispredict), 4u);
  EXPECT_FALSE(jnz[3].mispredicted);  // the iteration before: predicted taken, right
}

// P5-TIMING 8.11: a Jcc mispredicted in U costs 3 clocks, one less than in V. The loop
// branch is in V after the 1-byte DEC on the first iteration (3.13) and alone in U
// ([mov/dec] [jnz]) after that; both pairings key it by the slot of `mov eax` (8.5).
TEST(BtbPrediction, JccMispredictedInUCostsThree) {
  const auto t = issue(R"(
    start: mov ecx, 4
    top:   mov eax, 1
           dec ecx
    back:  jnz top
           nop)",
                       test::l1_machine(), 1);
  const auto jnz = t.at("back");
  ASSERT_EQ(jnz.size(), 4u);
  // 1st: no entry yet, in V. 2nd, 3rd: predicted. 4th: the exit, in U.
  EXPECT_EQ(mispredictions(jnz), (std::vector<bool>{true, false, false, true}));
  EXPECT_EQ(jnz[0].pipe, Pipe::V);
  EXPECT_EQ(flush_before(t, jnz[0]), 4u);
  EXPECT_EQ(jnz[1].pipe, Pipe::U);
  EXPECT_EQ(jnz[1].verdict.rule, PairRule::BranchInU);
  EXPECT_EQ(jnz[3].pipe, Pipe::U);
  EXPECT_EQ(flush_before(t, jnz[3]), 3u);
}

// P5-TIMING 8.11, 15.1: a mispredicted JMP costs 3 clocks, also in V; once its entry is
// in place it costs nothing.
TEST(BtbPrediction, JmpMispredictedCostsThreeInEitherPipe) {
  const auto t = issue(R"(
    start: mov eax, 1
           nop
           jmp over
           mov ebx, 2
    over:  mov ecx, 3)",
                       test::l1_machine(), 2);
  // First run: [mov] [nop/jmp]: the jump in V, no entry.
  EXPECT_EQ(t.slots(0), (Slots{"0 U first_execution", "1 U paired", "1 V", "5 U no_next"}));
  EXPECT_EQ(stall(t.run(0)[3], StallReason::Mispredict), 3u);
  // Second run: [mov/nop] [jmp]: the jump alone in U, keyed by the same slot, predicted.
  EXPECT_EQ(t.slots(1), (Slots{"0 U paired", "0 V", "1 U branch_in_u", "2 U no_next"}));
}

// P5-TIMING 8.9: a branch that always falls through never gets an entry (so it is never
// predicted taken) and costs nothing; the loop branch next to it is unaffected.
TEST(BtbPrediction, NeverTakenBranchCostsNothing) {
  const auto t = issue(R"(
    start: mov ecx, 6
    top:   cmp ecx, 100
    never: je out
           mov eax, 1
           mov ebx, 2
           dec ecx
    loop:  jnz top
    out:   nop)",
                       test::l1_machine(), 1);
  const auto je = t.at("never");
  ASSERT_EQ(je.size(), 6u);
  for (const IssueRecord& r : je) {
    EXPECT_FALSE(r.mispredicted) << r.seq;
    EXPECT_EQ(flush_before(t, r), 0u) << r.seq;
  }
  // The taken loop branch of the same loop does mispredict (while it is new, and at exit).
  EXPECT_TRUE(t.at("loop").front().mispredicted);
  EXPECT_TRUE(t.at("loop").back().mispredicted);
}

// P5-TIMING 8.9: a jump to the immediately following address never gets an entry, so it
// is mispredicted every time (3 clocks, 8.11); a jump over one instruction is predicted
// once its entry is in place (third run: 8.5).
TEST(BtbPrediction, JumpToTheNextAddressIsAlwaysMispredicted) {
  const auto next = issue(R"(
    start: mov eax, 1
           mov ebx, 2
    jump:  jmp over
    over:  mov ecx, 3
           mov edx, 4)",
                          test::l1_machine(), 4);
  const auto jumps = next.at("jump");
  ASSERT_EQ(jumps.size(), 4u);
  for (const IssueRecord& r : jumps) EXPECT_EQ(flush_before(next, r), 3u) << r.iteration;

  const auto over_one = issue(R"(
    start: mov eax, 1
           mov ebx, 2
    jump:  jmp over
           nop
    over:  mov ecx, 3
           mov edx, 4)",
                              test::l1_machine(), 4);
  const auto j = over_one.at("jump");
  ASSERT_EQ(j.size(), 4u);
  EXPECT_EQ(flush_before(over_one, j[2]), 0u);
  EXPECT_EQ(flush_before(over_one, j[3]), 0u);
}

// A loop whose inner branch `test al,al / jnz` follows a pattern read from memory (1 =
// taken). The slots before the inner branch and before the loop branch are the same on
// both paths, so each branch keeps one BTB key from the second iteration on.
std::string pattern_loop(const std::string& pattern_bytes, int iterations) {
  return R"(
    start: mov esi, pattern
           mov ecx, )" +
         std::to_string(iterations) + R"(
    top:   mov al, [esi]
           inc esi
           test al, al
    inner: jnz taken
           nop
           nop
    taken: mov ebx, 2
           mov edx, 3
           dec ecx
           jnz top
           hlt
    pattern: db )" +
         pattern_bytes;
}

// P5-TIMING 8.2, 8.3: a 2-bit counter, not the last outcome (15.9): after one not-taken
// (state 3 -> 2) the branch is still predicted taken. Pattern T T NT T T NT T: the first
// two are the new-branch misses (8.5), then only the not-taken ones miss.
TEST(BtbPrediction, TwoBitCounterPredictsTakenAfterOneNotTaken) {
  const auto t = issue(pattern_loop("1,1,0,1,1,0,1", 7), test::l1_machine(), 1);
  const auto inner = t.at("inner");
  ASSERT_EQ(inner.size(), 7u);
  EXPECT_EQ(mispredictions(inner),
            (std::vector<bool>{true, true, true, false, false, true, false}));
}

// P5-TIMING 8.2, 8.3: after two not-taken in a row (3 -> 2 -> 1) the next taken branch is
// mispredicted (state 1 predicts not taken), and the one after it (state 2) is not.
TEST(BtbPrediction, TwoNotTakenInARowMispredictTheNextTaken) {
  const auto t = issue(pattern_loop("1,1,0,0,1,1,1", 7), test::l1_machine(), 1);
  const auto inner = t.at("inner");
  ASSERT_EQ(inner.size(), 7u);
  EXPECT_EQ(mispredictions(inner), (std::vector<bool>{true, true, true, true, true, false, false}));
}

// P5-TIMING 8.10: RET is predicted to go where it went last time: from a single call site
// it is predicted once its entry is in place; called alternately from two sites it
// mispredicts every time (3 clocks, 8.11). f's pair is the slot before the RET, shared by
// both callers.
TEST(BtbPrediction, RetIsPredictedToItsLastTarget) {
  const auto one_site = issue(R"(
    start: mov ecx, 6
    top:   call f
           mov esi, 1
           mov edi, 2
           dec ecx
           jnz top
           hlt
    f:     mov eax, 1
           mov ebx, 2
    fret:  ret)",
                              test::l1_machine(), 1);
  const auto rets = one_site.at("fret");
  ASSERT_EQ(rets.size(), 6u);
  for (size_t i = 2; i < rets.size(); ++i) EXPECT_FALSE(rets[i].mispredicted) << i;

  const auto two_sites = issue(R"(
    start: mov ecx, 6
    top:   call f
           mov esi, 1
           mov edi, 2
           call f
           mov esi, 3
           mov edi, 4
           dec ecx
           jnz top
           hlt
    f:     mov eax, 1
           mov ebx, 2
    fret:  ret)",
                               test::l1_machine(), 1);
  const auto alternating = two_sites.at("fret");
  ASSERT_EQ(alternating.size(), 12u);
  for (size_t i = 2; i < alternating.size(); ++i) {
    EXPECT_TRUE(alternating[i].mispredicted) << i;
    EXPECT_EQ(flush_before(two_sites, alternating[i]), 3u) << i;
  }
}

// P5-TIMING 8.6: while a misprediction flushes the pipeline the next pair's branch is
// predicted not taken whatever its entry, so a loop whose branch pair jumps to itself
// mispredicts every taken iteration (and its exit, predicted not taken, is right).
TEST(BtbPrediction, LoopThatJumpsToItselfMispredictsEveryIteration) {
  const auto t = issue(R"(
    start: mov ecx, 5
    top:   dec ecx
    back:  jnz top
           nop)",
                       test::l1_machine(), 1);
  const auto jnz = t.at("back");
  ASSERT_EQ(jnz.size(), 5u);
  EXPECT_EQ(mispredictions(jnz), (std::vector<bool>{true, true, true, true, false}));
}

// --perfect-btb: every branch predicted right, no flush anywhere.
TEST(BtbPrediction, PerfectBtbRemovesAllPenalties) {
  MachineConfig m = test::l1_machine();
  m.perfect_btb = true;
  const std::string code = R"(
    start: mov ecx, 6
    top:   call f
           mov esi, 1
           mov edi, 2
           call f
           mov esi, 3
           jmp next
    next:  dec ecx
           jnz top
           nop
           hlt
    f:     mov eax, 1
           mov ebx, 2
           ret)";
  const auto t = issue(code, m, 1);
  ASSERT_GT(t.records.size(), 60u);
  for (const IssueRecord& r : t.records) {
    EXPECT_FALSE(r.mispredicted) << r.seq;
    EXPECT_EQ(stall(r, StallReason::Mispredict), 0u) << r.seq;
    EXPECT_EQ(stall(r, StallReason::Misapplied), 0u) << r.seq;
  }
  // The same code with the real BTB loses clocks to mispredictions.
  const auto real = issue(code, test::l1_machine(), 1);
  uint32_t flushed = 0;
  for (const IssueRecord& r : real.records) flushed += stall(r, StallReason::Mispredict);
  EXPECT_GT(flushed, 0u);
  EXPECT_GT(real.pipeline->now(), t.pipeline->now());
}

}  // namespace
}  // namespace p5
