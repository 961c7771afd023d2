// The PNG texture loader on arbitrary bytes: no crash, no undefined behaviour (the build
// adds ASan and UBSan), and what it accepts is a whole 256x256 texture.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_input_file.h"
#include "workloads/png_io.h"

namespace wl = p5::workloads;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = p5::fuzz::input_file(data, size, ".png");
  auto loaded = wl::read_texture_png(path);
  std::remove(path.c_str());
  if (auto* t = std::get_if<wl::PalettedTexture>(&loaded))
    if (t->texture.texels.size() != 256 * 256) std::abort();
  return 0;
}
