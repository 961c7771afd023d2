// The decoder's record of each instruction, and each correction of Capstone 4.0.2.
#include "decode/decoder.h"

#include <gtest/gtest.h>

#include <vector>

namespace p5 {
namespace {

Insn decode(std::vector<uint8_t> bytes, Addr addr = 0x400000) {
  static Decoder d;
  return d.decode(addr, bytes);
}

RegSet r(Gpr g) { return RegSet::of(reg32(g)); }
RegSet lane(Gpr g, Lane l) { return RegSet::of({static_cast<uint8_t>(g), l}); }
FlagSet f(uint32_t bits) { return FlagSet(bits); }

TEST(Decoder, AddRegRegReadsBothWritesDestinationAndArithmeticFlags) {
  Insn in = decode({0x01, 0xD8});  // add eax, ebx
  EXPECT_EQ(in.op, Op::Add);
  EXPECT_EQ(in.form, Form::RR);
  EXPECT_EQ(in.length, 2);
  EXPECT_EQ(in.regs_read, r(Gpr::Eax) | r(Gpr::Ebx));
  EXPECT_EQ(in.regs_written, r(Gpr::Eax));
  EXPECT_EQ(in.flags_written, f(eflags::kArith));
  EXPECT_TRUE(in.flags_read.empty());
}

TEST(Decoder, MemoryOperandRecordsBaseIndexScaleDisplacementAndAddressRegisters) {
  Insn in = decode({0x8B, 0x44, 0xB3, 0x10});  // mov eax, [ebx+esi*4+0x10]
  ASSERT_EQ(in.operand(1).kind, OperandKind::Mem);
  EXPECT_EQ(in.operand(1).mem.base, static_cast<uint8_t>(Gpr::Ebx));
  EXPECT_EQ(in.operand(1).mem.index, static_cast<uint8_t>(Gpr::Esi));
  EXPECT_EQ(in.operand(1).mem.scale, 4);
  EXPECT_EQ(in.operand(1).mem.disp, 0x10);
  EXPECT_EQ(in.operand(1).size, 4);
  EXPECT_EQ(in.addr_regs, r(Gpr::Ebx) | r(Gpr::Esi));
  EXPECT_TRUE(in.reads_memory);
  EXPECT_FALSE(in.writes_memory);
  EXPECT_EQ(in.form, Form::RM);
}

TEST(Decoder, PartialRegistersAreDistinctLanes) {
  Insn in = decode({0x88, 0xE8});  // mov al, ch
  EXPECT_EQ(in.regs_read, lane(Gpr::Ecx, Lane::High8));
  EXPECT_EQ(in.regs_written, lane(Gpr::Eax, Lane::Low8));
  EXPECT_FALSE(lane(Gpr::Eax, Lane::Low8).intersects(lane(Gpr::Eax, Lane::High8)));
  EXPECT_TRUE(lane(Gpr::Eax, Lane::Low8).whole().intersects(lane(Gpr::Eax, Lane::High8)));
}

// Capstone 4.0.2 omits CF from ADC/SBB's flags read.
TEST(DecoderFixups, AdcAndSbbReadCarry) {
  EXPECT_EQ(decode({0x11, 0xD8}).flags_read, f(eflags::CF));  // adc eax, ebx
  EXPECT_EQ(decode({0x19, 0xD8}).flags_read, f(eflags::CF));  // sbb eax, ebx
}

// Capstone 4.0.2 reports no flags read for RCL/RCR/CMC.
TEST(DecoderFixups, RotateThroughCarryAndCmcReadCarry) {
  EXPECT_EQ(decode({0xD1, 0xD0}).flags_read, f(eflags::CF));  // rcl eax, 1
  EXPECT_EQ(decode({0xD1, 0xD8}).flags_read, f(eflags::CF));  // rcr eax, 1
  EXPECT_EQ(decode({0xF5}).flags_read, f(eflags::CF));        // cmc
}

// Capstone 4.0.2 marks LEA's memory operand as read; LEA touches no memory.
TEST(DecoderFixups, LeaReadsNoMemoryButUsesAddressRegisters) {
  Insn in = decode({0x8D, 0x04, 0x4B});  // lea eax, [ebx+ecx*2]
  EXPECT_EQ(in.op, Op::Lea);
  EXPECT_FALSE(in.reads_memory);
  EXPECT_EQ(in.addr_regs, r(Gpr::Ebx) | r(Gpr::Ecx));
  EXPECT_EQ(in.regs_written, r(Gpr::Eax));
}

// Capstone 4.0.2 leaves LOOP out of the jump group.
TEST(DecoderFixups, LoopIsABranchThatReadsAndWritesEcx) {
  Insn in = decode({0xE2, 0xFE});  // loop $
  EXPECT_TRUE(in.is_branch);
  EXPECT_FALSE(in.is_indirect);
  EXPECT_EQ(in.branch_target, 0x400000u);
  EXPECT_EQ(in.regs_read, r(Gpr::Ecx));
  EXPECT_EQ(in.regs_written, r(Gpr::Ecx));
}

// Capstone 4.0.2 decodes 66 F3 AB as "rep stosd"; the CPU stores words.
TEST(DecoderFixups, OperandSizePrefixBeforeRepMakesStosWord) {
  Insn in = decode({0x66, 0xF3, 0xAB});
  EXPECT_EQ(in.op, Op::Stos);
  EXPECT_EQ(in.op_size, 2);
  EXPECT_EQ(in.rep, Rep::Rep);
  EXPECT_EQ(in.prefix_count, 2);
  EXPECT_TRUE(in.regs_read.intersects(r(Gpr::Ecx)));
  // Stores AX, not EAX.
  EXPECT_EQ(in.regs_read & r(Gpr::Eax), lane(Gpr::Eax, Lane::Word));
}

// XADD writes both operands; CMPXCHG reads and writes the accumulator implicitly.
TEST(DecoderFixups, XaddWritesBothOperandsAndCmpxchgUsesTheAccumulator) {
  Insn x = decode({0x0F, 0xC1, 0xD8});  // xadd eax, ebx
  EXPECT_EQ(x.regs_written, r(Gpr::Eax) | r(Gpr::Ebx));
  EXPECT_EQ(x.regs_read, r(Gpr::Eax) | r(Gpr::Ebx));
  Insn c = decode({0x0F, 0xB1, 0xD9});  // cmpxchg ecx, ebx
  EXPECT_EQ(c.regs_read, r(Gpr::Ecx) | r(Gpr::Ebx) | r(Gpr::Eax));
  EXPECT_EQ(c.regs_written, r(Gpr::Ecx) | r(Gpr::Eax));
}

TEST(DecoderFixups, PrefixesAreCountedFromTheRawBytes) {
  // Two segment overrides: Capstone keeps one per group.
  Insn in = decode({0x2E, 0x3E, 0x8B, 0x03});  // mov eax, ds:[ebx]
  EXPECT_EQ(in.prefix_count, 2);
  EXPECT_EQ(in.op, Op::Mov);
}

TEST(Decoder, MulWritesTheAccumulatorPairBySize) {
  Insn m8 = decode({0xF6, 0xE3});  // mul bl: AX = AL * BL
  EXPECT_EQ(m8.regs_read, lane(Gpr::Eax, Lane::Low8) | lane(Gpr::Ebx, Lane::Low8));
  EXPECT_EQ(m8.regs_written, lane(Gpr::Eax, Lane::Word));
  Insn m32 = decode({0xF7, 0xE3});  // mul ebx: EDX:EAX = EAX * EBX
  EXPECT_EQ(m32.regs_written, r(Gpr::Eax) | r(Gpr::Edx));
}

TEST(Decoder, ShiftFormsDistinguishByOneByImmediateAndByCl) {
  EXPECT_EQ(decode({0xD1, 0xE0}).form, Form::RBy1);      // shl eax, 1
  EXPECT_EQ(decode({0xC1, 0xE0, 0x03}).form, Form::RI);  // shl eax, 3
  EXPECT_EQ(decode({0xD3, 0xE0}).form, Form::RCl);       // shl eax, cl
  EXPECT_EQ(decode({0xD3, 0xE0}).regs_read, r(Gpr::Eax) | lane(Gpr::Ecx, Lane::Low8));
}

TEST(Decoder, ConditionalJumpReadsTheFlagsOfItsCondition) {
  Insn in = decode({0x7E, 0x10});  // jle
  EXPECT_EQ(in.op, Op::Jcc);
  EXPECT_EQ(in.cond, Cond::LE);
  EXPECT_EQ(in.flags_read, f(eflags::ZF | eflags::SF | eflags::OF));
  EXPECT_EQ(in.branch_target, 0x400012u);
  EXPECT_EQ(in.form, Form::Rel);
}

TEST(Decoder, NearJccHasTheTwoByteOpcodeMap) {
  Insn in = decode({0x0F, 0x85, 0x00, 0x01, 0x00, 0x00});  // jne near
  EXPECT_TRUE(in.has_0f);
  EXPECT_EQ(in.prefix_count, 0);
  EXPECT_EQ(in.branch_target, 0x400106u);
}

TEST(Decoder, IndirectCallIsMarkedIndirect) {
  Insn in = decode({0xFF, 0xD0});  // call eax
  EXPECT_TRUE(in.is_branch);
  EXPECT_TRUE(in.is_indirect);
  EXPECT_TRUE(in.writes_memory);
  EXPECT_TRUE(in.regs_read.intersects(r(Gpr::Esp)));
}

TEST(Decoder, InstructionsThePentiumLacksAreUnsupportedWithTheirText) {
  Insn cmov = decode({0x0F, 0x44, 0xC3});  // cmove eax, ebx (P6)
  EXPECT_EQ(cmov.op, Op::Unsupported);
  EXPECT_EQ(cmov.text, "cmove eax, ebx");
  Insn nop = decode({0x0F, 0x1F, 0x00});  // nop dword [eax] (P6)
  EXPECT_EQ(nop.op, Op::Unsupported);
  Insn sse = decode({0xF2, 0x0F, 0x10, 0xC1});  // movsd xmm0, xmm1
  EXPECT_EQ(sse.op, Op::Unsupported);
}

// Review finding U8: the 16-bit addressing message only where 67h changes an address.
TEST(Decoder, AddressSizePrefixWithoutAMemoryOperandChangesNothing) {
  for (const auto& bytes : {std::vector<uint8_t>{0x67, 0x0D, 1, 0, 0, 0},  // or eax, 1
                            std::vector<uint8_t>{0x67, 0x96},              // xchg eax, esi
                            std::vector<uint8_t>{0x67, 0x50}}) {           // push eax
    Insn in = decode(bytes);
    EXPECT_TRUE(in.executable()) << in.text << ": " << in.problem;
    EXPECT_EQ(in.prefix_count, 1) << in.text;
  }
}

TEST(Decoder, AddressSizePrefixWithAMemoryOperandIsUnsupportedSixteenBitAddressing) {
  Insn in = decode({0x67, 0x8B, 0x07});  // mov eax, [bx]
  EXPECT_EQ(in.op, Op::Unsupported);
  EXPECT_EQ(in.problem, "16-bit addressing (67h prefix) is not modelled");
  EXPECT_EQ(decode({0x67, 0xAC}).op, Op::Unsupported);  // lodsb from [si]
}

TEST(Decoder, AddressSizePrefixOnLoopOrJecxzCountsInCxAndIsUnsupported) {
  for (const auto& bytes :
       {std::vector<uint8_t>{0x67, 0xE2, 0xFD}, std::vector<uint8_t>{0x67, 0xE3, 0xFD}}) {
    Insn in = decode(bytes);
    EXPECT_EQ(in.op, Op::Unsupported) << in.text;
    EXPECT_EQ(in.problem, "with the 67h prefix it counts in CX, which is not modelled");
  }
}

TEST(Decoder, BytesThatDoNotDecodeAreInvalid) {
  Insn bad = decode({0x66});  // a lone prefix
  EXPECT_EQ(bad.op, Op::Invalid);
  EXPECT_FALSE(bad.problem.empty());
}

// The traits are constexpr, for the timing units: the conditional branches are the ones
// whose misprediction costs U 3 / V 4 clocks (P5-TIMING 8), not JMP, CALL or RET.
static_assert(has_trait(Op::Jcc, OpTrait::CondBranch) &&
              has_trait(Op::Loopne, OpTrait::CondBranch) &&
              has_trait(Op::Jecxz, OpTrait::CondBranch));
static_assert(!has_trait(Op::Jmp, OpTrait::CondBranch) && !has_trait(Op::Ret, OpTrait::CondBranch));
static_assert(!has_trait(Op::Unsupported, OpTrait::Branch) &&
              !has_trait(Op::Invalid, OpTrait::Branch));

TEST(Decoder, StringAndXlatAddressMemoryWithTheirImplicitRegisters) {
  const Insn lods = decode({0xAC});  // lodsb
  EXPECT_EQ(lods.addr_regs, RegSet::of(reg32(Gpr::Esi)));
  EXPECT_TRUE(lods.reads_memory);
  EXPECT_FALSE(lods.writes_memory);
  const Insn stos = decode({0xAB});  // stosd
  EXPECT_EQ(stos.addr_regs, RegSet::of(reg32(Gpr::Edi)));
  EXPECT_TRUE(stos.writes_memory);
  const Insn xlat = decode({0xD7});
  EXPECT_EQ(xlat.addr_regs, RegSet::of(reg32(Gpr::Ebx)) | RegSet::of({0, Lane::Low8}));
}

}  // namespace
}  // namespace p5
