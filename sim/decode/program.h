#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/diag.h"
#include "core/types.h"

namespace p5 {

// An assembled source file: the flat image, its sections, its labels and the address -> line
// map. NASM's bin format lays the sections out: .text first, then the other sections with
// contents in the order of the source, then the nobits ones (.bss), which are not in the
// image but zeroed memory after it.
class Program {
 public:
  struct LineStart {
    Addr addr;
    int line;           // 1-based line of its source file
    Addr end;           // past the statement's last byte: the next statement, or its section's end
    uint16_t file = 0;  // index into files(): 0 is the program's first file
  };
  // A source file of the program and its text, a line each.
  struct SourceFile {
    std::string path;
    std::vector<std::string> text;
  };
  struct Section {
    std::string name;
    Addr start;
    uint32_t length;
    bool nobits;  // reserved space only (.bss): zeroed memory, not in the image
    Addr end() const { return start + length; }
  };

  Program(std::string source_path, Addr origin, std::vector<uint8_t> image,
          std::vector<Section> sections, std::map<std::string, Addr> symbols,
          std::vector<LineStart> lines, std::vector<std::string> source_text);
  // A program of several source files linked together; files[0] is the one it is named by.
  Program(std::vector<SourceFile> files, Addr origin, std::vector<uint8_t> image,
          std::vector<Section> sections, std::map<std::string, Addr> symbols,
          std::vector<LineStart> lines);

  // The first source file's path: the program's name in messages about it as a whole.
  const std::string& source_path() const { return files_.front().path; }
  const std::vector<SourceFile>& files() const { return files_; }
  Addr origin() const { return origin_; }
  const std::vector<uint8_t>& image() const { return image_; }
  Addr end() const { return origin_ + static_cast<Addr>(image_.size()); }
  bool contains(Addr a) const { return a >= origin_ && a < end(); }
  // In address order; empty sections left out.
  const std::vector<Section>& sections() const { return sections_; }
  // Past the last byte of the image and of the nobits sections.
  Addr memory_end() const;
  const std::map<std::string, Addr>& symbols() const { return symbols_; }
  std::optional<Addr> symbol(const std::string& name) const;
  // Source line of the statement that covers addr (in file_at(addr)); 0 outside every
  // statement.
  int line_at(Addr addr) const;
  // The file of the statement that covers addr; the first file outside every statement.
  const std::string& file_at(Addr addr) const;
  // That statement's line, trimmed; empty outside every statement.
  std::string source_text_at(Addr addr) const;
  int line_count() const { return static_cast<int>(files_.front().text.size()); }
  // Text of a 1-based line of the first source file, trimmed; empty when out of range.
  std::string source_line(int line) const;
  // Where each listing line with code or data starts, ascending.
  const std::vector<LineStart>& line_starts() const { return lines_; }
  // "file:line" for an address, for diagnostics.
  std::string location(Addr addr) const;

 private:
  const LineStart* statement_at(Addr addr) const;

  std::vector<SourceFile> files_;
  Addr origin_;
  std::vector<uint8_t> image_;
  std::vector<Section> sections_;
  std::map<std::string, Addr> symbols_;
  std::vector<LineStart> lines_;  // ascending addresses
};

// Reads NASM's outputs for a source assembled at origin (see assemble()).
std::variant<Program, Diag> load_nasm_output(const std::string& source_path, Addr origin,
                                             const std::string& bin_path,
                                             const std::string& map_path,
                                             const std::string& listing_path);

// Assembles a source file with NASM as 32-bit flat code at origin. The file must not set
// its own origin or BITS; p5sim does (as if it began with `bits 32` and `org origin`).
// NASM errors come back as a Diag with the file and line NASM reported, the later ones in
// its `more`.
// include_dirs and defines are NASM's -i and -d.
std::variant<Program, Diag> assemble(const std::string& source_path, Addr origin = kLoadAddress,
                                     const std::vector<std::string>& include_dirs = {},
                                     const std::vector<std::string>& defines = {});

}  // namespace p5
