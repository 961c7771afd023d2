// The PNG texture loader on arbitrary bytes: no crash, no undefined behaviour (the build
// adds ASan and UBSan), and what it accepts is a whole 256x256 texture.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "workloads/png_io.h"

namespace wl = p5::workloads;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // The loader reads a file: one per process, so that parallel fuzzers do not share it.
  static const std::string path = "/tmp/p5sim-fuzz-" + std::to_string(getpid()) + ".png";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data),
                                              static_cast<std::streamsize>(size));
  auto loaded = wl::read_texture_png(path);
  std::remove(path.c_str());
  if (auto* t = std::get_if<wl::PalettedTexture>(&loaded))
    if (t->texture.texels.size() != 256 * 256) std::abort();
  return 0;
}
