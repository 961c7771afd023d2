#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "workloads/rasterizer.h"

namespace p5::workloads {

// The 320x200 8-bit frame buffer of the seed (mode 13h).
struct Frame {
  static constexpr int kWidth = 320, kHeight = 200;
  std::vector<uint8_t> pixels = std::vector<uint8_t>(kWidth * kHeight, 0);
  uint8_t& at(int x, int y) { return pixels[static_cast<size_t>(y * kWidth + x)]; }
  uint8_t at(int x, int y) const { return pixels[static_cast<size_t>(y * kWidth + x)]; }
};

// A 256x256 8-bit texture, row v at v * 256.
struct Texture {
  std::vector<uint8_t> texels = std::vector<uint8_t>(256 * 256, 0);
  uint8_t at(int u, int v) const { return texels[static_cast<size_t>((v & 255) * 256 + (u & 255))]; }
};

// Section 7's C inner loop: u and v in 24:8 (the 16:16 values shifted right by 8), the
// texel at (v & 0xff00) + ((u & 0xff00) >> 8). Every section 9 loop with 8-bit fractions
// computes the same texels (their 8.8 registers are the low 16 bits of these 24:8 values).
void span_24_8(const Span& s, const Texture& t, Frame& f);

// A loop keeping u and v in 16:16: the texel at (v >> 16, u >> 16).
void span_16_16(const Span& s, const Texture& t, Frame& f);

// Section 13's lookup table as its asm builder makes it: entry i = (v & ~0xFF) | u's whole
// part's low byte (the seed's C adds the whole of u >> 8 instead, which differs once u
// passes 255), u and v starting at 0 and stepped by the 24:8 deltas: the offset of pixel i
// from the scanline's first texel. `length` entries (the longest scanline).
std::vector<int32_t> lookup_table(const TriangleSetup& t, int length);
// The table-lookup loop: pixel i reads texel (start + table[i]) where start is the whole
// u and v of the scanline's first pixel; the fractions are ignored (section 14's
// distortion) and offsets past the 64 KiB texture read what memory holds there, zero.
void span_lookup(const Span& s, const std::vector<int32_t>& table, const Texture& t, Frame& f);

// The arithmetic a loop reproduces, named by the `; REFERENCE:` line of its file.
enum class SpanKind { Fixed24_8, Fixed16_16, Lookup };
std::optional<SpanKind> parse_span_kind(const std::string& name);  // "24.8", "16.16", "lookup"

// Which texel a span's pixel i reads, for the accuracy measurement.
struct TexelPos {
  int u, v;
};
TexelPos texel_24_8(const Span& s, int i);
TexelPos texel_16_16(const Span& s, int i);
TexelPos texel_lookup(const Span& s, const std::vector<int32_t>& table, int i);

}  // namespace p5::workloads
