// Sources other than NASM: GNU as (AT&T and Intel syntax), the C preprocessor, C through
// GCC; each linked at the load address with its lines, symbols and sections, and its
// tools' errors at their file and line.
#include "decode/front_end.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "driver/run_session.h"

namespace p5 {
namespace {

namespace fs = std::filesystem;

// A source file of its own under a fresh folder, removed with the object.
class SourceFile {
 public:
  SourceFile(const std::string& name, const std::string& text) {
    char dir[] = "/tmp/p5sim-front-XXXXXX";
    dir_ = mkdtemp(dir) ? dir : "";
    path_ = (fs::path(dir_) / name).string();
    std::ofstream(path_) << text;
  }
  ~SourceFile() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const std::string& path() const { return path_; }
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_, path_;
};

Program built(const std::string& path, const BuildOptions& o = {}) {
  auto r = build_program(path, o);
  if (auto* d = std::get_if<Diag>(&r)) ADD_FAILURE() << d->format();
  return std::holds_alternative<Program>(r) ? std::get<Program>(std::move(r))
                                            : Program("", 0, {}, {}, {}, {}, {});
}

Diag failure(const std::string& path, const BuildOptions& o = {}) {
  auto r = build_program(path, o);
  EXPECT_TRUE(std::holds_alternative<Diag>(r)) << path << " built";
  return std::holds_alternative<Diag>(r) ? std::get<Diag>(r) : Diag{};
}

// Runs the file from `start` to its return; the dword at `symbol` then.
uint64_t run_and_read(const std::string& path, const std::string& symbol) {
  RunOptions o;
  o.file = path;
  auto created = RunSession::create(o);
  if (auto* d = std::get_if<Diag>(&created)) {
    ADD_FAILURE() << d->format();
    return 0;
  }
  RunSession& s = *std::get<std::unique_ptr<RunSession>>(created);
  const Step last = s.run();
  EXPECT_EQ(last.stop, StopReason::Returned);
  uint64_t v = 0;
  EXPECT_TRUE(s.memory().read(*s.program().symbol(symbol), 4, v));
  return v;
}

// The first address whose source line is `line`.
std::optional<Addr> address_of_line(const Program& p, int line) {
  for (const auto& l : p.line_starts())
    if (l.line == line) return l.addr;
  return std::nullopt;
}

constexpr const char* kSum = "// A table's sum.\n"
                             "int table[64];\n"
                             "int result;\n"
                             "__attribute__((noinline)) int sum(const int *a, int n) {\n"
                             "  int s = 0;\n"
                             "  for (int i = 0; i < n; ++i) s += a[i];\n"
                             "  return s;\n"
                             "}\n"
                             "void start(void) { result = sum(table, 64); }\n";

TEST(FrontEnd, TheLanguageFollowsTheExtension) {
  EXPECT_EQ(source_language("a.asm"), SourceLanguage::Nasm);
  EXPECT_EQ(source_language("a.nasm"), SourceLanguage::Nasm);
  EXPECT_EQ(source_language("a.s"), SourceLanguage::GnuAs);
  EXPECT_EQ(source_language("a.S"), SourceLanguage::PreprocessedGnuAs);
  EXPECT_EQ(source_language("a.c"), SourceLanguage::C);
  EXPECT_EQ(line_comment(SourceLanguage::GnuAs), "#");
  EXPECT_EQ(line_comment(SourceLanguage::C), "//");
}

TEST(FrontEnd, ACFileIsCompiledForThePentiumAndLinkedAtTheLoadAddress) {
  const SourceFile src("sum.c", kSum);
  const Program p = built(src.path());
  ASSERT_TRUE(p.symbol("sum") && p.symbol("start") && p.symbol("table") && p.symbol("result"));
  EXPECT_EQ(p.origin(), kLoadAddress);
  EXPECT_GE(*p.symbol("sum"), kLoadAddress);
  // The table and the result are bss: after the code, zeroed memory outside the image.
  const auto bss = std::find_if(p.sections().begin(), p.sections().end(),
                                [](const auto& s) { return s.name == ".bss"; });
  ASSERT_NE(bss, p.sections().end());
  EXPECT_TRUE(bss->nobits);
  EXPECT_GE(*p.symbol("table"), bss->start);
  EXPECT_LE(bss->start, *p.symbol("result"));
  // The loop's addition is at line 6, and the view shows the C line beside it.
  const auto loop = address_of_line(p, 6);
  ASSERT_TRUE(loop);
  EXPECT_EQ(p.source_line(6), "for (int i = 0; i < n; ++i) s += a[i];");
  EXPECT_EQ(p.location(*loop), src.path() + ":6");
}

TEST(FrontEnd, ACFileRunsToItsResult) {
  const SourceFile src("count.c", "int result;\n"
                                  "void start(void) {\n"
                                  "  int n = 0;\n"
                                  "  for (volatile int i = 0; i < 10; ++i) n += i;\n"
                                  "  result = n;\n"
                                  "}\n");
  EXPECT_EQ(run_and_read(src.path(), "result"), 45u);
}

TEST(FrontEnd, AnAttSyntaxFileAndItsIntelTwinGiveTheSameBytes) {
  const SourceFile att("loop.s", "# The six-tick loop's shape in AT&T syntax.\n"
                                 ".globl start\n"
                                 "start:\n"
                                 "  movl $100, %ecx\n"
                                 "1: movb (%esi,%ebx), %al\n"
                                 "  addl %ebp, %edx\n"
                                 "  movb %al, (%edi)\n"
                                 "  incl %edi\n"
                                 "  decl %ecx\n"
                                 "  jnz 1b\n"
                                 "  ret\n");
  const SourceFile intel("loop.s", ".intel_syntax noprefix\n"
                                   ".globl start\n"
                                   "start:\n"
                                   "  mov ecx, 100\n"
                                   "1: mov al, [esi+ebx]\n"
                                   "  add edx, ebp\n"
                                   "  mov [edi], al\n"
                                   "  inc edi\n"
                                   "  dec ecx\n"
                                   "  jnz 1b\n"
                                   "  ret\n");
  const SourceFile nasm("loop.asm", "start: mov ecx, 100\n"
                                    ".l: mov al, [esi+ebx]\n"
                                    " add edx, ebp\n"
                                    " mov [edi], al\n"
                                    " inc edi\n"
                                    " dec ecx\n"
                                    " jnz .l\n"
                                    " ret\n");
  const Program a = built(att.path()), i = built(intel.path()), n = built(nasm.path());
  EXPECT_EQ(a.image(), n.image());
  EXPECT_EQ(i.image(), n.image());
  EXPECT_EQ(a.symbol("start"), n.symbol("start"));
  // Each instruction keeps its own line of the GNU as file.
  EXPECT_EQ(a.line_at(*a.symbol("start")), 4);
  EXPECT_EQ(a.source_line(a.line_at(*a.symbol("start") + 5)), "1: movb (%esi,%ebx), %al");
}

TEST(FrontEnd, ThePreprocessorRunsFirstForADotCapitalS) {
  const SourceFile src("def.S", "#include \"count.h\"\n"
                                ".globl start\n"
                                "start: movl $COUNT, %eax\n"
                                "  ret\n");
  fs::create_directories(fs::path(src.dir()) / "inc");
  std::ofstream(fs::path(src.dir()) / "inc" / "count.h") << "#define COUNT BASE + 1\n";
  BuildOptions o;
  o.include_dirs = {(fs::path(src.dir()) / "inc").string()};
  o.defines = {"BASE=41"};
  const Program p = built(src.path(), o);
  // mov eax, 42: b8 2a 00 00 00.
  ASSERT_GE(p.image().size(), 5u);
  EXPECT_EQ(p.image()[0], 0xB8);
  EXPECT_EQ(p.image()[1], 42);
  EXPECT_EQ(p.line_at(p.origin()), 3);
}

TEST(FrontEnd, ErrorsAreAtTheirFileAndLine) {
  const SourceFile c("bad.c", "int f(void) {\n  return 1\n}\n");
  Diag d = failure(c.path());
  EXPECT_EQ(d.file, c.path());
  EXPECT_EQ(d.line, 2);  // the statement without its ";"
  EXPECT_NE(d.message.find("expected"), std::string::npos) << d.message;

  const SourceFile s("bad.s", "start:\n  movl %eax, %ebx\n  frobnicate %eax\n");
  d = failure(s.path());
  EXPECT_EQ(d.file, s.path());
  EXPECT_EQ(d.line, 3);
  EXPECT_NE(d.message.find("frobnicate"), std::string::npos) << d.message;

  const SourceFile u("undefined.c", "int missing(void);\nvoid start(void) {\n  missing();\n}\n");
  d = failure(u.path());
  EXPECT_NE(d.message.find("undefined reference to `missing'"), std::string::npos) << d.format();
  EXPECT_EQ(d.line, 3);
}

// GNU as reads `fsub %st, %st(3)` as the instruction Intel calls FSUBR ST(3), ST(0) (the
// AT&T x87 mnemonics of the reversed forms are swapped): p5sim runs the bytes, so ST(3)
// becomes ST(0) - ST(3).
TEST(FrontEnd, TheAttReversedX87FormsRunAsTheirBytes) {
  const SourceFile src("fsub.s",
                       ".globl start\n"
                       "start:\n"
                       "  flds three\n"  // 6 bytes each: ST(3) = 3
                       "  fldz\n"        // 2
                       "  fldz\n"        // 2
                       "  flds ten\n"    // 6: ST(0) = 10
                       "  fsub %st, %st(3)\n"
                       "  fstp %st(0)\n"
                       "  fstp %st(0)\n"
                       "  fstp %st(0)\n"
                       "  fstps result\n"
                       "  ret\n"
                       ".data\n"
                       "three: .float 3\n"
                       "ten: .float 10\n"
                       "result: .float 0\n");
  const Program p = built(src.path());
  ASSERT_GE(p.image().size(), 2u);
  EXPECT_EQ(p.image()[*p.symbol("start") + 16 - p.origin()], 0xDC);
  EXPECT_EQ(p.image()[*p.symbol("start") + 17 - p.origin()], 0xE3);
  EXPECT_EQ(run_and_read(src.path(), "result"), 0x40E00000u);  // 7.0f
}

// Several files of three languages make one program: C calls a NASM routine that calls a
// GNU as one; each instruction keeps its own file and line.
TEST(FrontEnd, FilesOfSeveralLanguagesLinkIntoOneProgram) {
  const SourceFile c("outer.c", "int add3(int x);\n"
                                "int result;\n"
                                "void start(void) { result = add3(4); }\n");
  const SourceFile nasm("add3.asm", "global add3\n"
                                    "extern add1\n"
                                    "section .text\n"
                                    "add3:   mov     eax, [esp+4]\n"
                                    "        add     eax, 2\n"
                                    "        jmp     add1\n");
  const SourceFile gas("add1.s", ".globl add1\n"
                                 "add1:\n"
                                 "  incl %eax\n"
                                 "  ret\n");
  RunOptions o;
  o.file = c.path();
  o.linked_files = {nasm.path(), gas.path()};
  auto created = RunSession::create(o);
  ASSERT_TRUE(std::holds_alternative<std::unique_ptr<RunSession>>(created))
      << std::get<Diag>(created).format();
  RunSession& s = *std::get<std::unique_ptr<RunSession>>(created);
  ASSERT_EQ(s.run().stop, StopReason::Returned);
  uint64_t result = 0;
  ASSERT_TRUE(s.memory().read(*s.program().symbol("result"), 4, result));
  EXPECT_EQ(result, 7u);
  const Program& p = s.program();
  EXPECT_EQ(p.source_path(), c.path());
  EXPECT_EQ(p.location(*p.symbol("add3") + 4), nasm.path() + ":5");
  EXPECT_EQ(p.source_text_at(*p.symbol("add3") + 4), "add     eax, 2");
  EXPECT_EQ(p.location(*p.symbol("add1")), gas.path() + ":3");
  EXPECT_EQ(p.file_at(*p.symbol("start")), c.path());
}

TEST(FrontEnd, UndefinedAndDuplicateSymbolsAreErrorsAtTheirFiles) {
  const SourceFile c("caller.c", "int twice(int x);\nvoid start(void) { twice(1); }\n");
  const SourceFile one("one.asm", "global twice\ntwice: ret\n");
  const SourceFile two("two.asm", "global twice\ntwice: ret\n");
  Diag d = failure(c.path());
  EXPECT_NE(d.message.find("undefined reference to `twice'"), std::string::npos) << d.format();
  EXPECT_EQ(d.file, c.path());
  auto r = build_program(std::vector<std::string>{c.path(), one.path(), two.path()});
  ASSERT_TRUE(std::holds_alternative<Diag>(r));
  d = std::get<Diag>(r);
  EXPECT_NE(d.message.find("multiple definition of `twice'"), std::string::npos) << d.format();
  EXPECT_EQ(d.file, two.path());
  EXPECT_EQ(d.line, 2);
}

}  // namespace
}  // namespace p5
