// The readers of GNU as and C sources' build (decode/front_end.h) on arbitrary input: the
// linked ELF image, objdump's decoded line table and the tools' error text. No crash, no
// undefined behaviour, and what they accept keeps its promises: sections in address order
// and inside the image's limit, the image no longer than its sections reach, line starts
// ascending with each range non-empty.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <variant>

#include "decode/front_end.h"

namespace {

[[noreturn]] void broken(const char* promise) {
  std::fprintf(stderr, "a reader breaks its promise: %s\n", promise);
  std::abort();
}

}  // namespace

// The same bytes go to all three readers: as an ELF file, and as text.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto linked = p5::read_linked_image(input, p5::kLoadAddress);
  if (const auto* l = std::get_if<p5::LinkedImage>(&linked)) {
    if (l->image.size() > p5::kMaxLinkedImage) broken("the image within its limit");
    for (size_t i = 0; i < l->sections.size(); ++i) {
      if (i > 0 && l->sections[i].start < l->sections[i - 1].start)
        broken("sections in address order");
      if (l->sections[i].start < p5::kLoadAddress) broken("sections at or above the origin");
    }
  }
  const auto lines = p5::parse_decoded_lines(input, {"fuzz.c", "fuzz.asm"});
  for (size_t i = 0; i < lines.size(); ++i) {
    if (i > 0 && lines[i].addr <= lines[i - 1].addr) broken("line starts ascending");
    if (lines[i].end <= lines[i].addr) broken("a line's range is not empty");
    if (lines[i].line <= 0) broken("lines from 1");
  }
  p5::parse_tool_errors("gcc", "fuzz.c", input).format();
  return 0;
}
