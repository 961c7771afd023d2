#pragma once
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/diag.h"
#include "decode/program.h"

namespace p5 {

// The languages p5sim reads, by a file's extension: .asm and .nasm (and any other) NASM,
// .s GNU as (AT&T syntax unless the file says .intel_syntax), .S the C preprocessor then
// GNU as, .c C compiled by GCC for the Pentium.
enum class SourceLanguage { Nasm, GnuAs, PreprocessedGnuAs, C };
SourceLanguage source_language(const std::string& path);
// What starts a line comment in the language: ";" for NASM, "#" for GNU as, "//" for C.
std::string_view line_comment(SourceLanguage language);

struct BuildOptions {
  std::vector<std::string> include_dirs;  // -I: searched by %include, #include and .include
  std::vector<std::string> defines;       // -D NAME[=VALUE]: NASM's and the C preprocessor's
  // GCC's options for a .c file; p5sim adds what a freestanding image at a fixed address
  // needs (no PIC, no unwind tables, no stack protector, no CET) and -g for the lines.
  std::string cflags = "-m32 -march=pentium -O2 -ffreestanding";
};

// The program of a source file in any of the languages: NASM assembles it (assemble()); GNU
// as or GCC makes an object, which ld links at `origin` (code, then read-only data, data
// and bss), and the program's lines come from the object's line information. A tool's
// error is a Diag at the file and line it names.
std::variant<Program, Diag> build_program(const std::string& path, const BuildOptions& options = {},
                                          Addr origin = kLoadAddress);
// Several files as one program: each made an object (NASM's as ELF, with its line
// information), all linked at `origin` in the order given; every global symbol of each
// is a label of the program. Undefined and duplicate symbols are ld's errors, at the file
// and line it names. One NASM file alone is assembled as above.
std::variant<Program, Diag> build_program(const std::vector<std::string>& paths,
                                          const BuildOptions& options = {},
                                          Addr origin = kLoadAddress);

// The readers behind build_program, apart for tests and fuzzing.
// A tool's stderr as a Diag: "file:line[:column]: error: message" (GCC), "file:line:
// Error: message" (GNU as), "file:line: undefined reference to `x'" (ld); the other lines
// are notes, the later errors in `more`.
Diag parse_tool_errors(const std::string& tool, const std::string& path, const std::string& text);
// A linked 32-bit ELF file: its allocated sections in address order, the image of their
// bytes from `origin` (at most kMaxLinkedImage), and its defined symbols; else the problem.
struct LinkedImage {
  std::vector<uint8_t> image;
  std::vector<Program::Section> sections;
  std::map<std::string, Addr> symbols;
};
inline constexpr uint32_t kMaxLinkedImage = 64u << 20;
std::variant<LinkedImage, std::string> read_linked_image(const std::string& elf, Addr origin);
// `objdump --dwarf=decodedline` output as the line starts of `path`'s lines, ascending.
std::vector<Program::LineStart> parse_decoded_lines(const std::string& text,
                                                    const std::vector<std::string>& paths);

}  // namespace p5
