#include "driver/static_code.h"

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
  static const char* kData[] = {"db", "dw", "dd", "dq", "dt", "ddq", "do", "resb", "resw",
                                "resd", "resq", "rest", "incbin"};
  for (const char* d : kData)
    if (word == d) return true;
  return false;
}

}  // namespace

StaticCode static_code(const Program& p, const Decoder& d) {
  StaticCode out;
  const auto& starts = p.line_starts();
  for (size_t i = 0; i < starts.size(); ++i) {
    const Addr begin = starts[i].addr;
    const Addr end = starts[i].end;
    if (is_data_directive(statement(p.source_line(starts[i].line)))) continue;
    for (Addr a = begin; a < end;) {
      const size_t off = a - p.origin();
      const size_t avail = std::min<size_t>(15, p.image().size() - off);
      Insn in = d.decode(a, std::span<const uint8_t>(p.image().data() + off, avail));
      a += in.length;
      out.insns.push_back(std::move(in));
      out.lines.push_back(starts[i].line);
    }
  }
  return out;
}

std::optional<Addr> last_backward_branch(const StaticCode& code) {
  std::optional<Addr> last;
  for (const Insn& in : code.insns)
    if (in.is_branch && !in.is_indirect && in.op != Op::Call && in.branch_target <= in.addr)
      last = in.addr;
  return last;
}

}  // namespace p5
