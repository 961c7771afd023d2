// The readers of NASM's map file and listing (and the loader that lays the sections out
// from them) on arbitrary text: no crash, no undefined behaviour, and a program they accept
// keeps its promises: sections in address order, line starts ascending, every line start's
// address mapped back to its own line.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <variant>

#include "decode/program.h"
#include "fuzz_input_file.h"

namespace {

[[noreturn]] void broken(const char* promise) {
  std::fprintf(stderr, "loaded program breaks its promise: %s\n", promise);
  std::abort();
}

void check(const p5::Program& p) {
  const auto& sections = p.sections();
  for (size_t i = 1; i < sections.size(); ++i)
    if (sections[i].start < sections[i - 1].start) broken("sections in address order");
  const auto& lines = p.line_starts();
  for (size_t i = 0; i < lines.size(); ++i) {
    if (i > 0 && lines[i].addr < lines[i - 1].addr) broken("line starts ascending");
    if (lines[i].end > lines[i].addr && p.line_at(lines[i].addr) != lines[i].line &&
        (i + 1 == lines.size() || lines[i + 1].addr != lines[i].addr))
      broken("a line start maps back to its line");
    p.source_line(lines[i].line);
    p.location(lines[i].addr);
  }
  p.memory_end();
  for (const auto& [name, addr] : p.symbols()) p.line_at(addr);
}

}  // namespace

// The input is the map, the listing, the source and the image, in that order, split at
// NUL bytes (the image, last, may hold any byte).
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  std::string_view parts[3];
  for (std::string_view& part : parts) {
    const size_t nul = rest.find('\0');
    part = rest.substr(0, nul);
    rest = nul == std::string_view::npos ? std::string_view() : rest.substr(nul + 1);
  }
  auto file = [](std::string_view text, const char* extension) {
    return p5::fuzz::input_file(reinterpret_cast<const uint8_t*>(text.data()), text.size(),
                                extension);
  };
  const std::string map = file(parts[0], ".map"), listing = file(parts[1], ".lst"),
                    source = file(parts[2], ".asm"), image = file(rest, ".bin");
  const auto loaded = p5::load_nasm_output(source, p5::kLoadAddress, image, map, listing);
  if (const auto* program = std::get_if<p5::Program>(&loaded))
    check(*program);
  else
    std::get<p5::Diag>(loaded).format();
  for (const std::string& path : {map, listing, source, image}) std::remove(path.c_str());
  return 0;
}
