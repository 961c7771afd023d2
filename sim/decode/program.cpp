#include "decode/program.h"

#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

extern char** environ;

namespace p5 {
namespace {

namespace fs = std::filesystem;

std::optional<std::string> slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return std::nullopt;
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream s(text);
  for (std::string line; std::getline(s, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    out.push_back(std::move(line));
  }
  return out;
}

// "[map symbols]" output: rows of "real virtual name" after the "Real" header.
std::map<std::string, Addr> parse_map(const std::string& text) {
  std::map<std::string, Addr> out;
  bool in_table = false;
  for (const auto& line : split_lines(text)) {
    if (line.rfind("Real", 0) == 0) {
      in_table = true;
      continue;
    }
    if (!in_table) continue;
    std::istringstream s(line);
    std::string real, virt, name;
    if (!(s >> real >> virt >> name)) continue;
    out[name] = static_cast<Addr>(std::stoul(real, nullptr, 16));
  }
  return out;
}

// Listing rows, in NASM's fixed columns: line number (0-5), offset (7-14), bytes (16-33,
// with a '-' at 34 when the bytes go on in the next row), and for lines from %include
// files and macro expansions a "<level>" marker at column 36.
// Nested lines are attributed to the line of the main file that included or invoked them.
std::vector<Program::LineStart> parse_listing(const std::string& text, Addr origin) {
  std::vector<Program::LineStart> out;
  int top_line = 0;
  bool continues = false;  // the previous row's bytes went on: a '-' at column 34
  for (const auto& row : split_lines(text)) {
    if (row.size() < 7 || !std::isdigit(static_cast<unsigned char>(row[5]))) continue;
    const bool continuation = continues;
    continues = row.size() > 34 && row[34] == '-';
    if (continuation) continue;  // more bytes of the statement above, not a statement
    const bool nested = row.size() > 36 && row[36] == '<';
    // Continuation rows of a long data line end before column 36.
    if (!nested && row.size() > 36) top_line = std::stoi(row.substr(0, 6));
    const std::string offset = row.size() >= 15 ? row.substr(7, 8) : "";
    if (offset.size() != 8 || !std::all_of(offset.begin(), offset.end(), ::isxdigit)) continue;
    const std::string bytes = row.size() > 16 ? row.substr(16, 18) : "";
    if (bytes.find_first_not_of(' ') == std::string::npos) continue;  // no code emitted
    const Addr addr = origin + static_cast<Addr>(std::stoul(offset, nullptr, 16));
    if (!out.empty() && out.back().addr == addr) continue;
    out.push_back({addr, top_line});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.addr < b.addr; });
  return out;
}

}  // namespace

Program::Program(std::string source_path, Addr origin, std::vector<uint8_t> image,
                 std::map<std::string, Addr> symbols, std::vector<LineStart> lines,
                 std::vector<std::string> source_text)
    : source_path_(std::move(source_path)),
      origin_(origin),
      image_(std::move(image)),
      symbols_(std::move(symbols)),
      lines_(std::move(lines)),
      source_text_(std::move(source_text)) {}

std::optional<Addr> Program::symbol(const std::string& name) const {
  auto it = symbols_.find(name);
  if (it == symbols_.end()) return std::nullopt;
  return it->second;
}

int Program::line_at(Addr addr) const {
  if (!contains(addr)) return 0;
  auto it = std::upper_bound(lines_.begin(), lines_.end(), addr,
                             [](Addr a, const LineStart& l) { return a < l.addr; });
  if (it == lines_.begin()) return 0;
  return std::prev(it)->line;
}

std::string Program::source_line(int line) const {
  if (line < 1 || line > static_cast<int>(source_text_.size())) return {};
  const std::string& s = source_text_[static_cast<size_t>(line - 1)];
  auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::string Program::location(Addr addr) const {
  int line = line_at(addr);
  return line ? fmt::format("{}:{}", source_path_, line) : source_path_;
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
  return Program(source_path, origin, std::vector<uint8_t>(bin->begin(), bin->end()),
                 parse_map(*map), parse_listing(*lst, origin), split_lines(*src));
}

std::variant<Program, Diag> assemble(const std::string& source_path, Addr origin) {
  if (!fs::exists(source_path)) return Diag{source_path, 0, "no such file", {}};
  char dir_template[] = "/tmp/p5sim-nasm-XXXXXX";
  if (!mkdtemp(dir_template)) return Diag{source_path, 0, "cannot create a temporary folder", {}};
  const fs::path dir(dir_template);
  const std::string bin = dir / "out.bin", map = dir / "out.map", lst = dir / "out.lst",
                    err = dir / "stderr.txt";
  const std::string org = fmt::format("org 0x{:x}", origin);
  const std::string map_directive = fmt::format("[map symbols {}]", map);
  // %include looks next to the source file first, as a C compiler does.
  const std::string include_dir = (fs::path(source_path).parent_path() / "").string();
  std::vector<std::string> args = {"nasm", "-f", "bin", "--before", "bits 32",
                                   "--before", org, "--before", map_directive,
                                   "-i", include_dir.empty() ? "./" : include_dir,
                                   "-l", lst, "-o", bin, source_path};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid;
  int rc = posix_spawnp(&pid, "nasm", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  auto cleanup = [&] { std::error_code ec; fs::remove_all(dir, ec); };
  if (rc != 0) {
    cleanup();
    return Diag{source_path, 0, "cannot run nasm",
                {"install it with: apt-get install nasm"}};
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    // NASM prints "file:line: error: message"; keep its first error as the Diag.
    Diag d{source_path, 0, "nasm failed", {}};
    static const std::regex kErr(R"(^(.*?):(\d+): (error|fatal): (.*)$)");
    bool first = true;
    for (const auto& line : split_lines(slurp(err).value_or(""))) {
      std::smatch m;
      if (first && std::regex_match(line, m, kErr)) {
        d = Diag{m[1], std::stoi(m[2]), m[4], {}};
        first = false;
      } else if (!line.empty()) {
        d.notes.push_back(line);
      }
    }
    cleanup();
    return d;
  }
  auto result = load_nasm_output(source_path, origin, bin, map, lst);
  cleanup();
  return result;
}

}  // namespace p5
