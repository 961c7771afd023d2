// Accuracy against an ideal floating-point mapper: 8-bit fractions make "shaky textures"
// (fatmap.txt section 4), 16:16 interpolation does better.
#include "workloads/texel_error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace p5::workloads {
namespace {

// With pre-stepping, so that the fractions' precision is what differs (without it the
// truncation of x dominates: up to one pixel's du).
TEST(TexelError, SixteenBitFractionsAreCloserToTheIdealMapperThanEightBit) {
  RasterOptions o;
  o.prestep = true;
  for (const char* name : {"quad45", "cube", "random"}) {
    const Scene s = *builtin_scene(name);
    const TexelError e8 = texel_error(s, o, SpanKind::Fixed24_8);
    const TexelError e16 = texel_error(s, o, SpanKind::Fixed16_16);
    EXPECT_GT(e8.pixels, 0u) << name;
    EXPECT_EQ(e8.pixels, e16.pixels) << name;
    EXPECT_LT(e16.mean, e8.mean) << name;
    EXPECT_LE(e16.max, e8.max + 1e-9) << name;
  }
}

TEST(TexelError, PresteppingRemovesTheTruncationError) {
  const Scene s = *builtin_scene("cube");
  RasterOptions pre;
  pre.prestep = true;
  EXPECT_GT(texel_error(s, {}, SpanKind::Fixed16_16).mean, 1.0);  // du is several texels per pixel
  EXPECT_LT(texel_error(s, pre, SpanKind::Fixed16_16).mean, 0.1);
}

TEST(TexelError, AnExactlyAffineMappingWithSixteenBitsIsAtMostATexelOff) {
  // u = x, v = y: the ideal texel of pixel (x, y) is (x, y).
  const Scene s{
      "identity",
      "",
      {{{{10, 10, 10 * 64, 10 * 64}, {250, 30, 250 * 64, 30 * 64}, {60, 190, 60 * 64, 190 * 64}}}}};
  const TexelError e = texel_error(s, {}, SpanKind::Fixed16_16);
  EXPECT_GT(e.pixels, 1000u);
  EXPECT_LE(e.max, 1.5);
  EXPECT_LT(e.mean, 0.7);
}

TEST(TexelError, TheLookupLoopIgnoresTheScanlinesStartingFractions) {
  // Section 14: always starting at the table's beginning distorts; pre-stepping cannot
  // help it, while it fixes the 24:8 loop.
  const Scene s = *builtin_scene("quad45");
  RasterOptions pre;
  pre.prestep = true;
  EXPECT_GT(texel_error(s, pre, SpanKind::Lookup).mean,
            texel_error(s, pre, SpanKind::Fixed24_8).mean);
}

// A floor (y = -1) seen from the camera's focal length 100: its points at depth z lie on
// row 100 + 100 / z, and u = 100 x + 128, v = 40 z. The perspective mapper finds, at every
// pixel, the texture position of the floor point seen through it; the affine one does not.
TEST(IdealPerspective, IsTheSurfaceSeenThroughEachPixel) {
  auto corner = [](double x, double z) {
    return Vertex{static_cast<int>(std::lround(160 + 100 * x / z)),
                  static_cast<int>(std::lround(100 + 100 / z)),
                  static_cast<int>(std::lround((100 * x + 128) * 64)),
                  static_cast<int>(std::lround(40 * z * 64)), 1 / z};
  };
  const Triangle t{corner(-1, 1), corner(1, 1), corner(-1, 5)};  // rows 200 and 120
  double worst_affine = 0;
  for (const auto& [px, py] : {std::pair{100, 190}, {130, 150}, {140, 125}, {120, 170}}) {
    const double z = 100.0 / (py - 100), x = (px - 160) * z / 100;
    const TexelCoord p = ideal_perspective(t, px, py);
    EXPECT_NEAR(p.u, 100 * x + 128, 1e-9) << px << "," << py;
    EXPECT_NEAR(p.v, 40 * z, 1e-9) << px << "," << py;
    const TexelCoord a = ideal_affine(t, px, py);
    worst_affine = std::max(worst_affine, std::fabs(a.v - 40 * z));
  }
  EXPECT_GT(worst_affine, 20);  // texels
}

// Where the depth is constant (the scenes made on the screen), the two yardsticks agree.
TEST(IdealPerspective, IsTheAffineMappingAtConstantDepth) {
  for (const char* name : {"quad45", "random"}) {
    const TexelError e = texel_error(*builtin_scene(name), {}, SpanKind::Fixed16_16);
    EXPECT_EQ(e.perspective_mean, e.mean) << name;
    EXPECT_EQ(e.perspective_max, e.max) << name;
  }
}

// The cube's faces recede: a 16:16 loop with pre-stepping is within a tenth of a texel of
// the affine mapper on average, and many texels from what the viewer sees.
TEST(TexelError, AffineMappingOfTheCubeIsFarFromThePerspectiveView) {
  RasterOptions pre;
  pre.prestep = true;
  const TexelError e = texel_error(*builtin_scene("cube"), pre, SpanKind::Fixed16_16);
  EXPECT_LT(e.mean, 0.1);
  EXPECT_GT(e.perspective_mean, 5);
  EXPECT_GT(e.perspective_max, e.max);
}

// Where perspective matters, affine mapping itself is the error: a 16:16 loop with
// pre-stepping stays within a tenth of a texel of the affine mapper, and tens of texels
// from what the viewer sees.
TEST(TexelError, OnThePerspectiveScenesAffineMappingIsTensOfTexelsOff) {
  RasterOptions pre;
  pre.prestep = true;
  for (const char* name : {"floor", "tunnel", "near_cube"}) {
    const TexelError e = texel_error(*builtin_scene(name), pre, SpanKind::Fixed16_16);
    EXPECT_LT(e.mean, 0.1) << name;
    EXPECT_GT(e.perspective_mean, 20) << name;
  }
}

TEST(ReferenceSpan, SixteenSixteenReadsTheWholeParts) {
  Texture tex;
  for (int i = 0; i < 256 * 256; ++i)
    tex.texels[static_cast<size_t>(i)] = static_cast<uint8_t>(i * 13);
  Frame f;
  span_16_16({0, 0, 3, 0x10FFFF, 0x200000, 0x8000, 0x18000}, tex, f);
  EXPECT_EQ(f.at(0, 0), tex.at(16, 32));
  EXPECT_EQ(f.at(1, 0), tex.at(17, 33));  // u 17.49, v 33.5
  EXPECT_EQ(f.at(2, 0), tex.at(17, 35));  // u 17.99, v 35.0
}

}  // namespace
}  // namespace p5::workloads
