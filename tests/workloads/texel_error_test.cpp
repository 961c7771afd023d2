// Accuracy against an ideal floating-point mapper: 8-bit fractions make "shaky textures"
// (fatmap.txt section 4), 16:16 interpolation does better.
#include "workloads/texel_error.h"

#include <gtest/gtest.h>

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
