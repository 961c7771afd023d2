// Address generation interlock (P5-TIMING.md section 6). All tests look at the second run
// of the code, where pairing is not limited by the first-execution rule (3.13). Rows are
// "<cycle> <pipe> <rule>" (see timing_harness.h).
#include <gtest/gtest.h>

#include "support/timing_harness.h"

namespace p5 {
namespace {

using test::issue;
using test::Slots;
using test::stall;

constexpr int kTwice = 2;
constexpr int kRepeat = 1;
constexpr uint8_t kEbx = 3;
constexpr uint8_t kEsp = 4;

// P5-TIMING 6.1: an address register written by the pair in the previous clock delays
// the next pair by one clock; the stall names the register.
TEST(Agi, AddressRegisterWrittenInThePreviousClockStalls) {
  const auto t = issue(R"(
    start: mov ebx, 0x100
           mov ecx, 1
           mov eax, [ebx]
           mov edx, 2)",
                       test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U paired", "0 V", "2 U paired", "2 V"}));
  EXPECT_EQ(stall(r[2], StallReason::Agi), 1u);
  ASSERT_EQ(r[2].stall_count, 1);
  EXPECT_EQ(r[2].stalls[0].gpr, kEbx);
}

// P5-TIMING 6.2: a register written two clocks earlier causes no AGI.
TEST(Agi, RegisterWrittenTwoClocksEarlierDoesNotStall) {
  const auto t = issue(R"(
    start: mov ebx, 0x100
           mov ecx, 1
           mov esi, 2
           mov edi, 3
           mov eax, [ebx]
           mov edx, 2)",
                       test::l1_machine(), kTwice);
  EXPECT_EQ(t.slots(kRepeat),
            (Slots{"0 U paired", "0 V", "1 U paired", "1 V", "2 U paired", "2 V"}));
}

// P5-TIMING 6.2, 4.6: the consumer in the V slot of the next pair stalls the whole pair
// (it is three instructions after the producer).
TEST(Agi, ConsumerInTheVSlotStallsTheWholePair) {
  const auto t = issue(R"(
    start: mov ebx, 0x100
           mov ecx, 1
           mov esi, 2
           mov eax, [ebx])",
                       test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U paired", "0 V", "2 U paired", "2 V"}));
  EXPECT_EQ(stall(r[2], StallReason::Agi), 1u);
}

// P5-TIMING 6.3: writing any part of the register counts (BL, then [EBX]), and so does
// a write that leaves the value unchanged (AND EBX,EBX); another register's byte does not.
TEST(Agi, WritingAnyPartOfTheRegisterStalls) {
  const char* kTail = "\n mov ecx, 1\n mov eax, [ebx]\n mov edx, 2";
  for (const char* producer : {"start: mov bl, 1", "start: and ebx, ebx"}) {
    SCOPED_TRACE(producer);
    const auto t = issue(std::string(producer) + kTail, test::l1_machine(), kTwice);
    EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U paired", "0 V", "2 U paired", "2 V"}));
    EXPECT_EQ(t.run(kRepeat)[2].stalls[0].gpr, kEbx);
  }
  const auto other = issue(std::string("start: mov dl, 1") + kTail, test::l1_machine(), kTwice);
  EXPECT_EQ(other.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U paired", "1 V"}));
}

// P5-TIMING 6.4: LEA is subject to AGI on its base and index registers.
TEST(Agi, LeaIsSubjectToAgi) {
  const auto stalled = issue(R"(
    start: inc esi
           mov ecx, 1
           lea eax, [ebx+4*esi]
           mov edx, 2)",
                             test::l1_machine(), kTwice);
  EXPECT_EQ(stalled.slots(kRepeat), (Slots{"0 U paired", "0 V", "2 U paired", "2 V"}));

  const auto other_index = issue(R"(
    start: inc esi
           mov ecx, 1
           lea eax, [ebx+4*edi]
           mov edx, 2)",
                                 test::l1_machine(), kTwice);
  EXPECT_EQ(other_index.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U paired", "1 V"}));
}

// P5-TIMING 6.5: PUSH/POP use ESP implicitly and stall after an ordinary ESP write
// (`sub esp,4 / push`, `add esp,4 / pop`).
TEST(Agi, ExplicitEspWriteStallsAFollowingStackOperation) {
  const auto push = issue(R"(
    start: sub esp, 4
           mov ecx, 1
           push eax
           mov edx, 2)",
                          test::l1_machine(), kTwice);
  const auto r = push.run(kRepeat);
  EXPECT_EQ(push.slots(kRepeat), (Slots{"0 U paired", "0 V", "2 U paired", "2 V"}));
  EXPECT_EQ(r[2].stalls[0].gpr, kEsp);

  const auto pop = issue(R"(
    start: push eax
           mov ecx, 1
           add esp, 4
           mov edx, 2
           pop esi)",
                         test::l1_machine(), kTwice);
  EXPECT_EQ(pop.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U paired", "1 V", "3 U no_next"}));
}

// P5-TIMING 6.5: ESP changes of PUSH/POP are predicted: no AGI for a following stack
// operation or an explicit [ESP] address.
TEST(Agi, PushAndPopEspChangesDoNotStall) {
  const auto t = issue(R"(
    start: push edi
           mov ecx, 1
           push eax
           mov edx, 2
           mov ebx, [esp]
           mov esi, 3
           pop edi
           mov ecx, 4
           mov eax, [esp+8])",
                       test::l1_machine(), kTwice);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U paired", "1 V", "2 U paired", "2 V",
                                     "3 U paired", "3 V", "4 U no_next"}));
}

// P5-TIMING 6.5: CALL and a plain RET change ESP without an AGI (`call F1 / F1: mov
// eax,[esp+8]` and `ret / pop`), but RET n does (`ret 8 / pop eax` stalls). Third run: the
// RET's BTB entry is keyed by f's first pair, which pairs only from the second run on
// (8.5), so only the third run has no flush that would refill the pipeline.
TEST(Agi, RetWithImmediateStallsAFollowingPopButPlainRetDoesNot) {
  const auto plain = issue(R"(
    start: push eax
           push eax
           call f
           pop ebx
           hlt
    f:     mov eax, [esp+4]
           mov ecx, 2
           ret)",
                           test::l1_machine(), 3);
  // push/push, call (alone: a branch is last in its pair), f's pair, ret (2 clocks), pop.
  EXPECT_EQ(plain.slots(2), (Slots{"0 U paired", "0 V", "1 U branch_in_u", "2 U paired", "2 V",
                                   "3 U u_not_pairable", "5 U no_next"}));

  const auto ret_n = issue(R"(
    start: push eax
           push eax
           call f
           pop ebx
           hlt
    f:     mov eax, [esp+4]
           mov ecx, 2
           ret 8)",
                           test::l1_machine(), 3);
  const auto r = ret_n.run(2);
  // RET n takes 3 clocks (11); the POP waits one more.
  EXPECT_EQ(ret_n.slots(2), (Slots{"0 U paired", "0 V", "1 U branch_in_u", "2 U paired", "2 V",
                                   "3 U u_not_pairable", "7 U no_next"}));
  EXPECT_EQ(r[6].stalls[0].reason, StallReason::Agi);
  EXPECT_EQ(r[6].stalls[0].gpr, kEsp);
}

// P5-TIMING 6.8: no AGI inside a pair: it is a RAW, the consumer issues alone in the next
// clock, also takes the AGI clock, and can still pair as U (Abrash Fig. 21.2).
TEST(Agi, ConsumerOfItsUPartnersWriteIssuesAloneAndStalls) {
  const auto t = issue(R"(
    start: mov esi, [0x1000]
           mov ebx, [esi]
           mov ecx, 1)",
                       test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U raw", "2 U paired", "2 V"}));
  EXPECT_EQ(stall(r[1], StallReason::Agi), 1u);
}

// --no-agi (MachineConfig::agi = false) removes the AGI clock, not the RAW.
TEST(Agi, NoAgiOptionRemovesTheStall) {
  MachineConfig m = test::l1_machine();
  m.agi = false;
  const auto previous_clock = issue(R"(
    start: mov ebx, 0x100
           mov ecx, 1
           mov eax, [ebx]
           mov edx, 2)",
                                    m, kTwice);
  EXPECT_EQ(previous_clock.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U paired", "1 V"}));

  const auto in_pair = issue(R"(
    start: mov esi, [0x1000]
           mov ebx, [esi]
           mov ecx, 1)",
                             m, kTwice);
  EXPECT_EQ(in_pair.slots(kRepeat), (Slots{"0 U raw", "1 U paired", "1 V"}));
}

}  // namespace
}  // namespace p5
