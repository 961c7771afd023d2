#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "workloads/rasterizer.h"

namespace p5::workloads {

// An 8-bit frame buffer, row by row: the seed's 320x200 (mode 13h) by default.
struct Frame {
  Frame(Screen s = {})  // NOLINT(google-explicit-constructor): a screen makes its frame
      : width(s.width), height(s.height), pixels(static_cast<size_t>(width * height), 0) {}
  int width, height;
  std::vector<uint8_t> pixels;
  Screen screen() const { return {width, height}; }
  uint8_t& at(int x, int y) { return pixels[static_cast<size_t>(y * width + x)]; }
  uint8_t at(int x, int y) const { return pixels[static_cast<size_t>(y * width + x)]; }
};

// A 256x256 8-bit texture, row v at v * 256.
struct Texture {
  std::vector<uint8_t> texels = std::vector<uint8_t>(256 * 256, 0);
  uint8_t at(int u, int v) const {
    return texels[static_cast<size_t>((v & 255) * 256 + (u & 255))];
  }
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
// The table's length for a triangle drawn on `screen`: its longest scanline, which no
// clipped scanline passes, rounded up.
inline int lookup_table_length(const TriangleSetup& t, Screen screen) {
  return std::min(t.longest_width, screen.width + 1);
}
// The table-lookup loop: pixel i reads texel (start + table[i]) where start is the whole
// u and v of the scanline's first pixel; the fractions are ignored (section 14's
// distortion) and offsets past the 64 KiB texture read what memory holds there, zero.
void span_lookup(const Span& s, const std::vector<int32_t>& table, const Texture& t, Frame& f);

// Sean L. Palmer's loop (section 9) as its registers compute it: edx = TTYX (texture base,
// v whole, u whole), ebx = x0Yy (u fraction, 0, v whole, v fraction), ecx = hmVv (du
// fraction, m, dv whole, dv fraction), ebp = 000H (du whole), all from the 24:8 values;
// m = 0FFh when the v step is negative. Each pixel does `add ebx, ecx / adc edx, ebp /
// mov dh, bh`. Right to left (the seed's original) starts at the last pixel and steps by
// -du, -dv; left to right (fatmap's variant) starts at the first. Not exact 24:8: the
// carry out of bit 31 of ebx counts v's wraps through the 0 byte and m (for a negative v
// step m adds 2^24 - 2^16: u gains 1/256 per pixel), and a carry out of u's whole part
// with dh = 0FFh reaches the texture base byte T. A texel outside the 64 KiB texture
// reads what the simulated memory holds there, zero (as span_lookup).
enum class PalmerDirection { RightToLeft, LeftToRight };
void span_palmer(const Span& s, PalmerDirection d, const Texture& t, Frame& f);

// Section 20's tiled texture in Russel Simmons' reordered layout (asm/tiled_texture.inc):
// 8x4-texel tiles, each one 32-byte cache line of 4 rows of 8 texels, stored column by
// column, so that texel (u, v) is at u's bits 3-7, then v's 8 bits, then u's bits 0-2.
int tiled_offset(int u, int v);
// The texture's texels at their tiled offsets: what a `tiled` loop finds in memory.
std::vector<uint8_t> tiled_layout(const Texture& t);
// A 16:16 loop reading the tiled layout: the texels of span_16_16, found in their tiles.
void span_tiled(const Span& s, const std::vector<uint8_t>& tiled, Frame& f);

// The arithmetic a loop reproduces, named by the `; REFERENCE:` line of its file.
// PerspectiveFdiv: one FDIV per pixel; Perspective16 and Perspective8: one per 16 or 8
// pixels; Perspective4Magic: one per 4, the magic-number conversion; Perspective16Unrolled:
// one per 16, whole-segment steps throughout and the span's first two divides made one
// (workloads/perspective.h).
enum class SpanKind {
  Fixed24_8,
  Fixed16_16,
  Lookup,
  PalmerRightToLeft,
  PalmerLeftToRight,
  Tiled,
  PerspectiveFdiv,
  Perspective16,
  Perspective8,
  Perspective4Magic,
  Perspective16Unrolled
};
std::optional<SpanKind> parse_span_kind(const std::string& name);
std::string span_kind_names();  // "24.8, 16.16, lookup, ...": what parse_span_kind accepts

// Which texel a span's pixel i reads, for the accuracy measurement.
struct TexelPos {
  int u, v;
};
TexelPos texel_24_8(const Span& s, int i);
TexelPos texel_16_16(const Span& s, int i);
TexelPos texel_lookup(const Span& s, const std::vector<int32_t>& table, int i);
// Where Palmer's edx points for pixel i (counted from the left): u and v are its low two
// bytes, whether or not T still holds the texture's page.
TexelPos texel_palmer(const Span& s, PalmerDirection d, int i);

}  // namespace p5::workloads
