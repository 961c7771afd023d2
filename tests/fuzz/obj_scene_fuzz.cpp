// The OBJ loader, the projection, the reference rasterizer and every reference span on
// arbitrary text: no crash, no undefined behaviour (the build adds ASan and UBSan), and
// every span the rasterizer gives stays on the 320x200 screen.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz_input_file.h"
#include "workloads/rasterizer.h"
#include "workloads/reference_spans.h"
#include "workloads/scene.h"

namespace wl = p5::workloads;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = p5::fuzz::input_file(data, size, ".obj");
  auto loaded = wl::load_obj(path);
  std::remove(path.c_str());
  auto* mesh = std::get_if<wl::Mesh>(&loaded);
  if (!mesh) return 0;
  wl::Culled culled;
  static const wl::Texture texture;
  static const std::vector<uint8_t> tiled = wl::tiled_layout(texture);
  wl::Frame frame;
  std::vector<int32_t> table;
  for (const wl::Triangle& t : wl::project(*mesh, wl::Placement{}, {}, &culled))
    wl::draw_texture_triangle(
        t, wl::RasterOptions{},
        [&](const wl::TriangleSetup& setup) {
          table = wl::lookup_table(setup, wl::lookup_table_length(setup, frame.screen()));
        },
        [&](const wl::Span& s) {
          if (s.y < 0 || s.y >= 200 || s.x < 0 || s.width <= 0 || s.x + s.width > 320) std::abort();
          wl::span_24_8(s, texture, frame);
          wl::span_16_16(s, texture, frame);
          wl::span_lookup(s, table, texture, frame);
          wl::span_palmer(s, wl::PalmerDirection::RightToLeft, texture, frame);
          wl::span_palmer(s, wl::PalmerDirection::LeftToRight, texture, frame);
          wl::span_tiled(s, tiled, frame);
        });
  return 0;
}
