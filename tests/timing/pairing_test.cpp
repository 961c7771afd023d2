// Pairing: which instructions go to which pipe and why a pair is refused
// (P5-TIMING.md sections 1.8, 1.9, 2, 3, 7.1, 7.2). Unless a test is about the
// first-execution rule (3.13) it looks at the second run of the code (index 1), where the
// instruction-length marks are known. Rows are "<cycle> <pipe> <rule>" (see
// timing_harness.h), cycles counted from the run's first instruction.
#include <gtest/gtest.h>

#include "support/timing_harness.h"

namespace p5 {
namespace {

using test::issue;
using test::Slots;
using test::stall;
using test::why;

constexpr int kTwice = 2;   // run the code twice ...
constexpr int kRepeat = 1;  // ... and look at the repeated run

// --- Pair classes (section 2) ---

// P5-TIMING 2.1: MOV and ALU register forms pair in either order.
TEST(PairingClasses, UvInstructionsPairInEitherOrder) {
  const auto t = issue(R"(
    start: add eax, ebx
           mov ecx, 1
           mov edx, 2
           add esi, edi)",
                       test::l1_machine(), kTwice);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U paired", "1 V"}));
}

// P5-TIMING 2.2: a shift by an immediate pairs as the U member but never goes to V.
TEST(PairingClasses, ShiftByImmediatePairsOnlyInU) {
  const auto t = issue(R"(
    start: shl eax, 2
           mov ebx, 1
           mov ecx, 1
           shl edx, 2
           mov esi, 1)",
                       test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  EXPECT_EQ(t.slots(kRepeat),
            (Slots{"0 U paired", "0 V", "1 U v_not_pairable", "2 U paired", "2 V"}));
  EXPECT_EQ(why(r[2]), "v_not_pairable: shift is U-only");
}

// P5-TIMING 2.2: ADC and SBB are U-only.
TEST(PairingClasses, AdcPairsOnlyInU) {
  const auto t = issue(R"(
    start: adc eax, ebx
           mov ecx, 1
           mov edx, 1
           sbb esi, edi)",
                       test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U v_not_pairable", "2 U no_next"}));
  EXPECT_EQ(why(r[2]), "v_not_pairable: ADC/SBB are U-only");
}

// P5-TIMING 2.2: rotates by 1 (D1 encodings) are U-only.
TEST(PairingClasses, RotateByOnePairsOnlyInU) {
  const auto t = issue(R"(
    start: rol eax, 1
           mov ecx, 1
           mov edx, 1
           rcr esi, 1)",
                       test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  ASSERT_EQ(r[0].insn->bytes[0], 0xD1);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U v_not_pairable", "2 U no_next"}));
  EXPECT_EQ(why(r[2]), "v_not_pairable: rotate is U-only");
}

// P5-TIMING 2.4, 11: a shift by CL pairs in neither pipe and takes 4 clocks.
TEST(PairingClasses, ShiftByClDoesNotPair) {
  const auto t = issue(R"(
    start: shl eax, cl
           mov ebx, 1
           shl esi, cl
           mov edx, 1)",
                       test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U u_not_pairable", "4 U v_not_pairable",
                                     "5 U u_not_pairable", "9 U no_next"}));
  EXPECT_EQ(why(r[0]), "u_not_pairable: shift by CL is not pairable");
}

// P5-TIMING 2.4, 15.3: a rotate by an immediate other than 1 is NP (Agner), while the
// rotate by 1 that follows still pairs as U.
TEST(PairingClasses, RotateByImmediateOtherThanOneDoesNotPair) {
  const auto t = issue(R"(
    start: rol eax, 3
           mov ebx, 1
           rol ecx, 1
           mov edx, 1)",
                       test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  EXPECT_EQ(t.slots(kRepeat),
            (Slots{"0 U u_not_pairable", "1 U v_not_pairable", "2 U paired", "2 V"}));
  EXPECT_EQ(why(r[0]), "u_not_pairable: rotate by an immediate other than 1 is not pairable");
}

// P5-TIMING 2.4: MOVZX never pairs, as U or as V.
TEST(PairingClasses, MovzxDoesNotPair) {
  const auto t = issue(R"(
    start: mov ecx, 1
           movzx eax, bl
           mov edx, 1)",
                       test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].verdict.rule, PairRule::VNotPairable);
  EXPECT_EQ(r[1].verdict.rule, PairRule::UNotPairable);
  EXPECT_EQ(r[1].pipe, Pipe::U);
  EXPECT_EQ(r[2].pipe, Pipe::U);
  EXPECT_EQ(why(r[1]), "u_not_pairable: MOVZX/MOVSX are not pairable");
}

// P5-TIMING 2.5: TEST r,imm pairs (either pipe) only with AL/AX/EAX.
TEST(PairingClasses, TestRegisterImmediatePairsOnlyWithTheAccumulator) {
  const auto t = issue(R"(
    start: test eax, 1
           mov ebx, 1
           mov ecx, 1
           test al, 1
           test edx, 1
           mov esi, 1
           test edx, 1)",
                       test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U paired", "1 V", "2 U u_not_pairable",
                                     "3 U v_not_pairable", "4 U no_next"}));
  EXPECT_EQ(why(r[4]), "u_not_pairable: TEST r,imm pairs only with AL/AX/EAX");
}

// P5-TIMING 2.5, 15.4, 4.1: TEST m,imm never pairs; TEST m,r pairs and takes 2 clocks.
TEST(PairingClasses, TestMemoryImmediateNeverPairsButTestMemoryRegisterDoes) {
  const auto t = issue(R"(
    start: test dword [esi], 1
           mov ebx, 1
           test [esi], eax
           mov ecx, 1)",
                       test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U u_not_pairable", "2 U paired", "2 V", "4 U no_next"}));
  EXPECT_EQ(why(r[0]), "u_not_pairable: TEST m,imm never pairs");
}

// P5-TIMING 2.1, 2.4, 15.5: PUSH r pairs, PUSH m is NP (2 clocks) in either position.
TEST(PairingClasses, PushMemoryDoesNotPairButPushRegisterDoes) {
  const auto t = issue(R"(
    start: push ebx
           mov ecx, 1
           mov eax, 1
           push dword [esi]
           mov edx, 1)",
                       test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U v_not_pairable",
                                     "2 U u_not_pairable", "4 U no_next"}));
  EXPECT_EQ(why(r[2]), "v_not_pairable: PUSH m is not pairable");
}

// P5-TIMING 2.3, 1.9: a branch pairs as V; in U it issues alone.
TEST(PairingClasses, BranchPairsOnlyInV) {
  // Third run: the jump's BTB entry is keyed by the pairing of the second (8.5), so only
  // from the third run on does it cost nothing.
  const auto in_u = issue(R"(
    start: mov eax, 1
           mov ebx, 2
           jmp over
           mov ecx, 99
    over:  mov edx, 4
           mov esi, 5)",
                          test::l1_machine(), 3);
  EXPECT_EQ(in_u.slots(2), (Slots{"0 U paired", "0 V", "1 U branch_in_u", "2 U paired", "2 V"}));
  EXPECT_EQ(why(in_u.run(2)[2]), "branch_in_u: a branch is the last instruction of its pair");

  const auto in_v = issue(R"(
    start: mov ebx, 2
           mov edx, 3
           mov eax, 1
           jmp over
           mov ecx, 99
    over:  mov edx, 4
           mov esi, 5)",
                          test::l1_machine(), 3);
  EXPECT_EQ(in_v.slots(2), (Slots{"0 U paired", "0 V", "1 U paired", "1 V", "2 U paired", "2 V"}));
}

// --- Pairing conditions (section 3) ---

// P5-TIMING 3.1: the V instruction may not read what the U instruction writes.
TEST(PairingConditions, ReadAfterWriteDoesNotPair) {
  const auto raw = issue("start: mov eax, 1\n add ebx, eax", test::l1_machine(), kTwice);
  EXPECT_EQ(raw.slots(kRepeat), (Slots{"0 U raw", "1 U no_next"}));
  EXPECT_EQ(why(raw.run(kRepeat)[0]), "raw: eax written by mov eax, 1");

  const auto independent = issue("start: mov eax, 1\n add ebx, ecx", test::l1_machine(), kTwice);
  EXPECT_EQ(independent.slots(kRepeat), (Slots{"0 U paired", "0 V"}));
}

// P5-TIMING 3.1, 6.8: an address register counts as a read; the V candidate then issues
// alone and also takes the AGI clock.
TEST(PairingConditions, AddressRegisterWrittenByUIsARaw) {
  const auto raw = issue("start: mov ebx, 8\n mov eax, [ebx]", test::l1_machine(), kTwice);
  EXPECT_EQ(raw.slots(kRepeat), (Slots{"0 U raw", "2 U no_next"}));
  EXPECT_EQ(why(raw.run(kRepeat)[0]), "raw: ebx written by mov ebx, 8");

  const auto other_base = issue("start: mov ebx, 8\n mov eax, [esi]", test::l1_machine(), kTwice);
  EXPECT_EQ(other_base.slots(kRepeat), (Slots{"0 U paired", "0 V"}));
}

// P5-TIMING 3.2: both writing the same register does not pair.
TEST(PairingConditions, WriteAfterWriteDoesNotPair) {
  const auto waw = issue("start: mov eax, 1\n mov eax, 2", test::l1_machine(), kTwice);
  EXPECT_EQ(waw.slots(kRepeat), (Slots{"0 U waw", "1 U no_next"}));
  EXPECT_EQ(why(waw.run(kRepeat)[0]), "waw: eax also written by mov eax, 1");

  const auto different = issue("start: mov eax, 1\n mov ebx, 2", test::l1_machine(), kTwice);
  EXPECT_EQ(different.slots(kRepeat), (Slots{"0 U paired", "0 V"}));
}

// P5-TIMING 3.3: V may write what U reads; the reverse order is a RAW.
TEST(PairingConditions, WriteAfterReadPairs) {
  const auto war = issue(R"(
    start: mov ebx, eax
           mov eax, 2
           mov ecx, eax
           inc eax)",
                         test::l1_machine(), kTwice);
  EXPECT_EQ(war.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U paired", "1 V"}));

  const auto raw = issue("start: mov eax, 2\n mov ebx, eax", test::l1_machine(), kTwice);
  EXPECT_EQ(raw.slots(kRepeat), (Slots{"0 U raw", "1 U no_next"}));
}

// P5-TIMING 3.4: AL and AH are both EAX for 3.1/3.2; a different register's byte is not.
TEST(PairingConditions, PartialRegistersCountAsTheWholeRegister) {
  const auto partial = issue("start: mov al, bl\n mov ah, 0", test::l1_machine(), kTwice);
  EXPECT_EQ(partial.slots(kRepeat), (Slots{"0 U partial", "1 U no_next"}));
  EXPECT_EQ(why(partial.run(kRepeat)[0]), "partial: al and ah are both eax");

  const auto al_then_eax = issue("start: mov al, 1\n mov ebx, eax", test::l1_machine(), kTwice);
  EXPECT_EQ(al_then_eax.slots(kRepeat), (Slots{"0 U raw", "1 U no_next"}));
  EXPECT_EQ(why(al_then_eax.run(kRepeat)[0]), "raw: al written by mov al, 1");

  const auto other = issue("start: mov al, bl\n mov ch, 0", test::l1_machine(), kTwice);
  EXPECT_EQ(other.slots(kRepeat), (Slots{"0 U paired", "0 V"}));
}

// P5-TIMING 3.5: two flag writers pair; the exception is for flags only, a shared
// register still refuses (here a RAW: no flag-writing pairable instruction writes a
// register without reading it).
TEST(PairingConditions, TwoFlagWritersPair) {
  const auto flags = issue("start: add eax, 1\n sub ebx, 1", test::l1_machine(), kTwice);
  EXPECT_EQ(flags.slots(kRepeat), (Slots{"0 U paired", "0 V"}));

  const auto same_reg = issue("start: add eax, 1\n sub eax, 1", test::l1_machine(), kTwice);
  EXPECT_EQ(same_reg.slots(kRepeat), (Slots{"0 U raw", "1 U no_next"}));
}

// P5-TIMING 3.6, 15.7: a flag writer pairs with a following Jcc that reads its flags
// (CMP and, per Agner, any writer such as DEC). Both branches fall through.
TEST(PairingConditions, FlagWriterPairsWithAFollowingJcc) {
  const auto t = issue(R"(
    start: cmp eax, 2
           ja out
           mov ecx, 1
           dec ecx
           jnz out
           nop
    out:)",
                       test::l1_machine(), kTwice);
  EXPECT_EQ(t.slots(kRepeat),
            (Slots{"0 U paired", "0 V", "1 U raw", "2 U paired", "2 V", "3 U no_next"}));
}

// P5-TIMING 3.6, 3.7: a flag reader other than a Jcc does not pair with the writer.
// The only flag readers that are pairable at all are U-only (ADC/SBB), so the refusal
// shows as v_not_pairable (3.7: "moot").
TEST(PairingConditions, FlagReaderOtherThanJccDoesNotPair) {
  const auto t = issue("start: cmp eax, 2\n adc ebx, 0", test::l1_machine(), kTwice);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U v_not_pairable", "1 U no_next"}));
  EXPECT_EQ(why(t.run(kRepeat)[0]), "v_not_pairable: ADC/SBB are U-only");
}

// P5-TIMING 3.8: PUSH+PUSH, PUSH+CALL and POP+POP pair although all change ESP.
TEST(PairingConditions, StackOperationsPairDespiteSharingEsp) {
  // Second run: CALL and RET are predicted by then (8.3, 8.10).
  const auto t = issue(R"(
    start: push eax
           push ebx
           push ecx
           call f
           pop ecx
           pop ebx
           pop eax
           hlt
    f:     ret)",
                       test::l1_machine(), kTwice);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U paired", "1 V", "2 U u_not_pairable",
                                     "4 U paired", "4 V", "5 U no_next"}));
}

// P5-TIMING 3.8, 6.5: an ordinary ESP write is not covered by the exception: RAW on ESP,
// and the PUSH then also waits for the AGI.
TEST(PairingConditions, ExplicitEspWriteDoesNotPairWithPush) {
  const auto t = issue("start: sub esp, 4\n push eax", test::l1_machine(), kTwice);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U raw", "2 U no_next"}));
  EXPECT_EQ(why(t.run(kRepeat)[0]), "raw: esp written by sub esp, 4");
}

// P5-TIMING 3.9: PUSH then an instruction naming ESP is register contention (and, 6.5,
// no AGI); naming ESP in U before a PUSH in V is a WAR and pairs (Abrash Fig. 20.3).
TEST(PairingConditions, ExplicitEspAfterPushDoesNotPair) {
  const auto after = issue("start: push eax\n mov ebx, [esp+4]", test::l1_machine(), kTwice);
  EXPECT_EQ(after.slots(kRepeat), (Slots{"0 U raw", "1 U no_next"}));
  EXPECT_EQ(why(after.run(kRepeat)[0]), "raw: esp written by push eax");

  const auto before = issue("start: mov eax, [esp+16]\n push ebx", test::l1_machine(), kTwice);
  EXPECT_EQ(before.slots(kRepeat), (Slots{"0 U paired", "0 V"}));
}

// P5-TIMING 3.10: displacement and immediate together never pair on P1, in either pipe;
// without the displacement (or without the immediate) the same store pairs.
TEST(PairingConditions, DisplacementAndImmediateNeverPair) {
  const auto as_u = issue("start: mov dword [ebx+8], 1\n mov eax, 1", test::l1_machine(), kTwice);
  EXPECT_EQ(as_u.slots(kRepeat), (Slots{"0 U u_not_pairable", "1 U no_next"}));
  EXPECT_EQ(why(as_u.run(kRepeat)[0]),
            "u_not_pairable: displacement and immediate together never pair");

  const auto as_v = issue("start: mov eax, 1\n mov dword [ebx+8], 1", test::l1_machine(), kTwice);
  EXPECT_EQ(as_v.slots(kRepeat), (Slots{"0 U v_not_pairable", "1 U no_next"}));

  const auto no_disp = issue("start: mov dword [ebx], 1\n mov eax, 1", test::l1_machine(), kTwice);
  EXPECT_EQ(no_disp.slots(kRepeat), (Slots{"0 U paired", "0 V"}));

  // cmp byte [ebx],1 and cmp byte [ebx+8],al pair (each 2 clocks: a 2-clock pair).
  const auto cmps = issue(R"(
    start: cmp byte [ebx], 1
           mov eax, 1
           cmp byte [ebx+8], al
           mov ecx, 1)",
                          test::l1_machine(), kTwice);
  EXPECT_EQ(cmps.slots(kRepeat), (Slots{"0 U paired", "0 V", "2 U paired", "2 V"}));
}

// P5-TIMING 3.15: MOV [abs],EAX in its A3 encoding counts as writing EAX; the general
// 89 05 encoding of the same store does not.
TEST(PairingConditions, ShortFormAccumulatorStoreCountsAsWritingTheAccumulator) {
  const auto short_form =
      issue("start: mov [0x1000], eax\n mov ebx, eax", test::l1_machine(), kTwice);
  const auto r = short_form.run(kRepeat);
  ASSERT_EQ(r[0].insn->bytes[0], 0xA3);
  EXPECT_EQ(short_form.slots(kRepeat), (Slots{"0 U raw", "1 U no_next"}));
  EXPECT_EQ(why(r[0]).rfind("raw: eax written by mov", 0), 0u) << why(r[0]);

  const auto general = issue(R"(
    start: db 0x89, 0x05
           dd 0x1000
           mov ebx, eax)",
                             test::l1_machine(), kTwice);
  ASSERT_EQ(general.run(kRepeat)[0].insn->op, Op::Mov);
  EXPECT_EQ(general.slots(kRepeat), (Slots{"0 U paired", "0 V"}));
}

// P5-TIMING 3.14: P1 pairs instructions of up to 7 bytes. No pairable P1 instruction is
// longer than 7 bytes without counting prefixes (8 bytes need a displacement and an
// immediate, which 3.10 already refuses), so the limit itself is shown by lowering it.
TEST(PairingConditions, InstructionsLongerThanTheLengthLimitDoNotPair) {
  const std::string code = R"(
    start: lea eax, [ebx+esi*4+0x12345678]
           mov ecx, 1
           mov edx, 1
           lea edi, [ebx+esi*4+0x12345678])";
  const auto seven = issue(code, test::l1_machine(), kTwice);
  ASSERT_EQ(seven.run(kRepeat)[0].insn->length, 7);
  EXPECT_EQ(seven.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U paired", "1 V"}));

  MachineConfig six = test::l1_machine();
  six.max_pair_length = 6;
  const auto limited = issue(code, six, kTwice);
  EXPECT_EQ(limited.slots(kRepeat), (Slots{"0 U length", "1 U paired", "1 V", "2 U no_next"}));
  EXPECT_EQ(limited.run(kRepeat)[1].verdict.rule, PairRule::Paired);
  // mov edx,1 (U) / lea edi (V, 7 bytes) is refused too.
  const auto v_long = issue("start: mov edx, 1\n lea edi, [ebx+esi*4+0x12345678]", six, kTwice);
  EXPECT_EQ(v_long.slots(kRepeat), (Slots{"0 U length", "1 U no_next"}));
}

// P5-TIMING 3.14, 3.11 (reading): the 7-byte limit does not count prefixes on P1 either,
// since the prefix is decoded in its own clock before the base instruction (3.11). The
// text states "prefixes not counted" only in its PMMX sentence; this pins the reading.
TEST(PairingConditions, PrefixBytesDoNotCountTowardsTheLengthLimit) {
  const auto t = issue(R"(
    start: mov word [ebx+esi*4+0x12345678], ax
           mov ecx, 1)",
                       test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  ASSERT_EQ(r[0].insn->length, 8);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U paired", "0 V"}));
}

// --- Prefixes (3.11, 7.1, 7.2) ---

// P5-TIMING 3.11, 7.1: a 66h-prefixed instruction costs a decode clock in which nothing
// pairs and then issues in U, where it may pair with the next instruction.
TEST(PairingPrefixes, OperandSizePrefixCostsADecodeClockAndGoesToUOnly) {
  const auto prefixed = issue(R"(
    start: mov ebx, 1
           mov ax, 1
           mov ecx, 2)",
                              test::l1_machine(), kTwice);
  const auto r = prefixed.run(kRepeat);
  EXPECT_EQ(prefixed.slots(kRepeat), (Slots{"0 U prefix", "2 U paired", "2 V"}));
  EXPECT_EQ(why(r[0]), "prefix: prefixed instructions are U-only");
  EXPECT_EQ(stall(r[1], StallReason::Prefix), 1u);

  const auto plain = issue(R"(
    start: mov ebx, 1
           mov eax, 1
           mov ecx, 2)",
                           test::l1_machine(), kTwice);
  EXPECT_EQ(plain.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U no_next"}));
}

// P5-TIMING 3.11, 2.3: the 0Fh of a near Jcc costs no decode clock and the Jcc pairs as V.
// The Jcc falls through, so no BTB entry is involved (8.9).
TEST(PairingPrefixes, NearJccEscapeIsFreeAndPairsInV) {
  const auto t = issue(R"(
    start: cmp eax, 0
           jne near out
           mov ebx, 1
    out:)",
                       test::l1_machine(), kTwice);
  const auto r = t.run(kRepeat);
  ASSERT_EQ(r.size(), 3u);
  ASSERT_EQ(r[1].insn->bytes[0], 0x0F);
  EXPECT_EQ(t.slots(kRepeat), (Slots{"0 U paired", "0 V", "1 U no_next"}));
  EXPECT_EQ(r[2].stall_count, 0);

  // The 0Fh of any other instruction (SETcc here) costs its decode clock (7.1).
  const auto setcc = issue("start: cmp eax, 0\n setne bl", test::l1_machine(), kTwice);
  const auto c = setcc.run(kRepeat);
  EXPECT_EQ(setcc.slots(kRepeat), (Slots{"0 U v_not_pairable", "2 U no_next"}));
  EXPECT_EQ(stall(c[1], StallReason::Prefix), 1u);
}

// P5-TIMING 7.2, 15.8: a 2-clock instruction hides the decode clock of a prefix in the
// next slot; after a 1-clock instruction the prefix costs its clock.
TEST(PairingPrefixes, MultiClockInstructionHidesTheNextPrefix) {
  const auto shadowed = issue(R"(
    start: add eax, [esi]
           mov cx, 1
           mov edx, 2)",
                              test::l1_machine(), kTwice);
  const auto s = shadowed.run(kRepeat);
  EXPECT_EQ(shadowed.slots(kRepeat), (Slots{"0 U prefix", "2 U paired", "2 V"}));
  EXPECT_EQ(s[0].ex_clocks, 2);
  EXPECT_EQ(stall(s[1], StallReason::Prefix), 0u);

  const auto exposed = issue(R"(
    start: add eax, esi
           mov cx, 1
           mov edx, 2)",
                             test::l1_machine(), kTwice);
  const auto e = exposed.run(kRepeat);
  EXPECT_EQ(exposed.slots(kRepeat), (Slots{"0 U prefix", "2 U paired", "2 V"}));
  EXPECT_EQ(e[0].ex_clocks, 1);
  EXPECT_EQ(stall(e[1], StallReason::Prefix), 1u);
}

// P5-TIMING 7.2 (Agner Ex. 4.13): CLD (2 clocks) hides the REP prefix of a following
// REP STOSD; after a 1-clock instruction the REP costs its decode clock (11: "+1 for REP
// decode unless shadowed").
TEST(PairingPrefixes, CldHidesTheRepPrefixOfAFollowingStos) {
  const auto shadowed = issue(R"(
    start: mov ecx, 1
           mov edi, 0x1000
           cld
           rep stosd)",
                              test::l1_machine(), kTwice);
  const auto s = shadowed.run(kRepeat);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[2].start, 1u);
  EXPECT_EQ(s[3].start, 3u);
  EXPECT_EQ(stall(s[3], StallReason::Prefix), 0u);

  const auto exposed = issue(R"(
    start: mov ecx, 1
           mov edi, 0x1000
           nop
           rep stosd)",
                             test::l1_machine(), kTwice);
  const auto e = exposed.run(kRepeat);
  ASSERT_EQ(e.size(), 4u);
  EXPECT_EQ(e[3].start, 3u);  // nop at 1, prefix clock at 2
  EXPECT_EQ(stall(e[3], StallReason::Prefix), 1u);
}

// --- First execution (3.13) ---

// P5-TIMING 3.13: on the first execution nothing pairs after an instruction longer than
// one byte; the repeated run pairs the same code.
TEST(PairingFirstExecution, FirstRunPairsNothingAfterAMultiByteInstruction) {
  const auto t = issue(R"(
    start: mov eax, 1
           mov ebx, 2
           mov ecx, 3
           mov edx, 4)",
                       test::l1_machine(), kTwice);
  EXPECT_EQ(t.slots(0), (Slots{"0 U first_execution", "1 U first_execution", "2 U first_execution",
                               "3 U no_next"}));
  EXPECT_EQ(why(t.run(0)[0]),
            "first_execution: code not yet executed pairs only after a 1-byte instruction");
  EXPECT_EQ(t.slots(1), (Slots{"0 U paired", "0 V", "1 U paired", "1 V"}));
}

// P5-TIMING 3.13: a 1-byte pairable U instruction (INC r32, PUSH r, NOP) pairs even on
// the first execution.
TEST(PairingFirstExecution, OneByteInstructionPairsOnTheFirstRun) {
  const auto t = issue(R"(
    start: inc eax
           mov ebx, 2
           push ecx
           mov edx, 4
           mov esi, 5
           nop)",
                       test::l1_machine(), 1);
  EXPECT_EQ(t.slots(0), (Slots{"0 U paired", "0 V", "1 U paired", "1 V", "2 U first_execution",
                               "3 U no_next"}));
}

// P5-TIMING 3.13: MachineConfig::first_execution_rule = false pairs the first run too.
TEST(PairingFirstExecution, RuleCanBeSwitchedOff) {
  MachineConfig m = test::l1_machine();
  m.first_execution_rule = false;
  const auto t = issue("start: mov eax, 1\n mov ebx, 2", m, 1);
  EXPECT_EQ(t.slots(0), (Slots{"0 U paired", "0 V"}));
}

}  // namespace
}  // namespace p5
