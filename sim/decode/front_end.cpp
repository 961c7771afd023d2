#include "decode/front_end.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "decode/tool_run.h"

namespace p5 {
namespace {

namespace fs = std::filesystem;

// A tool's errors, "file:line[:column]: error: message" (GCC), "file:line: Error: message"
// (GNU as) or "file:line: undefined reference to `x'" (ld), as a Diag each; the lines
// around them are notes of the error they follow (or precede, before the first). The
// later errors go in the first one's `more`.
}  // namespace

Diag parse_tool_errors(const std::string& tool, const std::string& path, const std::string& text) {
  static const std::regex kError(
      R"(^(.+?):(\d+):(?:\d+:)? ?(?:(?:fatal )?error: |Error: |(undefined reference to |multiple definition of ))(.*)$)");
  std::vector<Diag> errors;
  std::vector<std::string> before;
  for (const std::string& line : split_lines(text)) {
    std::smatch m;
    if (!std::regex_match(line, m, kError)) {
      if (!line.empty()) (errors.empty() ? before : errors.back().notes).push_back(line);
      continue;
    }
    const int n = static_cast<int>(std::min<long>(std::stol(m[2].str().substr(0, 9)), INT32_MAX));
    errors.push_back(
        Diag{m[1].str(), n, m[3].str() + m[4].str(), {}, DiagKind::Assembly, std::nullopt});
  }
  if (errors.empty())
    return Diag{path, 0, fmt::format("{} failed", tool), before, DiagKind::Assembly, std::nullopt};
  Diag first = errors.front();
  first.notes.insert(first.notes.begin(), before.begin(), before.end());
  first.more.assign(errors.begin() + 1, errors.end());
  return first;
}

namespace {

// --- The linked ELF file: its sections, bytes and symbols --------------------------------

template <typename T>
std::optional<T> read_at(const std::string& file, size_t at) {
  if (at > file.size() || file.size() - at < sizeof(T)) return std::nullopt;
  T v;
  std::memcpy(&v, file.data() + at, sizeof(T));
  return v;
}

struct ElfSection {
  uint32_t name = 0;  // offset in the section names
  uint32_t type = 0, flags = 0, addr = 0, offset = 0, size = 0, link = 0;
};
constexpr uint32_t kProgbits = 1, kSymtab = 2, kNobits = 8, kAlloc = 2;

std::string c_string(const std::string& file, size_t at) {
  if (at >= file.size()) return {};
  const size_t end = file.find('\0', at);
  return file.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

}  // namespace

std::variant<LinkedImage, std::string> read_linked_image(const std::string& file, Addr origin) {
  if (file.size() < 52 ||
      file.compare(0, 4,
                   "\x7f"
                   "ELF") != 0 ||
      file[4] != 1)
    return "not a 32-bit ELF file";
  const auto shoff = read_at<uint32_t>(file, 32);
  const auto shentsize = read_at<uint16_t>(file, 46), shnum = read_at<uint16_t>(file, 48),
             shstrndx = read_at<uint16_t>(file, 50);
  if (!shoff || !shnum || !shstrndx || shentsize != 40 || *shstrndx >= *shnum)
    return "bad section headers";
  std::vector<ElfSection> sections;
  for (uint16_t i = 0; i < *shnum; ++i) {
    const size_t at = *shoff + size_t{i} * 40;
    uint32_t field[7];
    for (int k = 0; k < 7; ++k) {
      const auto v = read_at<uint32_t>(file, at + 4 * static_cast<size_t>(k));
      if (!v) return "a section header past the file's end";
      field[k] = *v;
    }
    const ElfSection s{field[0], field[1], field[2], field[3], field[4], field[5], field[6]};
    if (s.type != kNobits && (s.offset > file.size() || file.size() - s.offset < s.size))
      return "a section past the file's end";
    sections.push_back(s);
  }
  const ElfSection& names = sections[*shstrndx];
  auto name_of = [&](const ElfSection& s) { return c_string(file, size_t{names.offset} + s.name); };

  LinkedImage out;
  Addr image_end = origin;
  for (const ElfSection& s : sections) {
    if (!(s.flags & kAlloc) || s.size == 0) continue;
    if (uint64_t{s.addr} + s.size > uint64_t{origin} + kMaxLinkedImage)
      return fmt::format("section {} ends past 0x{:08x} + {} MiB", name_of(s), origin,
                         kMaxLinkedImage >> 20);
    if (s.addr < origin) return fmt::format("section {} is below 0x{:08x}", name_of(s), origin);
    out.sections.push_back({name_of(s), s.addr, s.size, s.type == kNobits});
    if (s.type == kProgbits) image_end = std::max<Addr>(image_end, s.addr + s.size);
  }
  std::sort(out.sections.begin(), out.sections.end(),
            [](const auto& a, const auto& b) { return a.start < b.start; });
  out.image.assign(image_end - origin, 0);
  for (const ElfSection& s : sections)
    if ((s.flags & kAlloc) && s.type == kProgbits && s.size)
      std::memcpy(out.image.data() + (s.addr - origin), file.data() + s.offset, s.size);

  for (const ElfSection& s : sections) {
    if (s.type != kSymtab || s.link >= sections.size()) continue;
    const ElfSection& strings = sections[s.link];
    for (size_t at = s.offset + 16; at + 16 <= size_t{s.offset} + s.size; at += 16) {
      const uint32_t name = *read_at<uint32_t>(file, at), value = *read_at<uint32_t>(file, at + 4);
      const uint8_t info = static_cast<uint8_t>(file[at + 12]);
      const uint16_t index = *read_at<uint16_t>(file, at + 14);
      const unsigned type = info & 15;
      if (index == 0 || type > 2) continue;  // undefined, or a section or file symbol
      const std::string text = c_string(file, size_t{strings.offset} + name);
      if (text.empty() || text.starts_with(".L")) continue;
      out.symbols.emplace(text, value);
    }
  }
  return out;
}

// --- Lines: objdump's decoded line table -------------------------------------------------

// Rows "file line address [view] [x]" of `objdump --dwarf=decodedline`; a "-" line ends a
// sequence. An address takes the last statement row given for it (else its last row),
// its range running to the next address; rows of another file (a header's inline code)
// leave their addresses without a line. A row's file is the first of `paths` that it
// names, by its path or its file name.
std::vector<Program::LineStart> parse_decoded_lines(const std::string& text,
                                                    const std::vector<std::string>& paths) {
  struct Row {
    Addr addr;
    int line;  // 0: another file's, or a sequence's end
    bool stmt;
    uint16_t file;
  };
  auto file_of = [&](const std::string& name) -> std::optional<uint16_t> {
    const fs::path base = fs::path(name).filename();
    for (size_t i = 0; i < paths.size() && i < UINT16_MAX; ++i)
      if (name == paths[i] || fs::path(paths[i]).filename() == base)
        return static_cast<uint16_t>(i);
    return std::nullopt;
  };
  std::vector<Row> rows;
  for (const std::string& l : split_lines(text)) {
    const std::vector<std::string> w = words(l);
    if (w.size() < 3 || !w[2].starts_with("0x")) continue;
    char* end = nullptr;
    const unsigned long addr = std::strtoul(w[2].c_str() + 2, &end, 16);
    if (*end != '\0') continue;
    const auto file = file_of(w[0]);
    const int line = w[1] == "-" || !file ? 0 : std::atoi(w[1].c_str());
    rows.push_back({static_cast<Addr>(addr), line, w.back() == "x", file.value_or(0)});
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const Row& a, const Row& b) { return a.addr < b.addr; });
  std::vector<Program::LineStart> out;
  for (size_t i = 0; i < rows.size();) {
    size_t j = i;
    int line = 0;
    uint16_t file = 0;
    bool stmt = false;
    for (; j < rows.size() && rows[j].addr == rows[i].addr; ++j)
      if (rows[j].stmt || !stmt) {
        line = rows[j].line;
        file = rows[j].file;
        stmt = stmt || rows[j].stmt;
      }
    if (line > 0 && j < rows.size()) out.push_back({rows[i].addr, line, rows[j].addr, file});
    i = j;
  }
  return out;
}

namespace {

// GNU as's .code16 and .code64 (and .code16gcc) make code of another mode, which p5sim
// would run as 32-bit: an error at its line, as NASM's `bits 16` is.
std::optional<Diag> other_mode_directive(const std::string& path) {
  const SourceLanguage language = source_language(path);
  if (language != SourceLanguage::GnuAs && language != SourceLanguage::PreprocessedGnuAs)
    return std::nullopt;
  const std::vector<std::string> lines = split_lines(slurp(path).value_or(""));
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::vector<std::string> w = words(lines[i]);
    if (!w.empty() && (w[0].starts_with(".code16") || w[0] == ".code64"))
      return Diag{
          path, static_cast<int>(i + 1), fmt::format("{}: p5sim runs 32-bit code only", w[0]),
          {},   DiagKind::Assembly,      std::nullopt};
  }
  return std::nullopt;
}

// Places the sections as NASM's bin format does: code, read-only data, data, then bss.
std::string linker_script(Addr origin) {
  return fmt::format("SECTIONS {{\n"
                     "  . = 0x{:x};\n"
                     "  .text : {{ *(.text .text.*) }}\n"
                     "  .rodata : {{ *(.rodata .rodata.*) }}\n"
                     "  .data : {{ *(.data .data.*) }}\n"
                     "  .bss (NOLOAD) : {{ *(.bss .bss.*) *(COMMON) }}\n"
                     "  /DISCARD/ : {{ *(.comment) *(.note*) *(.eh_frame*) }}\n"
                     "}}\n",
                     origin);
}

// The object of a source file, in dir as `object`; the tool's errors as a Diag.
std::variant<std::string, Diag> make_object(const std::string& path, SourceLanguage language,
                                            const BuildOptions& o, const fs::path& dir,
                                            const std::string& object_name) {
  const std::string object = (dir / object_name).string();
  std::vector<std::string> args;
  const std::string tool = language == SourceLanguage::GnuAs  ? "as"
                           : language == SourceLanguage::Nasm ? "nasm"
                                                              : "gcc";
  switch (language) {
    case SourceLanguage::Nasm: {
      // %include looks next to the source file first, as for a program of one file.
      const std::string here = (fs::path(path).parent_path() / "").string();
      args = {"nasm", "-f", "elf32", "-g", "-F", "dwarf", "-i", here.empty() ? "./" : here};
      for (const std::string& dir_name : o.include_dirs)
        args.insert(args.end(), {"-i", (fs::path(dir_name) / "").string()});
      for (const std::string& define : o.defines) args.push_back("-d" + define);
      args.insert(args.end(), {"-o", object, path.starts_with('-') ? "./" + path : path});
      break;
    }
    case SourceLanguage::GnuAs: args = {"as", "--32", "-g"}; break;
    case SourceLanguage::PreprocessedGnuAs: args = {"gcc", "-m32", "-c", "-g"}; break;
    default:
      args = {"gcc"};
      for (const std::string& w : words(o.cflags)) args.push_back(w);
      for (const char* flag : {"-fno-pie", "-fno-asynchronous-unwind-tables",
                               "-fno-stack-protector", "-fcf-protection=none", "-g", "-c"})
        args.emplace_back(flag);
  }
  if (language != SourceLanguage::Nasm) {
    for (const std::string& dir_name : o.include_dirs) args.insert(args.end(), {"-I", dir_name});
    if (tool == "gcc")
      for (const std::string& define : o.defines) args.push_back("-D" + define);
    args.insert(args.end(), {"-o", object, path});
  }
  const ToolRun run = run_tool(args, dir);
  if (!run.started)
    return Diag{
        path,
        0,
        fmt::format("cannot run {}", tool),
        {fmt::format("install it with: apt-get install {}", tool == "as" ? "binutils" : tool)}};
  if (run.exit_code != 0) return parse_tool_errors(tool, path, run.errors);
  if (language == SourceLanguage::Nasm) {
    // The render contract's routines are global, as other files call them: asm/'s loops
    // are written as programs of their own, without `global`.
    const ToolRun objcopy = run_tool(
        {"objcopy", "--globalize-symbol=span", "--globalize-symbol=triangle", object}, dir);
    if (!objcopy.started || objcopy.exit_code != 0)
      return Diag{path, 0, "objcopy failed", {objcopy.errors}};
  }
  return object;
}

// Every file made an object, the objects linked at origin, the lines read back.
std::variant<Program, Diag> build_linked(const std::vector<std::string>& paths,
                                         const BuildOptions& o, Addr origin) {
  const TempDir dir("p5sim-build");
  if (dir.path().empty()) return Diag{paths[0], 0, "cannot create a temporary folder", {}};
  const std::string script = (dir.path() / "image.ld").string(),
                    elf = (dir.path() / "image.elf").string();
  // The image's stack and segment permissions mean nothing here: no warnings about them.
  std::vector<std::string> link = {
      "ld", "-m",   "elf_i386", "-z", "noexecstack", "--no-warn-rwx-segments",
      "-T", script, "-o",       elf};
  for (size_t i = 0; i < paths.size(); ++i) {
    auto object = make_object(paths[i], source_language(paths[i]), o, dir.path(),
                              fmt::format("source{}.o", i));
    if (auto* d = std::get_if<Diag>(&object)) return *d;
    link.push_back(std::get<std::string>(object));
  }
  std::ofstream(script) << linker_script(origin);
  const ToolRun ld = run_tool(link, dir.path());
  if (!ld.started)
    return Diag{paths[0], 0, "cannot run ld", {"install it with: apt-get install binutils"}};
  if (ld.exit_code != 0) {
    // ld names the objects, which are temporary: the messages name their sources.
    std::string errors = ld.errors;
    auto replace_all = [&](const std::string& from, const std::string& to) {
      for (size_t at = 0; (at = errors.find(from, at)) != std::string::npos; at += to.size())
        errors.replace(at, from.size(), to);
    };
    for (size_t i = 0; i < paths.size(); ++i)
      replace_all(link[link.size() - paths.size() + i], paths[i]);
    replace_all((dir.path() / "").string(), "");
    return parse_tool_errors("ld", paths[0], errors);
  }
  const auto linked_file = slurp(elf);
  if (!linked_file) return Diag{paths[0], 0, "cannot read the linked image", {}};
  auto linked = read_linked_image(*linked_file, origin);
  if (auto* e = std::get_if<std::string>(&linked))
    return Diag{paths[0], 0, "the linked image: " + *e, {}};
  const ToolRun lines = run_tool({"objdump", "--dwarf=decodedline", elf}, dir.path(), true);
  if (!lines.started || lines.exit_code != 0)
    return Diag{paths[0], 0, "cannot read the image's line information", {lines.errors}};
  std::vector<Program::SourceFile> files;
  for (const std::string& path : paths)
    files.push_back({path, split_lines(slurp(path).value_or(""))});
  LinkedImage& l = std::get<LinkedImage>(linked);
  return Program(std::move(files), origin, std::move(l.image), std::move(l.sections),
                 std::move(l.symbols), parse_decoded_lines(lines.output, paths));
}

}  // namespace

SourceLanguage source_language(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".s") return SourceLanguage::GnuAs;
  if (ext == ".S") return SourceLanguage::PreprocessedGnuAs;
  if (ext == ".c") return SourceLanguage::C;
  return SourceLanguage::Nasm;
}

std::string_view line_comment(SourceLanguage language) {
  switch (language) {
    case SourceLanguage::Nasm: return ";";
    case SourceLanguage::C: return "//";
    default: return "#";
  }
}

std::variant<Program, Diag> build_program(const std::vector<std::string>& paths,
                                          const BuildOptions& options, Addr origin) {
  if (paths.empty()) return Diag{"", 0, "no source file", {}, DiagKind::Usage};
  if (paths.size() == 1 && source_language(paths[0]) == SourceLanguage::Nasm)
    return assemble(paths[0], origin, options.include_dirs, options.defines);
  for (const std::string& path : paths) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (!fs::exists(st)) return Diag{path, 0, "no such file", {}};
    if (!fs::is_regular_file(st)) return Diag{path, 0, "not a regular file", {}};
    if (auto d = other_mode_directive(path)) return *d;
  }
  return build_linked(paths, options, origin);
}

std::variant<Program, Diag> build_program(const std::string& path, const BuildOptions& options,
                                          Addr origin) {
  return build_program(std::vector<std::string>{path}, options, origin);
}

}  // namespace p5
