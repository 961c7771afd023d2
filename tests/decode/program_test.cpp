#include "decode/program.h"

#include <gtest/gtest.h>

#include "support/nasm_snippet.h"

namespace p5 {
namespace {

TEST(Program, LabelsResolveToAddressesAtTheLoadAddress) {
  Program p = test::assemble_snippet("nop\nstart: mov eax, 1\n.loop: dec eax\n jnz .loop\n ret");
  EXPECT_EQ(p.origin(), kLoadAddress);
  EXPECT_EQ(p.symbol("start"), kLoadAddress + 1);
  EXPECT_EQ(p.symbol("start.loop"), kLoadAddress + 6);
  EXPECT_FALSE(p.symbol("missing").has_value());
}

TEST(Program, EveryAddressMapsBackToItsSourceLine) {
  Program p = test::assemble_snippet("start:\n  mov eax, 1\n\n  add eax, ebx\n  ret");
  EXPECT_EQ(p.line_at(kLoadAddress), 2);
  EXPECT_EQ(p.line_at(kLoadAddress + 4), 2);  // inside the 5-byte mov
  EXPECT_EQ(p.line_at(kLoadAddress + 5), 4);
  EXPECT_EQ(p.line_at(kLoadAddress + 7), 5);
  EXPECT_EQ(p.source_line(4), "add eax, ebx");
  EXPECT_EQ(p.line_at(kLoadAddress + 100), 0);
}

TEST(Program, LongInstructionsAreOneStatementOverSeveralListingRows) {
  // 10 bytes: NASM's listing shows them on two rows, the first ending in '-'.
  Program p = test::assemble_snippet("start:\n  mov dword [0x620000], 0x600000\n  ret");
  ASSERT_EQ(p.line_starts().size(), 2u);
  EXPECT_EQ(p.line_starts()[0].addr, kLoadAddress);
  EXPECT_EQ(p.line_starts()[1].addr, kLoadAddress + 10);
  EXPECT_EQ(p.line_at(kLoadAddress + 9), 2);
}

TEST(Program, MacroExpansionsMapToTheInvokingLine) {
  Program p = test::assemble_snippet(
      "%macro two 0\n  nop\n  nop\n%endmacro\nstart:\n  two\n  ret");
  EXPECT_EQ(p.line_at(kLoadAddress), 6);
  EXPECT_EQ(p.line_at(kLoadAddress + 1), 6);
  EXPECT_EQ(p.line_at(kLoadAddress + 2), 7);
}

TEST(Program, NasmErrorsComeBackWithFileAndLine) {
  char path[] = "/tmp/p5sim-bad-XXXXXX.asm";
  int fd = mkstemps(path, 4);
  ASSERT_GE(fd, 0);
  const char text[] = "start:\n  mov eax, 1\n  frobnicate eax\n";
  ASSERT_EQ(write(fd, text, sizeof text - 1), static_cast<ssize_t>(sizeof text - 1));
  close(fd);
  auto r = assemble(path);
  std::remove(path);
  ASSERT_TRUE(std::holds_alternative<Diag>(r));
  const Diag& d = std::get<Diag>(r);
  EXPECT_EQ(d.file, path);
  EXPECT_EQ(d.line, 3);
  EXPECT_NE(d.format().find(":3: error:"), std::string::npos) << d.format();
}

TEST(Program, MissingFileIsADiag) {
  auto r = assemble("/nonexistent/x.asm");
  ASSERT_TRUE(std::holds_alternative<Diag>(r));
  EXPECT_EQ(std::get<Diag>(r).message, "no such file");
}

}  // namespace
}  // namespace p5
