#include "decode/program.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "decode/tool_run.h"

namespace p5 {
namespace {

namespace fs = std::filesystem;

// A whole number in the given base, all of text; nullopt otherwise (never throws).
std::optional<uint64_t> number(std::string_view text, int base) {
  uint64_t v = 0;
  const char* end = text.data() + text.size();
  auto [p, ec] = std::from_chars(text.data(), end, v, base);
  if (text.empty() || ec != std::errc() || p != end) return std::nullopt;
  return v;
}

struct MapFile {
  std::vector<Program::Section> sections;
  std::map<std::string, Addr> symbols;
};

// "[map all]" output: the "Sections (summary)" table (vstart start stop length class name)
// and, under "Symbols", one "---- Section NAME ----" block of "real virtual name" rows per
// section. Symbols of "No Section" (struc fields, absolute labels) are no addresses.
std::variant<MapFile, Diag> parse_map(const std::string& text, const std::string& source_path) {
  MapFile out;
  enum class Block { Other, Summary, Symbols } block = Block::Other;
  bool section_symbols = false, has_summary = false;
  for (const auto& line : split_lines(text)) {
    if (line.starts_with("---- ")) {
      section_symbols = line.starts_with("---- Section ");
      continue;
    }
    if (line.starts_with("-- ")) {
      block = line.starts_with("-- Sections (summary)") ? Block::Summary
              : line.starts_with("-- Symbols")          ? Block::Symbols
                                                        : Block::Other;
      has_summary = has_summary || block == Block::Summary;
      continue;
    }
    const auto w = words(line);
    if (block == Block::Summary && w.size() == 6) {
      auto vstart = number(w[0], 16), start = number(w[1], 16), length = number(w[3], 16);
      if (!vstart || !start || !length) continue;  // the column headers
      if (*vstart != *start)
        return Diag{source_path,
                    0,
                    fmt::format("section {}: a vstart= other than its start is not supported "
                                "(p5sim runs each section where it is loaded)",
                                w[5]),
                    {}};
      if (*length == 0) continue;
      out.sections.push_back(
          {w[5], static_cast<Addr>(*start), static_cast<uint32_t>(*length), w[4] == "nobits"});
    } else if (block == Block::Symbols && section_symbols && w.size() == 3) {
      if (auto real = number(w[0], 16); real && number(w[1], 16))
        out.symbols[w[2]] = static_cast<Addr>(*real);
    }
  }
  if (!has_summary)
    return Diag{
        source_path, 0, "NASM's map file has no section table (assemble with [map all])", {}};
  std::sort(out.sections.begin(), out.sections.end(),
            [](const auto& a, const auto& b) { return a.start < b.start; });
  return out;
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Which section the listing's rows are in. The listing shows statements as written (a
// macro's `section %1` or a %define'd name unexpanded), so this is the likely section,
// which a row's bytes confirm or correct (see Placer).
class SectionTracker {
 public:
  explicit SectionTracker(const std::vector<Program::Section>& sections) : sections_(sections) {
    current_ = user_ = find(".text");
  }
  std::optional<size_t> current() const { return current_; }
  void set(size_t index) { current_ = index; }

  // Follows a statement: `section NAME` and `segment NAME` (also setting what __SECT__
  // returns to), their [bracketed] raw forms, absolute and struc (no section), and
  // endstruc and __SECT__ (back to the last user-level section).
  void see(const std::string& statement) {
    const auto w = words(statement);
    if (w.empty()) return;
    const bool raw = w[0].starts_with('[');
    std::string word = lower(raw ? w[0].substr(1) : w[0]);
    std::string name = w.size() > 1 ? w[1] : "";
    if (raw && name.ends_with(']')) name.pop_back();
    if (word == "section" || word == "segment") {
      current_ = find(name);
      if (!raw) user_ = current_;
    } else if (word == "absolute") {
      current_.reset();
      if (!raw) user_.reset();
    } else if (word == "struc") {
      current_.reset();
    } else if (word == "endstruc" || word == "__sect__" || word == "__?sect?__") {
      current_ = user_;
    }
  }

 private:
  std::optional<size_t> find(const std::string& name) const {
    for (size_t i = 0; i < sections_.size(); ++i)
      if (sections_[i].name == name) return i;
    return std::nullopt;
  }
  const std::vector<Program::Section>& sections_;
  std::optional<size_t> current_, user_;
};

// A listing row's bytes column: "B8[00000000]" is a byte and four relocated ones (whose
// value the image has, not the listing), "90<rep 3h>" a repeated byte; -1 for unknown.
std::vector<int> listed_bytes(const std::string& column) {
  std::vector<int> out;
  for (size_t i = 0; i < column.size();) {
    const char c = column[i];
    if (std::isxdigit(static_cast<unsigned char>(c)) && i + 1 < column.size() &&
        std::isxdigit(static_cast<unsigned char>(column[i + 1]))) {
      out.push_back(static_cast<int>(*number(column.substr(i, 2), 16)));
      i += 2;
    } else if (c == '[' || c == '(') {
      const size_t close = column.find(c == '[' ? ']' : ')', i);
      if (close == std::string::npos) break;
      out.insert(out.end(), (close - i - 1) / 2, -1);
      i = close + 1;
    } else {
      break;
    }
  }
  return out;
}

// Puts listing rows (section offsets) at addresses: in the tracked section when the row's
// bytes are there in the image, else in the one section where they are.
struct Placer {
  const std::vector<Program::Section>& sections;
  const std::vector<uint8_t>& image;
  Addr origin;

  bool holds(size_t s, uint64_t offset, const std::vector<int>& bytes) const {
    const Program::Section& sec = sections[s];
    if (sec.nobits || offset >= sec.length) return false;
    const uint64_t at = sec.start - origin + offset;
    for (size_t k = 0; k < bytes.size(); ++k)
      if (bytes[k] >= 0 && (at + k >= image.size() || image[at + k] != bytes[k])) return false;
    return true;
  }

  std::optional<size_t> place(SectionTracker& t, uint64_t offset,
                              const std::vector<int>& bytes) const {
    if (t.current() && holds(*t.current(), offset, bytes)) return t.current();
    if (std::none_of(bytes.begin(), bytes.end(), [](int b) { return b >= 0; }))
      return std::nullopt;  // nothing to recognise the section by
    std::optional<size_t> found;
    for (size_t s = 0; s < sections.size(); ++s) {
      if (!holds(s, offset, bytes)) continue;
      if (found) return std::nullopt;  // ambiguous
      found = s;
    }
    if (found) t.set(*found);
    return found;
  }
};

// `bits 16` and `bits 64` fail in NASM through the macros of assemble(); this catches the
// raw `[bits N]` form, which no macro sees.
bool is_raw_bits_other_than_32(const std::string& statement) {
  const std::string text = lower(statement);
  const size_t open = text.find_first_not_of(" \t");
  if (open == std::string::npos || text[open] != '[') return false;
  std::istringstream s(text.substr(open + 1));
  std::string directive, value;
  s >> directive;
  std::getline(s, value, ']');
  std::erase_if(value, [](char c) { return std::isspace(static_cast<unsigned char>(c)); });
  return directive == "bits" && value != "32";
}

// Listing rows, in NASM's fixed columns: line number (0-5), offset (7-14), bytes (16-33,
// with a '-' at 34 when the bytes go on in the next row), for lines from %include files and
// macro expansions a "<level>" marker at column 36, and the statement from column 40.
// Nested lines are attributed to the line of the main file that included or invoked them.
std::variant<std::vector<Program::LineStart>, Diag>
parse_listing(const std::string& text, const std::string& source_path, Addr origin,
              const std::vector<Program::Section>& sections, const std::vector<uint8_t>& image) {
  struct Placed {
    Addr addr;
    int line;
    Addr section_end;
  };
  std::vector<Placed> placed;
  SectionTracker tracker(sections);
  const Placer placer{sections, image, origin};
  int top_line = 0;
  bool continues = false;  // the previous row's bytes went on: a '-' at column 34
  for (const auto& line_row : split_lines(text)) {
    // The line number is 6 columns wide, right-aligned, and wider past line 999999: the
    // columns after it move right by as much. Read the row as if it were 6 wide.
    const size_t digits_end = line_row.find(' ', line_row.find_first_not_of(' '));
    const size_t widen = digits_end != std::string::npos && digits_end > 6 ? digits_end - 6 : 0;
    const std::string row = line_row.substr(widen);
    if (row.size() < 7 || !std::isdigit(static_cast<unsigned char>(row[5]))) continue;
    const bool continuation = continues;
    continues = row.size() > 34 && row[34] == '-';
    if (continuation) continue;  // more bytes of the statement above, not a statement
    const bool nested = row.size() > 36 && row[36] == '<';
    // Continuation rows of a long data line end before column 36.
    if (!nested && row.size() > 36)
      top_line =
          static_cast<int>(std::min<uint64_t>(number(words(line_row)[0], 10).value_or(0), INT_MAX));
    const std::string statement = row.size() > 40 ? row.substr(40) : "";
    if (is_raw_bits_other_than_32(statement))
      return Diag{source_path,
                  top_line,
                  "p5sim runs 32-bit code only: remove the bits directive",
                  {},
                  DiagKind::Assembly};
    tracker.see(statement);
    const auto offset = number(row.size() >= 15 ? row.substr(7, 8) : "", 16);
    if (!offset) continue;
    const std::string bytes = row.size() > 16 ? row.substr(16, 18) : "";
    if (bytes.find_first_not_of(' ') == std::string::npos) continue;  // no code emitted
    if (bytes.find('?') != std::string::npos || bytes.find("<res") != std::string::npos)
      continue;  // reserved space: nothing in the image
    auto s = placer.place(tracker, *offset, listed_bytes(bytes));
    if (!s) continue;
    const Program::Section& sec = sections[*s];
    placed.push_back({static_cast<Addr>(sec.start + *offset), top_line, sec.end()});
  }
  std::stable_sort(placed.begin(), placed.end(),
                   [](const auto& a, const auto& b) { return a.addr < b.addr; });
  std::vector<Program::LineStart> out;
  for (size_t i = 0; i < placed.size(); ++i) {
    if (!out.empty() && out.back().addr == placed[i].addr) continue;
    Addr end = placed[i].section_end;
    for (size_t j = i + 1; j < placed.size(); ++j)
      if (placed[j].addr != placed[i].addr) {
        end = std::min(end, placed[j].addr);
        break;
      }
    out.push_back({placed[i].addr, placed[i].line, end});
  }
  return out;
}

// NASM prints "file:line: error: message" (or fatal), then lines that belong to it ("...
// from macro `x' defined here"): each error is a Diag with those as its notes; the later
// errors go in the first one's `more`.
Diag nasm_errors(const std::string& source_path, const std::string& nasm_source,
                 const std::string& stderr_text) {
  std::vector<Diag> errors;
  std::vector<std::string> before;  // lines before the first error
  for (const auto& line : split_lines(stderr_text)) {
    size_t at = std::string::npos, skip = 0;
    for (std::string_view tag : {": error: ", ": fatal: "})
      if (size_t p = line.find(tag); p < at) {
        at = p;
        skip = tag.size();
      }
    if (at == std::string::npos) {
      if (!line.empty()) (errors.empty() ? before : errors.back().notes).push_back(line);
      continue;
    }
    std::string file = line.substr(0, at);
    int n = 0;
    if (size_t colon = file.rfind(':'); colon != std::string::npos) {
      if (auto v = number(std::string_view(file).substr(colon + 1), 10)) {
        n = static_cast<int>(std::min<uint64_t>(*v, INT_MAX));
        file.resize(colon);
      }
    }
    if (file == "nasm" || file == nasm_source) file = source_path;
    errors.push_back(Diag{file, n, line.substr(at + skip), {}, DiagKind::Assembly});
  }
  if (errors.empty()) return Diag{source_path, 0, "nasm failed", before, DiagKind::Assembly};
  Diag first = errors.front();
  first.notes.insert(first.notes.begin(), before.begin(), before.end());
  first.more.assign(errors.begin() + 1, errors.end());
  return first;
}

}  // namespace

Program::Program(std::string source_path, Addr origin, std::vector<uint8_t> image,
                 std::vector<Section> sections, std::map<std::string, Addr> symbols,
                 std::vector<LineStart> lines, std::vector<std::string> source_text)
    : Program({SourceFile{std::move(source_path), std::move(source_text)}}, origin,
              std::move(image), std::move(sections), std::move(symbols), std::move(lines)) {}

Program::Program(std::vector<SourceFile> files, Addr origin, std::vector<uint8_t> image,
                 std::vector<Section> sections, std::map<std::string, Addr> symbols,
                 std::vector<LineStart> lines)
    : files_(std::move(files)), origin_(origin), image_(std::move(image)),
      sections_(std::move(sections)), symbols_(std::move(symbols)), lines_(std::move(lines)) {
  if (files_.empty()) files_.push_back({});
  for (LineStart& l : lines_)
    if (l.file >= files_.size()) l.file = 0;
}

Addr Program::memory_end() const {
  Addr e = end();
  for (const Section& s : sections_) e = std::max(e, s.end());
  return e;
}

std::optional<Addr> Program::symbol(const std::string& name) const {
  auto it = symbols_.find(name);
  if (it == symbols_.end()) return std::nullopt;
  return it->second;
}

const Program::LineStart* Program::statement_at(Addr addr) const {
  auto it = std::upper_bound(lines_.begin(), lines_.end(), addr,
                             [](Addr a, const LineStart& l) { return a < l.addr; });
  if (it == lines_.begin() || addr >= std::prev(it)->end) return nullptr;
  return &*std::prev(it);
}

int Program::line_at(Addr addr) const {
  const LineStart* s = statement_at(addr);
  return s ? s->line : 0;
}

const std::string& Program::file_at(Addr addr) const {
  const LineStart* s = statement_at(addr);
  return files_[s ? s->file : 0].path;
}

namespace {
std::string trimmed_line(const std::vector<std::string>& text, int line) {
  if (line < 1 || line > static_cast<int>(text.size())) return {};
  const std::string& s = text[static_cast<size_t>(line - 1)];
  auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}
}  // namespace

std::string Program::source_line(int line) const { return trimmed_line(files_.front().text, line); }

std::string Program::source_text_at(Addr addr) const {
  const LineStart* s = statement_at(addr);
  return s ? trimmed_line(files_[s->file].text, s->line) : std::string();
}

std::string Program::location(Addr addr) const {
  const LineStart* s = statement_at(addr);
  return s ? fmt::format("{}:{}", files_[s->file].path, s->line) : source_path();
}

std::variant<Program, Diag> load_nasm_output(const std::string& source_path, Addr origin,
                                             const std::string& bin_path,
                                             const std::string& map_path,
                                             const std::string& listing_path) {
  auto bin = slurp(bin_path);
  auto map = slurp(map_path);
  auto lst = slurp(listing_path);
  auto src = slurp(source_path);
  if (!bin || !map || !lst || !src)
    return Diag{source_path, 0, "cannot read NASM output for this file", {}};
  auto parsed = parse_map(*map, source_path);
  if (auto* d = std::get_if<Diag>(&parsed)) return *d;
  MapFile& m = std::get<MapFile>(parsed);
  std::vector<uint8_t> image(bin->begin(), bin->end());
  auto lines = parse_listing(*lst, source_path, origin, m.sections, image);
  if (auto* d = std::get_if<Diag>(&lines)) return *d;
  return Program(source_path, origin, std::move(image), std::move(m.sections), std::move(m.symbols),
                 std::get<std::vector<Program::LineStart>>(std::move(lines)), split_lines(*src));
}

std::variant<Program, Diag> assemble(const std::string& source_path, Addr origin,
                                     const std::vector<std::string>& include_dirs,
                                     const std::vector<std::string>& defines) {
  std::error_code ec;
  const fs::file_status st = fs::status(source_path, ec);
  if (!fs::exists(st)) return Diag{source_path, 0, "no such file", {}};
  if (fs::is_directory(st))
    return Diag{source_path, 0, "is a directory, not a NASM source file", {}};
  if (!fs::is_regular_file(st)) return Diag{source_path, 0, "not a regular file", {}};
  const TempDir dir("p5sim-nasm");
  if (dir.path().empty()) return Diag{source_path, 0, "cannot create a temporary folder", {}};
  const std::string bin = dir.path() / "out.bin", map = dir.path() / "out.map",
                    lst = dir.path() / "out.lst";
  const std::string org = fmt::format("org 0x{:x}", origin);
  const std::string map_directive = fmt::format("[map all {}]", map);
  // %include looks next to the source file first, as a C compiler does.
  const std::string include_dir = (fs::path(source_path).parent_path() / "").string();
  std::vector<std::string> args = {"nasm",     "-f", "bin",      "--before",   "bits 32",
                                   "--before", org,  "--before", map_directive};
  // `bits` (and use16/use64) other than 32 is an error at its line, as `org` is.
  for (const char* line : {"%unimacro bits 1+.nolist", "%imacro bits 1+.nolist", "%if (%1) != 32",
                           "%error bits %1: p5sim runs 32-bit code only", "%endif", "%endmacro",
                           "%idefine use16 bits 16", "%idefine use64 bits 64"})
    args.insert(args.end(), {"--before", line});
  // NASM would read a name starting with '-' as an option.
  const std::string nasm_source = source_path.starts_with('-') ? "./" + source_path : source_path;
  args.insert(args.end(), {"-i", include_dir.empty() ? "./" : include_dir});
  for (const std::string& dir_name : include_dirs)
    args.insert(args.end(), {"-i", (fs::path(dir_name) / "").string()});
  for (const std::string& define : defines) args.push_back("-d" + define);
  args.insert(args.end(), {"-l", lst, "-o", bin, nasm_source});
  const ToolRun nasm = run_tool(args, dir.path());
  if (!nasm.started)
    return Diag{source_path, 0, "cannot run nasm", {"install it with: apt-get install nasm"}};
  if (nasm.exit_code != 0) return nasm_errors(source_path, nasm_source, nasm.errors);
  return load_nasm_output(source_path, origin, bin, map, lst);
}

}  // namespace p5
