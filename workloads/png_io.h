#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "workloads/reference_spans.h"

namespace p5::workloads {

using Palette = std::array<std::array<uint8_t, 3>, 256>;
Palette gray_palette();

// An 8-bit texture with its palette (gray for grayscale files).
struct PalettedTexture {
  Texture texture;
  Palette palette;
};

// Reads a 256x256 PNG that is 8-bit grayscale or 8-bit paletted; anything else is an
// error naming the file and what is wrong with it.
std::variant<PalettedTexture, std::string> read_texture_png(const std::string& path);

// Writes 8-bit indexed pixels as a paletted PNG; returns an error text, empty on success.
std::string write_indexed_png(const std::string& path, int width, int height,
                              const std::vector<uint8_t>& pixels, const Palette& palette);

}  // namespace p5::workloads
