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

}  // namespace
}  // namespace p5
