#include "decode/program.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "support/nasm_snippet.h"

namespace p5 {
namespace {

// Assembles text as a file of its own, for the cases that must fail.
std::variant<Program, Diag> assemble_text(const std::string& text) {
  char path[] = "/tmp/p5sim-bad-XXXXXX.asm";
  const int fd = mkstemps(path, 4);
  if (fd < 0) return Diag{"", 0, "mkstemps failed", {}};
  close(fd);
  { std::ofstream(path) << text; }
  auto r = assemble(path);
  std::remove(path);
  return r;
}

const Program::Section* section(const Program& p, const std::string& name) {
  for (const auto& s : p.sections())
    if (s.name == name) return &s;
  return nullptr;
}

uint32_t dword_at(const Program& p, Addr a) {
  const auto* b = p.image().data() + (a - p.origin());
  return b[0] | b[1] << 8 | b[2] << 16 | static_cast<uint32_t>(b[3]) << 24;
}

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
  Program p = test::assemble_snippet("%macro two 0\n  nop\n  nop\n%endmacro\nstart:\n  two\n  ret");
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

// The review's sect.asm: data first in the source, code after it.
TEST(Program, SectionDataIsLaidOutAfterTheCode) {
  Program p =
      test::assemble_snippet("section .data\nx: dd 5\nsection .text\nstart: mov eax,[x]\n ret");
  ASSERT_EQ(p.sections().size(), 2u);
  EXPECT_EQ(p.sections()[0].name, ".text");
  EXPECT_EQ(p.sections()[0].start, kLoadAddress);
  EXPECT_EQ(p.symbol("start"), kLoadAddress);
  const Program::Section* data = section(p, ".data");
  ASSERT_NE(data, nullptr);
  EXPECT_GE(data->start, kLoadAddress + 6);
  EXPECT_EQ(p.symbol("x"), data->start);
  EXPECT_EQ(dword_at(p, data->start), 5u);
  EXPECT_EQ(dword_at(p, kLoadAddress + 1), data->start);  // mov eax, [x] refers to it
  EXPECT_EQ(p.line_at(kLoadAddress), 4);
  EXPECT_EQ(p.line_at(kLoadAddress + 5), 5);
  EXPECT_EQ(p.line_at(data->start), 2);
}

// The review's bss.asm: reserved space is a nobits section after the image, not in it.
TEST(Program, BssIsANobitsSectionPastTheImage) {
  Program p =
      test::assemble_snippet("start: mov eax,[x]\n ret\nsection .bss\nx: resd 1\ny: resb 100");
  const Program::Section* bss = section(p, ".bss");
  ASSERT_NE(bss, nullptr);
  EXPECT_TRUE(bss->nobits);
  EXPECT_EQ(bss->length, 104u);
  EXPECT_GE(bss->start, p.end());
  EXPECT_EQ(p.memory_end(), bss->end());
  EXPECT_EQ(p.symbol("x"), bss->start);
  EXPECT_EQ(p.symbol("y"), bss->start + 4);
  EXPECT_EQ(p.image().size(), 6u);
  EXPECT_EQ(p.line_at(bss->start), 0);
}

TEST(Program, RodataAndNamedSectionsFollowTheCodeInSourceOrder) {
  Program p =
      test::assemble_snippet("section .rodata\nmsg: db 'hi', 0\nsection tables\ntab: dd 1, 2\n"
                             "section .text\nstart: mov eax, [tab+4]\n ret");
  ASSERT_EQ(p.sections().size(), 3u);
  EXPECT_EQ(p.sections()[0].name, ".text");
  EXPECT_EQ(p.sections()[1].name, ".rodata");
  EXPECT_EQ(p.sections()[2].name, "tables");
  EXPECT_EQ(p.symbol("msg"), p.sections()[1].start);
  EXPECT_EQ(dword_at(p, *p.symbol("tab") + 4), 2u);
  EXPECT_EQ(p.line_at(*p.symbol("tab")), 4);
}

// Code in three sections, one switched to by a macro (`section %1` in the listing) and one
// through a %define'd name: each row's bytes find its section.
TEST(Program, CodeInEverySectionMapsToItsLine) {
  Program p = test::assemble_snippet("%macro in 1\nsection %1\n%endmacro\n%define MORE more\n"
                                     "start: call helper\n  call tail\n  ret\n"  // lines 5-7
                                     "in code2\nhelper: mov eax, 1\n  ret\n"     // lines 8-10
                                     "section MORE\ntail: mov ebx, 2\n  ret");   // lines 11-13
  const Addr helper = *p.symbol("helper"), tail = *p.symbol("tail");
  EXPECT_EQ(section(p, "code2")->start, helper);
  EXPECT_EQ(section(p, "more")->start, tail);
  EXPECT_EQ(p.line_at(kLoadAddress + 5), 6);
  EXPECT_EQ(p.line_at(helper), 9);
  EXPECT_EQ(p.line_at(helper + 5), 10);
  EXPECT_EQ(p.line_at(tail), 12);
  EXPECT_EQ(p.line_at(tail + 5), 13);
}

// The alignment padding between sections belongs to no statement.
TEST(Program, StatementsEndWhereTheirSectionEnds) {
  Program p = test::assemble_snippet("start: ret\nsection .data\nx: dd 1");
  ASSERT_EQ(p.line_starts().size(), 2u);
  EXPECT_EQ(p.line_starts()[0].end, kLoadAddress + 1);
  EXPECT_EQ(p.line_at(kLoadAddress + 1), 0);
  EXPECT_EQ(p.line_at(*p.symbol("x")), 3);
}

TEST(Program, StrucAndAbsoluteLeaveTheSectionAsItWas) {
  Program p = test::assemble_snippet(
      "struc pt\n .x: resd 1\n .y: resd 1\nendstruc\nstart: mov eax, pt.y\n ret");
  EXPECT_EQ(p.symbol("start"), kLoadAddress);
  EXPECT_FALSE(p.symbol("pt.y").has_value());  // a struc field is a number, not an address
  EXPECT_EQ(p.line_at(kLoadAddress), 5);
  EXPECT_EQ(p.line_at(kLoadAddress + 5), 6);
}

TEST(Program, BitsOtherThan32IsAnErrorAtItsLine) {
  for (const char* text : {"start: nop\nbits 16\nret\n", "start: nop\nBITS 64\nret\n",
                           "start: nop\n[bits 16]\nret\n", "start: nop\nuse64\nret\n"}) {
    auto r = assemble_text(text);
    ASSERT_TRUE(std::holds_alternative<Diag>(r)) << text;
    EXPECT_EQ(std::get<Diag>(r).line, 2) << text;
    EXPECT_NE(std::get<Diag>(r).message.find("32-bit code only"), std::string::npos) << text;
  }
  EXPECT_TRUE(std::holds_alternative<Program>(assemble_text("bits 32\nstart: ret\n")));
}

// The review's U2 example: the second error is an error of line 3, not a note of line 2.
TEST(Program, EveryNasmErrorIsAnErrorOfItsOwnLine) {
  auto r = assemble_text("start: mov eax, 1\n  foo eax\n  mov ebx, [ecx+edx*3]\n  ret\n");
  ASSERT_TRUE(std::holds_alternative<Diag>(r));
  const Diag& d = std::get<Diag>(r);
  EXPECT_EQ(d.line, 2);
  EXPECT_TRUE(d.notes.empty());
  ASSERT_EQ(d.more.size(), 1u);
  EXPECT_EQ(d.more[0].line, 3);
  const std::string text = d.format();
  EXPECT_NE(text.find(":2: error: parser: instruction expected\n"), std::string::npos) << text;
  EXPECT_NE(text.find(":3: error: invalid 32-bit effective address\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("note:"), std::string::npos) << text;
}

TEST(Program, ADirectoryIsNotASourceFile) {
  auto r = assemble("/tmp");
  ASSERT_TRUE(std::holds_alternative<Diag>(r));
  EXPECT_NE(std::get<Diag>(r).message.find("is a directory"), std::string::npos);
}

TEST(Program, VstartSectionsAreAnError) {
  auto r = assemble_text("start: ret\nsection ov vstart=0x100000\nnop\n");
  ASSERT_TRUE(std::holds_alternative<Diag>(r));
  EXPECT_NE(std::get<Diag>(r).message.find("vstart"), std::string::npos);
}

TEST(Program, TheNasmFolderIsRemovedAfterAnError) {
  namespace fs = std::filesystem;
  const fs::path tmp = fs::temp_directory_path() / "p5sim-program-test-XXXXXX";
  std::string dir = tmp.string();
  ASSERT_NE(mkdtemp(dir.data()), nullptr);
  const char* old = std::getenv("TMPDIR");
  const std::string saved = old ? old : "";
  setenv("TMPDIR", dir.c_str(), 1);
  auto failed = assemble_text("start: frobnicate\n");
  auto assembled = assemble_text("start: ret\nsection .data\nx: dd 1\n");
  if (old)
    setenv("TMPDIR", saved.c_str(), 1);
  else
    unsetenv("TMPDIR");
  EXPECT_TRUE(std::holds_alternative<Diag>(failed));
  EXPECT_TRUE(std::holds_alternative<Program>(assembled));
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST(Program, MissingFileIsADiag) {
  auto r = assemble("/nonexistent/x.asm");
  ASSERT_TRUE(std::holds_alternative<Diag>(r));
  EXPECT_EQ(std::get<Diag>(r).message, "no such file");
}

}  // namespace
}  // namespace p5
