#include "driver/static_code.h"

#include "driver/run_session.h"

#include <fmt/format.h>

#include <cctype>
#include <sstream>

namespace p5 {
namespace {

// The statement of a source line without its label: "mov eax, 1" for ".l: mov eax, 1".
std::string statement(std::string line) {
  if (auto semi = line.find(';'); semi != std::string::npos) line.resize(semi);
  std::istringstream s(line);
  std::string word;
  s >> word;
  if (!word.empty() && word.back() == ':') s >> word;
  std::string rest;
  std::getline(s, rest);
  return word + rest;
}

bool is_data_directive(std::string stmt) {
  for (auto& c : stmt) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::istringstream s(stmt);
  std::string word;
  s >> word;
  if (word == "times") {  // times N <statement>
    std::string count;
    s >> count;
    s >> word;
  }
  static const char* kData[] = {"db",   "dw",   "dd",   "dq",   "dt",   "ddq",   "do",
                                "resb", "resw", "resd", "resq", "rest", "incbin"};
  for (const char* d : kData)
    if (word == d) return true;
  return false;
}

bool is_backward_branch(const Insn& in) {
  return in.is_branch && !in.is_indirect && in.op != Op::Call && in.branch_target <= in.addr;
}

// The text after a source line's comment marker when it starts with `word`, else null.
std::optional<std::string> marker(const std::string& line, std::string_view word) {
  const auto semi = line.find(';');
  if (semi == std::string::npos) return std::nullopt;
  std::istringstream s(line.substr(semi + 1));
  std::string w;
  s >> w;
  if (w != word) return std::nullopt;
  std::string name;
  s >> name;
  return name;
}

}  // namespace

StaticCode static_code(const Program& p, const Decoder& d) {
  StaticCode out;
  const auto& starts = p.line_starts();
  for (size_t i = 0; i < starts.size(); ++i) {
    const Addr begin = starts[i].addr;
    const Addr end = starts[i].end;
    if (is_data_directive(statement(p.source_text_at(begin)))) continue;
    for (Addr a = begin; a < end;) {
      const size_t off = a - p.origin();
      const size_t avail = std::min<size_t>(15, p.image().size() - off);
      Insn in = d.decode(a, std::span<const uint8_t>(p.image().data() + off, avail));
      a += in.length;
      out.insns.push_back(std::move(in));
      out.lines.push_back(starts[i].line);
      if (p.files().size() > 1) out.files.push_back(p.files()[starts[i].file].path);
    }
  }
  return out;
}

std::optional<Addr> last_backward_branch(const StaticCode& code) {
  std::optional<Addr> last;
  for (const Insn& in : code.insns)
    if (is_backward_branch(in)) last = in.addr;
  return last;
}

std::variant<LoopChoice, Diag> choose_loop(const Program& p, const StaticCode& code,
                                           const std::string& loop_label) {
  if (!loop_label.empty()) {
    auto target = label_address(p, loop_label, "--loop-label");
    if (auto* d = std::get_if<Diag>(&target)) return *d;
    std::optional<Addr> last;
    for (const Insn& in : code.insns)
      if (is_backward_branch(in) && in.branch_target == std::get<Addr>(target)) last = in.addr;
    if (!last)
      return Diag{p.file_at(std::get<Addr>(target)),
                  p.line_at(std::get<Addr>(target)),
                  fmt::format("--loop-label: no backward jmp, jcc or loop to '{}'", loop_label),
                  {},
                  DiagKind::Usage};
    return LoopChoice{last, fmt::format("the last backward branch to {}", loop_label)};
  }
  // The region markers: at most one region, closed.
  int begin = 0, end = 0;
  std::string name;
  for (int line = 1; line <= p.line_count(); ++line) {
    const std::string text = p.source_line(line);
    if (auto n = marker(text, "P5SIM-BEGIN")) {
      if (begin)
        return Diag{p.source_path(),
                    line,
                    fmt::format("a second P5SIM-BEGIN: p5sim measures one region, and one is "
                                "begun at line {}",
                                begin),
                    {},
                    DiagKind::Input};
      begin = line;
      name = *n;
    } else if (marker(text, "P5SIM-END")) {
      if (!begin || end)
        return Diag{p.source_path(),
                    line,
                    "P5SIM-END without a P5SIM-BEGIN before it",
                    {},
                    DiagKind::Input};
      end = line;
    }
  }
  if (!begin) return LoopChoice{last_backward_branch(code), "the last backward branch"};
  if (!end)
    return Diag{
        p.source_path(), begin, "P5SIM-BEGIN without a P5SIM-END after it", {}, DiagKind::Input};
  std::optional<Addr> last;
  for (size_t i = 0; i < code.insns.size(); ++i)
    if (code.lines[i] > begin && code.lines[i] < end && is_backward_branch(code.insns[i]))
      last = code.insns[i].addr;
  const std::string region = name.empty()
                                 ? fmt::format("the region of lines {}-{}", begin, end)
                                 : fmt::format("region {} (lines {}-{})", name, begin, end);
  if (!last)
    return Diag{
        p.source_path(),
        begin,
        fmt::format("{} holds no backward jmp, jcc or loop to count its iterations", region),
        {},
        DiagKind::Input};
  return LoopChoice{last, "the last backward branch of " + region};
}

}  // namespace p5
