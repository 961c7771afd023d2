// The OBJ loader, the projection and the reference rasterizer on arbitrary text: no crash,
// no undefined behaviour (the build adds ASan and UBSan), and every span the rasterizer
// gives stays on the 320x200 screen.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "workloads/rasterizer.h"
#include "workloads/scene.h"

namespace wl = p5::workloads;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // load_obj reads a file: one per process, so that parallel fuzzers do not share it.
  static const std::string path = "/tmp/p5sim-fuzz-" + std::to_string(getpid()) + ".obj";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data),
                                              static_cast<std::streamsize>(size));
  auto loaded = wl::load_obj(path);
  std::remove(path.c_str());
  auto* mesh = std::get_if<wl::Mesh>(&loaded);
  if (!mesh) return 0;
  wl::Culled culled;
  for (const wl::Triangle& t : wl::project(*mesh, wl::Placement{}, &culled))
    wl::draw_texture_triangle(t, wl::RasterOptions{}, [](const wl::Span& s) {
      if (s.y < 0 || s.y >= 200 || s.x < 0 || s.width <= 0 || s.x + s.width > 320) std::abort();
    });
  return 0;
}
