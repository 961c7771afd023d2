#include "workloads/textures.h"

#include <random>

namespace p5::workloads {

std::vector<std::string> texture_names() { return {"checker", "xor", "noise"}; }

std::optional<Texture> builtin_texture(const std::string& name) {
  Texture t;
  auto set = [&](int u, int v, int value) {
    t.texels[static_cast<size_t>(v * 256 + u)] = static_cast<uint8_t>(value);
  };
  if (name == "checker") {
    for (int v = 0; v < 256; ++v)
      for (int u = 0; u < 256; ++u) set(u, v, ((u >> 3) ^ (v >> 3)) & 1 ? 255 : 16);
  } else if (name == "xor") {
    for (int v = 0; v < 256; ++v)
      for (int u = 0; u < 256; ++u) set(u, v, u ^ v);
  } else if (name == "noise") {
    std::mt19937 rng(256);
    std::vector<int> raw(256 * 256);
    for (int& r : raw) r = static_cast<int>(rng() & 255);
    // A 3x3 box blur (wrapping) so that neighbouring texels correlate, as a real image does.
    for (int v = 0; v < 256; ++v)
      for (int u = 0; u < 256; ++u) {
        int sum = 0;
        for (int dv = -1; dv <= 1; ++dv)
          for (int du = -1; du <= 1; ++du)
            sum += raw[static_cast<size_t>(((v + dv) & 255) * 256 + ((u + du) & 255))];
        set(u, v, sum / 9);
      }
  } else {
    return std::nullopt;
  }
  return t;
}

}  // namespace p5::workloads
