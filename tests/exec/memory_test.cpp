#include "exec/memory.h"

#include <gtest/gtest.h>

namespace p5 {
namespace {

TEST(Memory, IsLittleEndianAcrossPageBoundaries) {
  Memory m;
  ASSERT_TRUE(m.write(0x1FFE, 4, 0x11223344));
  uint64_t v = 0;
  ASSERT_TRUE(m.read(0x1FFE, 2, v));
  EXPECT_EQ(v, 0x3344u);
  ASSERT_TRUE(m.read(0x2000, 2, v));
  EXPECT_EQ(v, 0x1122u);
  ASSERT_TRUE(m.read(0x1FFE, 4, v));
  EXPECT_EQ(v, 0x11223344u);
}

TEST(Memory, SandboxReadsUnmappedMemoryAsZeroWithoutMappingIt) {
  Memory m(Memory::Mode::Sandbox);
  uint64_t v = 123;
  EXPECT_TRUE(m.read(0x12345678, 4, v));
  EXPECT_EQ(v, 0u);
  EXPECT_FALSE(m.is_mapped(0x12345678));
  EXPECT_TRUE(m.write(0x12345678, 1, 7));
  EXPECT_TRUE(m.is_mapped(0x12345678));
}

TEST(Memory, StrictModeFaultsOutsideMappedPagesAndWritesNothing) {
  Memory m(Memory::Mode::Strict);
  m.map(0x1000, 0x1000);
  uint64_t v;
  EXPECT_TRUE(m.read(0x1FFC, 4, v));
  EXPECT_FALSE(m.read(0x1FFE, 4, v));  // straddles into an unmapped page
  EXPECT_FALSE(m.write(0x1FFE, 4, 0xFFFFFFFF));
  EXPECT_TRUE(m.read(0x1FFE, 2, v));
  EXPECT_EQ(v, 0u);
  EXPECT_FALSE(m.write(0x5000, 1, 1));
}

TEST(Memory, WritesToCodePagesAreReported) {
  Memory m;
  m.write(0x400000, 4, 0);
  m.mark_decoded(0x400000);
  m.write(0x500000, 4, 1);
  EXPECT_TRUE(m.code_writes().empty());
  m.write(0x400010, 2, 1);
  ASSERT_EQ(m.code_writes().size(), 1u);
  EXPECT_EQ(m.code_writes()[0].addr, 0x400010u);
  EXPECT_EQ(m.code_writes()[0].size, 2u);
}

// By the 32-byte line: data beside the code in its page is not code, but a write that
// reaches into a line of decoded code, from the line before, is.
TEST(Memory, WritesAreCodeWritesOnlyInLinesHoldingDecodedCode) {
  Memory m;
  m.write(0x400040, 4, 0);
  m.mark_decoded(0x400040);
  m.write(0x400060, 4, 1);  // the next line
  m.write(0x40003C, 4, 1);  // the line before, to its end
  m.write(0x400FF8, 8, 1);  // the page's last line
  EXPECT_TRUE(m.code_writes().empty());
  m.write(0x40005E, 2, 1);  // the decoded line's last bytes
  m.write(0x40003E, 4, 1);  // from the line before into it
  ASSERT_EQ(m.code_writes().size(), 2u);
  EXPECT_EQ(m.code_writes()[0].addr, 0x40005Eu);
  EXPECT_EQ(m.code_writes()[1].addr, 0x40003Eu);
}

// Code is what was loaded, to the byte, and what the program wrote (exec/memory.h).
TEST(Memory, LoadedBytesAreCodeButTheZerosAfterThemAreNot) {
  Memory m;
  const uint8_t image[] = {0x90, 0x90, 0xC3};
  m.load(0x400000, image);
  EXPECT_TRUE(m.holds_code(0x400000, 3));
  EXPECT_FALSE(m.holds_code(0x400002, 2));  // the last byte and the zero after it
  EXPECT_FALSE(m.holds_code(0x400003, 1));
  EXPECT_FALSE(m.holds_code(0x12345678, 1));
  EXPECT_TRUE(m.is_loaded(0x400FFF));
  EXPECT_FALSE(m.is_loaded(0x401000));
}

TEST(Memory, BytesTheProgramWritesAfterTheImageBecomeCode) {
  Memory m;
  const uint8_t image[] = {0x90};
  m.load(0x400000, image);
  ASSERT_TRUE(m.write(0x400010, 2, 0x9090));
  EXPECT_TRUE(m.holds_code(0x400010, 2));
  EXPECT_FALSE(m.holds_code(0x400012, 1));
}

TEST(Memory, APageTheProgramWritesIntoBecomesCodeAsAWhole) {
  Memory m(Memory::Mode::Strict);
  m.map(0x7F0000, 0x1000);
  EXPECT_FALSE(m.holds_code(0x7F0000, 1));
  ASSERT_TRUE(m.write(0x7F0800, 4, 0xC3));
  EXPECT_TRUE(m.holds_code(0x7F0000, 0x1000));
  Memory sandbox;
  ASSERT_TRUE(sandbox.write(0x300000, 1, 0xC3));
  EXPECT_TRUE(sandbox.holds_code(0x300000, 0x1000));
  EXPECT_FALSE(sandbox.holds_code(0x301000, 1));
}

TEST(Memory, DataLaidOutWithWriteBlockIsNotCode) {
  Memory m;
  const uint8_t texture[] = {0x90, 0x90};
  m.write_block(0x500000, texture);
  EXPECT_FALSE(m.holds_code(0x500000, 1));
  EXPECT_FALSE(m.is_loaded(0x500000));
}

TEST(Memory, AGuardPageReportsTheFirstWriteIntoItInTheSandboxOnly) {
  Memory m;
  m.set_guard(0x7EF000);
  ASSERT_TRUE(m.write(0x7EE000, 4, 1));
  EXPECT_FALSE(m.has_events());
  ASSERT_TRUE(m.write(0x7EFFFC, 4, 1));
  ASSERT_TRUE(m.has_events());
  EXPECT_EQ(m.guard_write(), 0x7EFFFCu);
  m.clear_events();
  m.clear_guard(0x7EF000);
  ASSERT_TRUE(m.write(0x7EFFF8, 4, 1));
  EXPECT_FALSE(m.has_events());
  Memory strict(Memory::Mode::Strict);
  strict.set_guard(0x7EF000);
  EXPECT_FALSE(strict.write(0x7EFFFC, 4, 1));  // unmapped: the write faults instead
}

TEST(Memory, TheSandboxAllocatesAtMostItsPageLimitForWrites) {
  Memory m;
  m.set_page_limit(300);
  m.map(0x7F0000, 0x10000);  // mapped pages do not count
  for (uint32_t p = 0; p < 300; ++p)
    ASSERT_TRUE(m.write(0x10000000 + p * Memory::kPageSize, 1, 1)) << p;
  EXPECT_FALSE(m.out_of_pages());
  EXPECT_TRUE(m.write(0x10000000, 4, 2));  // an allocated page
  EXPECT_TRUE(m.write(0x7F0000, 4, 2));
  EXPECT_FALSE(m.write(0x0FFFFFFE, 4, 3));  // straddles into an allocated page: no write
  EXPECT_TRUE(m.out_of_pages());
  uint64_t v = 0;
  ASSERT_TRUE(m.read(0x10000000, 1, v));
  EXPECT_EQ(v, 2u);
}

}  // namespace
}  // namespace p5
