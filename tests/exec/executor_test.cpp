// Executor behaviour that the differential tests cannot show: stops, faults, predecode
// invalidation, effects.
#include "exec/executor.h"

#include <gtest/gtest.h>

#include <set>

#include "exec/handlers.h"

#include "support/nasm_snippet.h"

namespace p5 {
namespace {

using test::load_snippet;
using test::run_snippet;

TEST(Executor, ReturnFromTheEntryRoutineEndsTheRun) {
  auto l = load_snippet("start: mov eax, 42\n ret");
  Step s = run_snippet(l);
  EXPECT_EQ(s.stop, StopReason::Returned);
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Eax), 42u);
  EXPECT_EQ(l.executor->steps(), 2u);
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Esp), kInitialEsp);
}

TEST(Executor, HltEndsTheRun) {
  auto l = load_snippet("start: hlt\n mov eax, 1");
  EXPECT_EQ(run_snippet(l).stop, StopReason::Halted);
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Eax), 0u);
}

// As in `analyze`, whose pipeline never sees the HLT (README, "What the executor covers").
TEST(Executor, HltIsNotCountedAsAnExecutedInstruction) {
  auto l = load_snippet("start: nop\n hlt");
  EXPECT_EQ(run_snippet(l).stop, StopReason::Halted);
  EXPECT_EQ(l.executor->steps(), 1u);
  EXPECT_EQ(l.executor->cpu().eip, l.program->origin() + 2);  // past the HLT, as on a P5
}

void watch_stack(test::Loaded& l) { l.executor->set_stack({kInitialEsp - 0x10000, kInitialEsp}); }

TEST(Executor, AWildJumpIsAFetchFaultAtOnceInEitherMemoryMode) {
  for (Memory::Mode mode : {Memory::Mode::Sandbox, Memory::Mode::Strict}) {
    auto l = load_snippet("start: mov eax, 0xdeadbeef\n jmp eax", mode);
    Step s = run_snippet(l);
    EXPECT_EQ(s.stop, StopReason::FetchFault);
    EXPECT_EQ(s.fault_addr, 0xDEADBEEFu);
    EXPECT_EQ(s.insn, nullptr);
    EXPECT_EQ(l.executor->steps(), 2u);
    ASSERT_NE(l.executor->last_insn(), nullptr);
    EXPECT_EQ(l.executor->last_insn()->text, "jmp eax");
    EXPECT_EQ(l.executor->decode_count(), 2u);  // nothing is decoded at the target
  }
}

TEST(Executor, RunningOffTheEndFaultsAtTheFirstByteAfterTheImage) {
  auto l = load_snippet("start: mov eax, 1\n add eax, 2");
  Step s = run_snippet(l);
  EXPECT_EQ(s.stop, StopReason::FetchFault);
  EXPECT_EQ(s.fault_addr, l.program->end());
  EXPECT_EQ(l.executor->steps(), 2u);
}

TEST(Executor, AnInstructionRunningPastTheImageEndIsAFetchFault) {
  auto l = load_snippet("start: db 0xB8, 0x01, 0x00");  // mov eax, imm32 cut short
  Step s = run_snippet(l);
  EXPECT_EQ(s.stop, StopReason::FetchFault);
  EXPECT_EQ(s.fault_addr, l.program->origin());
}

TEST(Executor, CodeTheProgramWritesIntoABufferRunsInEitherMemoryMode) {
  for (Memory::Mode mode : {Memory::Mode::Sandbox, Memory::Mode::Strict}) {
    auto l = load_snippet(
        "start: sub esp, 16\n mov dword [esp], 0xC3404040\n call esp\n add esp, 16\n ret", mode);
    EXPECT_EQ(run_snippet(l).stop, StopReason::Returned);
    EXPECT_EQ(l.executor->cpu().reg(Gpr::Eax), 3u);  // inc eax x3, ret
  }
}

// Zeros decode as `add [eax], al`: once the program wrote into a page, the whole page is
// code (exec/memory.h), so a jump there runs to the page's end, then faults.
TEST(Executor, ZerosInAPageTheProgramWroteRunOnlyToThePageEnd) {
  auto l = load_snippet("start: mov eax, 0x300000\n mov byte [eax], 0\n jmp eax");
  Step s = run_snippet(l);
  EXPECT_EQ(s.stop, StopReason::FetchFault);
  EXPECT_EQ(s.fault_addr, 0x301000u);
  EXPECT_LE(l.executor->decode_count(), 3u + 2048u);
}

TEST(Executor, InfiniteRecursionIsAStackFaultInStrictMode) {
  auto l = load_snippet("start: call start\n ret", Memory::Mode::Strict);
  watch_stack(l);
  Step s = run_snippet(l);
  EXPECT_EQ(s.stop, StopReason::StackFault);
  EXPECT_EQ(s.fault_addr, kInitialEsp - 0x10000 - 4);
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Esp), kInitialEsp - 0x10000);
}

TEST(Executor, InfiniteRecursionInTheSandboxWarnsThenStopsAtTheProgram) {
  auto l = load_snippet("start: push eax\n call start");
  watch_stack(l);
  Step s = run_snippet(l);
  EXPECT_EQ(s.stop, StopReason::StackFault);
  EXPECT_TRUE(l.program->contains(s.fault_addr & ~0xFFFu));
  ASSERT_TRUE(l.executor->stack_warning());
  EXPECT_EQ(l.executor->stack_warning()->esp, kInitialEsp - 0x10000 - 4);
}

TEST(Executor, PopsAboveTheInitialEspAreAStackFaultInStrictMode) {
  auto l = load_snippet("start: pop eax\n pop eax\n ret", Memory::Mode::Strict);
  watch_stack(l);
  Step s = run_snippet(l);
  EXPECT_EQ(s.stop, StopReason::StackFault);
  EXPECT_EQ(s.fault_addr, kInitialEsp);
}

TEST(Executor, DataBelowTheStackIsNoStackWarning) {
  auto l = load_snippet("start: mov dword [0x7EFFF0], 1\n push eax\n pop eax\n ret");
  watch_stack(l);
  EXPECT_EQ(run_snippet(l).stop, StopReason::Returned);
  EXPECT_FALSE(l.executor->stack_warning());
}

TEST(Executor, ADeepButFiniteStackWarnsOnceAndRuns) {
  auto l = load_snippet("start: mov ecx, 0x8000\nl1: push ecx\n dec ecx\n jnz l1\n"
                        " add esp, 0x20000\n ret");
  watch_stack(l);
  EXPECT_EQ(run_snippet(l).stop, StopReason::Returned);
  ASSERT_TRUE(l.executor->stack_warning());
  EXPECT_EQ(l.executor->stack_warning()->esp, kInitialEsp - 0x10000 - 4);
}

TEST(Executor, StepLimitStopsARunawayLoop) {
  auto l = load_snippet("start: jmp start");
  l.executor->set_step_limit(1000);
  Step s = run_snippet(l);
  EXPECT_EQ(s.stop, StopReason::StepLimit);
  EXPECT_EQ(l.executor->steps(), 1000u);
}

TEST(Executor, DivideByZeroIsADivideErrorWithStateUnchanged) {
  auto l = load_snippet("start: mov eax, 7\n xor ecx, ecx\n div ecx\n ret");
  Step s = run_snippet(l);
  EXPECT_EQ(s.stop, StopReason::DivideError);
  ASSERT_NE(s.insn, nullptr);
  EXPECT_EQ(s.insn->op, Op::Div);
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Eax), 7u);
}

TEST(Executor, QuotientOverflowIsADivideError) {
  auto l = load_snippet("start: mov edx, 2\n mov ecx, 2\n div ecx\n ret");
  EXPECT_EQ(run_snippet(l).stop, StopReason::DivideError);
}

TEST(Executor, StrictModeFaultNamesTheAddressAndKeepsTheDestination) {
  auto l = load_snippet("start: mov eax, 5\n mov eax, [0x12345678]\n ret", Memory::Mode::Strict);
  Step s = run_snippet(l);
  EXPECT_EQ(s.stop, StopReason::MemoryFault);
  EXPECT_EQ(s.fault_addr, 0x12345678u);
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Eax), 5u);
}

TEST(Executor, UnsupportedInstructionStopsWithoutExecuting) {
  auto l = load_snippet("start: cmove eax, ebx\n ret");
  Step s = run_snippet(l);
  EXPECT_EQ(s.stop, StopReason::Unsupported);
  ASSERT_NE(s.insn, nullptr);
  EXPECT_EQ(s.insn->text, "cmove eax, ebx");
  EXPECT_EQ(l.executor->steps(), 0u);
}

TEST(Executor, SelfModifyingCodeExecutesTheNewBytes) {
  // Patches the immediate of the mov at `target` before running it (seed section 11).
  auto l = load_snippet("start: mov ecx, 2\n"
                        "again: nop\n"
                        "target: mov eax, 1\n"
                        " mov dword [target+1], 99\n"
                        " dec ecx\n"
                        " jnz again\n"
                        " ret");
  Step s = run_snippet(l);
  EXPECT_EQ(s.stop, StopReason::Returned);
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Eax), 99u);
  EXPECT_GT(l.executor->decode_count(), 7u);  // the patched mov was decoded twice
}

// A loop of 1000 iterations that runs `patch` on the `mov eax, 0` after it, then the mov.
test::Loaded patching_loop(const std::string& patch) {
  return load_snippet("start: mov ecx, 1000\nagain: " + patch +
                      "\npatch: mov eax, 0\n dec ecx\n jnz again\n ret");
}

// Code rewritten back to bytes it held before reuses the Insn decoded then, so a loop that
// toggles an instruction keeps two versions, not one per iteration.
TEST(Executor, CodeRewrittenToEarlierBytesReusesTheirDecode) {
  auto l = patching_loop("xor byte [patch+1], 1");  // mov eax, 0 <-> mov eax, 1
  EXPECT_EQ(run_snippet(l).stop, StopReason::Returned);
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Eax), 0u);
  EXPECT_GT(l.executor->decode_count(), 1000u);
  EXPECT_LE(l.executor->insn_count(), 8u);
}

TEST(Executor, CodeRewrittenWithoutEndStopsAtTheInsnLimit) {
  auto l = patching_loop("mov [patch+1], ecx");
  l.executor->set_insn_limit(100);
  Step s = run_snippet(l);
  EXPECT_EQ(s.stop, StopReason::DecodeLimit);
  EXPECT_EQ(l.executor->insn_count(), 100u);
}

TEST(Executor, RepStringRunsOneIterationPerStep) {
  auto l = load_snippet("start: mov edi, 0x10000\n mov ecx, 3\n mov al, 7\n rep stosb\n ret");
  for (int i = 0; i < 3; ++i) l.executor->step();
  int iterations = 0;
  Step s;
  do {
    s = l.executor->step();
    ASSERT_EQ(s.insn->op, Op::Stos);
    ASSERT_EQ(s.fx.access_count, 1);
    EXPECT_TRUE(s.fx.accesses[0].write);
    EXPECT_EQ(s.fx.accesses[0].addr, 0x10000u + iterations);
    ++iterations;
  } while (s.fx.rep_continues);
  EXPECT_EQ(iterations, 3);
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Ecx), 0u);
}

TEST(Executor, EffectsRecordMemoryAccessesAndTakenBranches) {
  auto l = load_snippet("start: add [0x10000], eax\n jmp next\n nop\nnext: ret");
  Step add = l.executor->step();
  ASSERT_EQ(add.fx.access_count, 2);
  EXPECT_FALSE(add.fx.accesses[0].write);
  EXPECT_TRUE(add.fx.accesses[1].write);
  EXPECT_EQ(add.fx.accesses[1].addr, 0x10000u);
  Step jmp = l.executor->step();
  EXPECT_TRUE(jmp.fx.branch_taken);
  EXPECT_EQ(jmp.fx.next_eip, *l.program->symbol("next"));
}

TEST(Executor, CpuidReportsAP54C) {
  auto l = load_snippet("start: mov eax, 1\n cpuid\n ret");
  run_snippet(l);
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Eax) >> 8 & 0xF, 5u);    // family 5: Pentium
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Edx) & (1u << 15), 0u);  // no CMOV
}

TEST(Executor, RdtscReadsTheClockSource) {
  auto l = load_snippet("start: nop\n nop\n rdtsc\n ret");
  run_snippet(l);
  EXPECT_EQ(l.executor->cpu().reg(Gpr::Eax), 2u);  // without timing: the step count
  auto t = load_snippet("start: rdtsc\n ret");
  const uint64_t cycles = 0x100000005ull;
  t.executor->set_time_stamp_counter(TimeStampCounter(&cycles));
  run_snippet(t);
  EXPECT_EQ(t.executor->cpu().reg(Gpr::Eax), 5u);
  EXPECT_EQ(t.executor->cpu().reg(Gpr::Edx), 1u);
}

// The common ALU and MOV instructions run a body compiled for their operand form and
// size, chosen when they are decoded (shapes.h, shaped_ops.def); other ops run the body
// that reads the form at run time. The random differential tests check what they compute.
TEST(Executor, CommonFormsRunABodyOfTheirOwnShape) {
  auto l = load_snippet(
      "start: add eax, ebx\n add ax, bx\n add al, bl\n add eax, [ebx]\n add [ebx], eax\n"
      " add eax, 5\n add dword [ebx], 5\n mov eax, ebx\n inc ecx\n inc byte [ebx]\n"
      " shl eax, 1\n ret");
  std::set<Handler> shaped;
  Addr at = l.program->origin();
  for (int i = 0; i < 10; ++i) {
    const Insn& in = *l.executor->insn_at(at);
    const Handler h = handler_for(in);
    EXPECT_NE(h, nullptr) << in.text;
    EXPECT_TRUE(shaped.insert(h).second) << in.text << " shares a body with another shape";
    at += in.length;
  }
  EXPECT_EQ(handler_for(*l.executor->insn_at(at)), &exec_Shl);
}

TEST(Executor, EachJccConditionRunsABodyOfItsOwn) {
  auto l = load_snippet("start: jz x\n jnz x\n jc x\n jl x\n jg x\nx: ret");
  std::set<Handler> bodies;
  Addr at = l.program->origin();
  for (int i = 0; i < 5; ++i) {
    const Insn& in = *l.executor->insn_at(at);
    EXPECT_NE(handler_for(in), nullptr) << in.text;
    EXPECT_TRUE(bodies.insert(handler_for(in)).second) << in.text;
    at += in.length;
  }
}

// A shaped op has no body that reads the form at run time: an instruction of a form (or
// operand sizes, or condition) its bodies were not compiled for would be one p5sim cannot
// run. The decoder makes none; these are built by hand.
TEST(Executor, AShapedOpOfAFormWithoutABodyHasNoHandler) {
  auto l = load_snippet("start: add eax, ebx\n jz start\n ret");
  const Insn& add = *l.executor->insn_at(l.program->origin());
  Insn other_form = add;
  other_form.form = Form::Other;
  EXPECT_EQ(handler_for(other_form), nullptr);
  Insn mixed_sizes = add;
  mixed_sizes.operands[1].size = 2;
  EXPECT_EQ(handler_for(mixed_sizes), nullptr);
  Insn no_condition = *l.executor->insn_at(add.addr + add.length);
  ASSERT_EQ(no_condition.op, Op::Jcc);
  no_condition.cond = Cond::None;
  EXPECT_EQ(handler_for(no_condition), nullptr);
}

}  // namespace
}  // namespace p5
