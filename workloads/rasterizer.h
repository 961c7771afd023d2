#pragma once
#include <array>
#include <cstdint>
#include <functional>

namespace p5::workloads {

// A triangle corner: integer screen position, texture position in 26:6 fixed point
// (fatmap.txt section 7's vertex), and 1/z of its camera-space depth, with which u/z, v/z
// and 1/z are what varies linearly on the screen (1 for the scenes made on the screen,
// where affine mapping is exact).
struct Vertex {
  int x = 0, y = 0;
  int u = 0, v = 0;
  double inv_z = 1;
};

// One scanline to draw: `width` pixels from column x on row y, the texture position of the
// first pixel and the constant deltas per pixel, all 16:16.
struct Span {
  int y = 0;
  int x = 0;
  int width = 0;
  int32_t u = 0, v = 0;
  int32_t dudx = 0, dvdx = 0;
};

enum class DeltaFormula {
  LongestScanline,  // section 8: temp and width from the longest scanline
  Pursey,           // section 8: Mark Pursey's formula, no longest scanline needed
};

// The screen the scenes are made for and the frame buffer's size: the seed's 320x200 (mode
// 13h) unless `p5sim render --size` says otherwise.
struct Screen {
  int width = 320, height = 200;
  bool operator==(const Screen&) const = default;
};
// The sides `p5sim render --size` takes: the guard band and the 16:16 edges need no more.
inline constexpr int kMinScreenSide = 16, kMaxScreenSide = 4096;

struct RasterOptions {
  DeltaFormula formula = DeltaFormula::LongestScanline;
  // Section 15: move u, v of each scanline back by the fraction of x that truncation cut.
  bool prestep = false;
  // Section 17: scanline clipping to [left, right) x [top, bottom).
  bool clip = true;
  int clip_left = 0, clip_right = Screen{}.width, clip_top = 0, clip_bottom = Screen{}.height;
  // Clipping to the whole of `screen`.
  void clip_to(Screen screen) {
    clip_left = clip_top = 0;
    clip_right = screen.width;
    clip_bottom = screen.height;
  }
};

using SpanSink = std::function<void(const Span&)>;

// What a triangle's setup computed once, before its scanlines: what per-triangle code
// (a lookup-table builder, code patching) works from.
struct TriangleSetup {
  int32_t dudx = 0, dvdx = 0;  // 16:16
  int longest_width = 0;       // pixels in the longest scanline, rounded up
};
using SetupSink = std::function<void(const TriangleSetup&)>;

// fatmap.txt's DrawTextureTriangle (sections 7-8, 15, 17) in the seed's exact integer
// arithmetic: edges in 16:16, u and v in 16:16 interpolated down the left edge, constant
// deltas computed once per triangle, with the seed's zero-height and divide-overflow
// guards. Calls sink once per visible scanline of positive width, top to bottom. Returns
// the number of scanlines passed to the sink.
int draw_texture_triangle(const std::array<Vertex, 3>& vertices, const RasterOptions& options,
                          const SpanSink& sink);
// The same, telling on_setup the triangle's constants before its first scanline.
int draw_texture_triangle(const std::array<Vertex, 3>& vertices, const RasterOptions& options,
                          const SetupSink& on_setup, const SpanSink& sink);

// The seed's C code computes in 32-bit int, and the loops in 32-bit registers: overflow
// wraps on the x86 they target. The references compute wider and wrap with this.
inline int32_t wrap(int64_t v) { return static_cast<int32_t>(static_cast<uint32_t>(v)); }

// The seed's shl10idiv: a 26:6 value times 2^10 (so 16:16 over a 16:16 divisor) in 64
// bits, divided as IDIV does (truncating toward zero).
int32_t shl10idiv(int32_t x, int32_t y);

}  // namespace p5::workloads
