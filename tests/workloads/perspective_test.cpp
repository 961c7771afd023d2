// The perspective family's reference: the planes of 1/z, u/z and v/z, the values a loop is
// given per scanline, and the one-divide-per-pixel arithmetic as the x87 computes it.
#include "workloads/perspective.h"

#include <gtest/gtest.h>

#include <cmath>

#include "workloads/scene.h"

namespace p5::workloads {
namespace {

TEST(PerspectivePlanes, ReproduceTheVertices) {
  const Triangle t{Vertex{10, 20, 64 * 5, 64 * 7, 0.5}, Vertex{200, 40, 64 * 250, 64 * 3, 0.25},
                   Vertex{60, 180, 64 * 30, 64 * 200, 0.125}};
  const PerspectivePlanes p = perspective_planes(t);
  for (const Vertex& v : t) {
    auto at = [&](const PerspectivePlanes::Plane& q) {
      return q.at + q.ddx * (v.x - p.x0) + q.ddy * (v.y - p.y0);
    };
    EXPECT_NEAR(at(p.w), v.inv_z, 1e-12);
    EXPECT_NEAR(at(p.uw), v.inv_z * v.u / 64, 1e-9);
    EXPECT_NEAR(at(p.vw), v.inv_z * v.v / 64, 1e-9);
  }
  const PerspectiveSpan s = perspective_span(p, 200, 40);
  EXPECT_FLOAT_EQ(s.w, 0.25f);
  EXPECT_FLOAT_EQ(s.uw / s.w, 250.0f);
  EXPECT_FLOAT_EQ(s.dw, static_cast<float>(p.w.ddx));
}

// The loop subtracts a half before FISTP rounds to nearest: the texel the point lies in.
TEST(PerspectiveFdiv, ReadsTheTexelThePointLiesIn) {
  // 1/z = 0.5: u = 2 u/z; u/z from 10.2 in steps of 0.25 gives u = 20.4, 20.9, 21.4, ...
  const PerspectiveSpan s{0.5f, 10.2f, 3.9f, 0, 0.25f, 0};
  const auto texels = perspective_fdiv_texels(s, 4);
  ASSERT_EQ(texels.size(), 4u);
  EXPECT_EQ(texels[0].u, 20);
  EXPECT_EQ(texels[1].u, 20);
  EXPECT_EQ(texels[2].u, 21);
  EXPECT_EQ(texels[3].u, 21);
  EXPECT_EQ(texels[0].v, 7);  // 7.8
}

TEST(PerspectiveFdiv, AnIntegerThatDoesNotFitIsTheIndefinite) {
  EXPECT_EQ(fistp32(3e9L), INT32_MIN);
  EXPECT_EQ(fistp32(-3e9L), INT32_MIN);
  EXPECT_EQ(fistp32(2.5L), 2);  // to even
  EXPECT_EQ(fistp32(-2147483648.0L), INT32_MIN);
}

// The x87 keeps w, u/z and v/z in 80 bits between the steps and rounds the divide and the
// products to 64 bits: computing in C++ floats instead picks other texels on the floor,
// which is why the reference follows the x87 (the loop matches it: render tests).
TEST(PerspectiveFdiv, AFloatReferenceWouldDifferOnTheFloor) {
  const Scene floor = *builtin_scene("floor");
  uint64_t pixels = 0, differ = 0;
  for (const Triangle& t : floor.triangles) {
    const PerspectivePlanes planes = perspective_planes(t);
    draw_texture_triangle(t, {}, [&](const Span& sp) {
      const PerspectiveSpan s = perspective_span(planes, sp.x, sp.y);
      const auto x87 = perspective_fdiv_texels(s, sp.width);
      float w = s.w, uw = s.uw, vw = s.vw;
      for (int i = 0; i < sp.width; ++i) {
        const float z = 1.0f / w;
        const int u = static_cast<int>(std::lrint(uw * z - 0.5f)) & 0xFF;
        const int v = static_cast<int>(std::lrint(z * vw - 0.5f)) & 0xFF;
        differ += u != x87[static_cast<size_t>(i)].u || v != x87[static_cast<size_t>(i)].v;
        ++pixels;
        vw += s.dvw;
        uw += s.duw;
        w += s.dw;
      }
    });
  }
  EXPECT_GT(pixels, 30000u);
  EXPECT_GT(differ, 10u);
}

uint16_t host_control_word() {
  uint16_t cw;
  asm volatile("fnstcw %0" : "=m"(cw));
  return cw;
}

// 1/z constant: u = 2 u/z exactly; 20 pixels are a segment of 16 and one of 4, each
// starting at the previous one's end, so the 17th pixel reads exactly u at pixel 16.
TEST(PerspectiveSegments, TheLastShorterSegmentStartsAtTheEndOfTheOneBefore) {
  const PerspectiveSpan s{0.5f, 10.0f, 5.0f, 0, 0.5f, 0.25f};  // u = 20 + i, v = 10 + i/2
  const uint16_t before = host_control_word();
  const auto texels = perspective_segment_texels(s, 20, 16);
  EXPECT_EQ(host_control_word(), before);  // the reference leaves the host's x87 as it was
  ASSERT_EQ(texels.size(), 20u);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(texels[static_cast<size_t>(i)].u, 20 + i) << i;
    EXPECT_EQ(texels[static_cast<size_t>(i)].v, 10 + i / 2) << i;
  }
}

// Single precision with rounding toward zero, as the loop sets it: the divide of 1 by 3
// truncated to 24 bits is below one third, so u = 3 * (1/3) * 65536 truncates to 65535:
// texel 0. At the host's default (64 bits, to nearest) it would be 65536: texel 1.
TEST(PerspectiveSegments, TheArithmeticIsSinglePrecisionTowardZero) {
  const PerspectiveSpan s{3.0f, 3.0f, 0, 0, 0, 0};
  EXPECT_EQ(perspective_segment_texels(s, 1, 16)[0].u, 0);
  EXPECT_EQ(perspective_fdiv_texels(s, 1)[0].u, 0);  // round(1 - 1/2) to even: 0 as well
}

// The magic number rounds u * 65536 to the nearest integer: 3 * (1/3) at 53 bits is within
// half a 16:16 unit of 1, so u is exactly 1.0 (texel 1), where truncation at single
// precision gives texel 0.
TEST(PerspectiveSegments, TheMagicNumberRoundsToNearestAtDoublePrecision) {
  const PerspectiveSpan s{3.0f, 3.0f, 0, 0, 0, 0};
  const uint16_t before = host_control_word();
  EXPECT_EQ(perspective_segment_texels(s, 1, 4, true)[0].u, 1);
  EXPECT_EQ(host_control_word(), before);
  EXPECT_EQ(perspective_segment_texels(s, 1, 4, false)[0].u, 0);
}

// The unrolled loop's arithmetic with 1/z constant: u = 2 u/z and v likewise, exactly, at
// every width: one pixel, a short segment, whole segments and a shorter last one.
TEST(PerspectiveUnrolled, IsExactWhereUAndVAreLinear) {
  const PerspectiveSpan s{0.5f, 10.0f, 5.0f, 0, 0.5f, 0.25f};  // u = 20 + i, v = 10 + i/2
  const uint16_t before = host_control_word();
  for (int width = 1; width <= 40; ++width) {
    const auto texels = perspective_unrolled_texels(s, width);
    ASSERT_EQ(texels.size(), static_cast<size_t>(width));
    for (int i = 0; i < width; ++i) {
      EXPECT_EQ(texels[static_cast<size_t>(i)].u, 20 + i) << width << " " << i;
      EXPECT_EQ(texels[static_cast<size_t>(i)].v, 10 + i / 2) << width << " " << i;
    }
  }
  EXPECT_EQ(host_control_word(), before);
}

// A segment of n pixels ends where one of n rounded up to a power of two does: a span of
// 5 pixels reads the first 5 texels of a span of 8, with 1/z changing along it.
TEST(PerspectiveUnrolled, AShortSegmentEndsAtThePowerOfTwoAboveIt) {
  const PerspectiveSpan s{0.5f, 10.0f, 5.0f, 0.1f, 9.0f, 3.0f};
  for (const auto& [n, p] : {std::pair{2, 2}, std::pair{3, 4}, std::pair{5, 8}, std::pair{9, 16}}) {
    const auto shorter = perspective_unrolled_texels(s, n);
    const auto whole = perspective_unrolled_texels(s, p);
    for (int i = 0; i < n; ++i) {
      EXPECT_EQ(shorter[static_cast<size_t>(i)].u, whole[static_cast<size_t>(i)].u) << n;
      EXPECT_EQ(shorter[static_cast<size_t>(i)].v, whole[static_cast<size_t>(i)].v) << n;
    }
  }
  // Not so with persp16's last segment, which ends at the span's end.
  const auto five = perspective_segment_texels(s, 5, 16),
             eight = perspective_segment_texels(s, 8, 16);
  bool differ = false;
  for (int i = 0; i < 5; ++i)
    differ |= five[static_cast<size_t>(i)].u != eight[static_cast<size_t>(i)].u ||
              five[static_cast<size_t>(i)].v != eight[static_cast<size_t>(i)].v;
  EXPECT_TRUE(differ);
}

}  // namespace
}  // namespace p5::workloads
