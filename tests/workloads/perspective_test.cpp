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

}  // namespace
}  // namespace p5::workloads
