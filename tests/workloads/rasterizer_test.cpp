// The reference rasterizer: fatmap.txt sections 7-8 (structure, constant deltas), 15
// (pre-stepping) and 17 (clipping).
#include "workloads/rasterizer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <vector>

#include "workloads/reference_spans.h"
#include "workloads/scene.h"

namespace p5::workloads {
namespace {

using Tri = std::array<Vertex, 3>;

// Pixel (x, y) -> how many spans covered it.
std::map<std::pair<int, int>, int> coverage(const std::vector<Tri>& tris, const RasterOptions& o) {
  std::map<std::pair<int, int>, int> hits;
  for (const Tri& t : tris)
    draw_texture_triangle(t, o, [&](const Span& s) {
      for (int i = 0; i < s.width; ++i) ++hits[{s.x + i, s.y}];
    });
  return hits;
}

// A jittered grid over the screen, each cell split in two: every inner edge is shared.
std::vector<Tri> mesh(uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> jitter(-9, 9);
  constexpr int kCols = 7, kRows = 5;
  Vertex grid[kRows + 1][kCols + 1];
  for (int r = 0; r <= kRows; ++r)
    for (int c = 0; c <= kCols; ++c) {
      const bool border = r == 0 || c == 0 || r == kRows || c == kCols;
      const int x = c * 320 / kCols + (border ? 0 : jitter(rng));
      const int y = r * 200 / kRows + (border ? 0 : jitter(rng));
      grid[r][c] = {x, y, x * 64, y * 64};
    }
  std::vector<Tri> tris;
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) {
      tris.push_back({grid[r][c], grid[r][c + 1], grid[r + 1][c + 1]});
      tris.push_back({grid[r][c], grid[r + 1][c + 1], grid[r + 1][c]});
    }
  return tris;
}

TEST(Rasterizer, SharedEdgesAreDrawnOnceAndLeaveNoGap) {
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    const auto hits = coverage(mesh(seed), RasterOptions{});
    for (const auto& [pixel, n] : hits) ASSERT_EQ(n, 1) << "pixel drawn twice, seed " << seed;
    // The mesh covers the screen: rows [0, 200), columns [0, 320) exactly once.
    EXPECT_EQ(hits.size(), 320u * 200u) << "gap in the mesh, seed " << seed;
  }
}

TEST(Rasterizer, APixelIsDrawnOnlyInsideItsTriangle) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(0, 199);
  RasterOptions o;
  o.clip = false;
  for (int n = 0; n < 300; ++n) {
    const Tri t{{{coord(rng), coord(rng)}, {coord(rng), coord(rng)}, {coord(rng), coord(rng)}}};
    draw_texture_triangle(t, o, [&](const Span& s) {
      for (int i = 0; i < s.width; ++i) {
        // The pixel's left edge at (x, y) lies within the triangle, grown by the one pixel
        // that truncating the edges to whole columns may add.
        const double px = s.x + i, py = s.y;
        double area = 0;
        for (int k = 0; k < 3; ++k) {
          const Vertex& a = t[static_cast<size_t>(k)];
          const Vertex& b = t[static_cast<size_t>((k + 1) % 3)];
          area += static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y;
        }
        for (int k = 0; k < 3; ++k) {
          const Vertex& a = t[static_cast<size_t>(k)];
          const Vertex& b = t[static_cast<size_t>((k + 1) % 3)];
          const double ex = b.x - a.x, ey = b.y - a.y;
          const double cross = ex * (py - a.y) - ey * (px - a.x);
          const double distance = (area > 0 ? cross : -cross) / std::hypot(ex, ey);
          ASSERT_GE(distance, -1.0) << "pixel " << px << "," << py << " outside triangle " << n;
        }
      }
    });
  }
}

TEST(Rasterizer, DegenerateTrianglesDrawNothing) {
  int spans = 0;
  auto count = [&](const Span&) { ++spans; };
  draw_texture_triangle({{{10, 50}, {90, 50}, {200, 50}}}, {}, count);  // zero height
  draw_texture_triangle({{{10, 10}, {50, 50}, {90, 90}}}, {}, count);   // collinear
  draw_texture_triangle({{{10, 10}, {10, 10}, {10, 10}}}, {}, count);   // a point
  EXPECT_EQ(spans, 0);
  draw_texture_triangle({{{10, 10}, {60, 50}, {90, 90}}}, {}, count);  // a real one
  EXPECT_GT(spans, 0);
}

TEST(Rasterizer, ConstantDeltasFollowTheTextureGradient) {
  // u = x and v = y in texels (26:6), so du/dx = 1 and dv/dx = 0 in 16:16.
  const Tri t{
      {{20, 10, 20 * 64, 10 * 64}, {300, 60, 300 * 64, 60 * 64}, {80, 190, 80 * 64, 190 * 64}}};
  for (DeltaFormula f : {DeltaFormula::LongestScanline, DeltaFormula::Pursey}) {
    RasterOptions o;
    o.formula = f;
    Span first{};
    draw_texture_triangle(t, o, [&](const Span& s) {
      if (first.width == 0) first = s;
    });
    EXPECT_NEAR(first.dudx, 65536, 64) << static_cast<int>(f);
    EXPECT_NEAR(first.dvdx, 0, 64) << static_cast<int>(f);
  }
}

TEST(Rasterizer, TheSeedsGuardKeepsThinTrianglesFromOverflowingTheDivide) {
  // The longest scanline is -328/65536 of a pixel: divided by it, dudx would not fit 32
  // bits (IDIV would fault); the seed clamps the divisor to -0x1000 (section 7).
  const Tri t{{{0, 0, 0, 0}, {1, 199, 16383, 0}, {1, 200, 0, 0}}};
  const int32_t temp = 199 * 65536 / 200;
  const int32_t numerator = temp * (0 - 0) + (0 - 16383) * 65536;
  ASSERT_EQ(temp * (1 - 0) + (0 - 1) * 65536, -328);
  int spans = 0;
  draw_texture_triangle(t, {}, [&](const Span& s) {
    ++spans;
    EXPECT_EQ(s.dudx, shl10idiv(numerator, -0x1000));
  });
  EXPECT_GT(spans, 0);
}

TEST(Rasterizer, ClippingKeepsExactlyTheOnScreenPixelsWithTheirTexturePositions) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> coord(-150, 450);
  for (int n = 0; n < 200; ++n) {
    Tri t;
    for (auto& v : t) v = {coord(rng), coord(rng) / 2, coord(rng) * 32, coord(rng) * 32};
    RasterOptions unclipped;
    unclipped.clip = false;
    std::map<std::pair<int, int>, int32_t> expected;  // on-screen pixel -> u (16:16)
    draw_texture_triangle(t, unclipped, [&](const Span& s) {
      for (int i = 0; i < s.width; ++i) {
        const int x = s.x + i;
        if (x >= 0 && x < 320 && s.y >= 0 && s.y < 200)
          expected[{x, s.y}] = static_cast<int32_t>(s.u + static_cast<int64_t>(i) * s.dudx);
      }
    });
    std::map<std::pair<int, int>, int32_t> got;
    draw_texture_triangle(t, RasterOptions{}, [&](const Span& s) {
      ASSERT_GE(s.x, 0);
      ASSERT_LE(s.x + s.width, 320);
      ASSERT_GE(s.y, 0);
      ASSERT_LT(s.y, 200);
      for (int i = 0; i < s.width; ++i)
        got[{s.x + i, s.y}] = static_cast<int32_t>(s.u + static_cast<int64_t>(i) * s.dudx);
    });
    ASSERT_EQ(got, expected) << "triangle " << n;
  }
}

TEST(Rasterizer, PresteppingStartsEachScanlineAtItsFirstPixelsTexel) {
  // u = x: after pre-stepping, the first pixel's u is its column (section 15).
  const Tri t{{{20, 10, 20 * 64, 0}, {301, 77, 301 * 64, 0}, {57, 190, 57 * 64, 0}}};
  for (bool prestep : {false, true}) {
    RasterOptions o;
    o.prestep = prestep;
    int32_t worst = 0;
    draw_texture_triangle(
        t, o, [&](const Span& s) { worst = std::max(worst, std::abs(s.u - s.x * 65536)); });
    if (prestep)
      EXPECT_LT(worst, 1024);
    else
      EXPECT_GT(worst, 16384);  // without it the start is up to a whole texel off
  }
}

TEST(Rasterizer, ATriangleTallerThanTheScreenWalksOnlyTheScreensRows) {
  // Edges from y = -2.5e8 to 2.5e8 (as wide as the seed's 16:16 arithmetic allows), covering
  // the screen's rows: walked row by row this takes a second or more; the rows above the
  // screen are stepped over at once and those below never reached.
  const std::array<Vertex, 3> huge = {Vertex{160, -250'000'000, 0, 0},
                                      Vertex{16000, 250'000'000, 64, 0},
                                      Vertex{-16000, 250'000'000, 0, 64}};
  int rows = 0;
  const auto start = std::chrono::steady_clock::now();
  draw_texture_triangle(huge, {}, [&](const Span& s) {
    EXPECT_GE(s.y, 0);
    EXPECT_LT(s.y, 200);
    EXPECT_EQ(s.width, 320);
    ++rows;
  });
  EXPECT_EQ(rows, 200);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100));
}

TEST(Rasterizer, SteppingOverRowsAboveTheScreenGivesTheSpansOfWalkingThem) {
  // The same triangles clipped at row 0, and clipped at row -1000 (so every row is walked)
  // then cut at row 0: identical spans, across a change of edge section too.
  const std::array<Vertex, 3> tris[] = {
      {Vertex{10, -150, 0, 0}, Vertex{300, -20, 5000, 900}, Vertex{40, 180, 300, 7000}},
      {Vertex{10, -150, 0, 0}, Vertex{300, 60, 5000, 900}, Vertex{40, 180, 300, 7000}},
      {Vertex{-50, -7, 100, 100}, Vertex{330, -7, 9000, 100}, Vertex{160, 230, 4000, 9000}}};
  for (const auto& t : tris) {
    RasterOptions walked;
    walked.clip_top = -1000;
    std::vector<Span> a, b;
    draw_texture_triangle(t, {}, [&](const Span& s) { a.push_back(s); });
    draw_texture_triangle(t, walked, [&](const Span& s) {
      if (s.y >= 0) b.push_back(s);
    });
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].y, b[i].y);
      EXPECT_EQ(a[i].x, b[i].x);
      EXPECT_EQ(a[i].width, b[i].width);
      EXPECT_EQ(a[i].u, b[i].u);
      EXPECT_EQ(a[i].v, b[i].v);
    }
  }
}

TEST(ReferenceSpan, The24_8LoopReadsTheTexelAtTheWholeParts) {
  Texture tex;
  for (int v = 0; v < 256; ++v)
    for (int u = 0; u < 256; ++u)
      tex.texels[static_cast<size_t>(v * 256 + u)] = static_cast<uint8_t>(u ^ v);
  Frame f;
  // u from 16.5 in steps of 0.75, v = 32.25 in steps of 0.25 (16:16).
  span_24_8({3, 10, 4, 0x108000, 0x204000, 0xC000, 0x4000}, tex, f);
  EXPECT_EQ(f.at(10, 3), tex.at(16, 32));
  EXPECT_EQ(f.at(11, 3), tex.at(17, 32));  // u 17.25, v 32.5
  EXPECT_EQ(f.at(12, 3), tex.at(18, 32));  // u 18.0, v 32.75
  EXPECT_EQ(f.at(13, 3), tex.at(18, 33));  // u 18.75, v 33.0
  EXPECT_EQ(f.at(14, 3), 0);               // beyond the span
}

// Section 20: a tile of 8x4 texels is one 32-byte cache line, four rows of eight.
TEST(TiledTexture, ATileOf8By4TexelsIsOne32ByteLine) {
  for (int u0 : {0, 8, 248})
    for (int v0 : {0, 4, 252}) {
      const int line = tiled_offset(u0, v0);
      EXPECT_EQ(line % 32, 0);
      for (int v = 0; v < 4; ++v)
        for (int u = 0; u < 8; ++u) EXPECT_EQ(tiled_offset(u0 + u, v0 + v), line + v * 8 + u);
    }
}

// The reordered layout: the tiles of one 8-texel column follow each other down the texture.
TEST(TiledTexture, TilesAreStoredColumnByColumn) {
  EXPECT_EQ(tiled_offset(0, 4), 32);                           // the tile below the first
  EXPECT_EQ(tiled_offset(0, 252), 63 * 32);                    // the column's last tile
  EXPECT_EQ(tiled_offset(8, 0), 64 * 32);                      // the next column's first
  EXPECT_EQ(tiled_offset(256 + 3, -1), tiled_offset(3, 255));  // coordinates wrap at 256
}

TEST(TiledTexture, TheLayoutHoldsEveryTexelOnce) {
  Texture tex;
  for (size_t i = 0; i < tex.texels.size(); ++i)
    tex.texels[i] = static_cast<uint8_t>(i * 7 + (i >> 8));
  const std::vector<uint8_t> tiled = tiled_layout(tex);
  ASSERT_EQ(tiled.size(), tex.texels.size());
  for (int v = 0; v < 256; ++v)
    for (int u = 0; u < 256; ++u)
      ASSERT_EQ(tiled[static_cast<size_t>(tiled_offset(u, v))], tex.at(u, v));
}

// The frame of a tiled loop is the 16:16 loop's: the same texels, found in their tiles.
TEST(TiledTexture, TheTiledSpanDrawsThe16_16SpansTexels) {
  Texture tex;
  std::mt19937 rng(7);
  for (uint8_t& t : tex.texels) t = static_cast<uint8_t>(rng());
  const std::vector<uint8_t> tiled = tiled_layout(tex);
  Frame linear, tiles;
  for (int y = 0; y < 200; ++y) {
    const Span s{y,
                 5,
                 300,
                 static_cast<int32_t>(rng() % 0x1000000),
                 static_cast<int32_t>(rng() % 0x1000000),
                 static_cast<int32_t>(rng() % 0x40000) - 0x20000,
                 static_cast<int32_t>(rng() % 0x40000) - 0x20000};
    span_16_16(s, tex, linear);
    span_tiled(s, tiled, tiles);
  }
  EXPECT_EQ(tiles.pixels, linear.pixels);
  EXPECT_NE(tiled, tex.texels);  // the layouts differ, so the test can tell them apart
}

TEST(TiledTexture, TiledIsAReferenceKind) { EXPECT_EQ(parse_span_kind("tiled"), SpanKind::Tiled); }

// Texture steps so large that u and v pass 2^31 along an edge and across a span (an OBJ
// file found by the obj_scene fuzz target): the seed's 32-bit arithmetic wraps, and so must
// the reference's, without the signed overflow that the sanitized test run would stop at.
TEST(Rasterizer, HugeTextureStepsWrapAsThe32BitCodeDoes) {
  auto loaded =
      load_obj(std::string(P5SIM_SOURCE_DIR) + "/tests/workloads/inputs/huge_texture_steps.obj");
  ASSERT_TRUE(std::holds_alternative<Mesh>(loaded)) << std::get<std::string>(loaded);
  int spans = 0, wrapped = 0;
  for (const Triangle& t : project(std::get<Mesh>(loaded), Placement{})) {
    std::optional<int32_t> previous_v;  // the scanline above's, down the left edge
    draw_texture_triangle(t, RasterOptions{}, [&](const Span& s) {
      ++spans;
      // v stepped down the edge by less than 2^31 a line: a jump of more is a wrap.
      if (previous_v && std::abs(int64_t{s.v} - *previous_v) > (int64_t{1} << 31)) ++wrapped;
      previous_v = s.v;
      for (int i = 0; i < s.width; ++i) {
        const uint32_t u =
            static_cast<uint32_t>(s.u) + static_cast<uint32_t>(i) * static_cast<uint32_t>(s.dudx);
        const uint32_t v =
            static_cast<uint32_t>(s.v) + static_cast<uint32_t>(i) * static_cast<uint32_t>(s.dvdx);
        const TexelPos p = texel_16_16(s, i);
        ASSERT_EQ(p.u, static_cast<int>((u >> 16) & 0xFF));
        ASSERT_EQ(p.v, static_cast<int>((v >> 16) & 0xFF));
      }
    });
  }
  EXPECT_GT(spans, 10);
  EXPECT_GT(wrapped, 0);  // the file does reach the wrap
}

}  // namespace
}  // namespace p5::workloads
