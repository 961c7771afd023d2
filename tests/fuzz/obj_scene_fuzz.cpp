// The OBJ loader, the projection and the reference rasterizer on arbitrary text: no crash,
// no undefined behaviour (the build adds ASan and UBSan), and every span the rasterizer
// gives stays on the 320x200 screen.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_input_file.h"
#include "workloads/rasterizer.h"
#include "workloads/scene.h"

namespace wl = p5::workloads;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = p5::fuzz::input_file(data, size, ".obj");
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
