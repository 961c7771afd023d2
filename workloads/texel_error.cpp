#include "workloads/texel_error.h"

#include <algorithm>
#include <cmath>

#include "workloads/perspective.h"

namespace p5::workloads {
namespace {

// The weights of the triangle's corners at screen point (x, y).
std::array<double, 3> barycentric(const Triangle& t, double x, double y) {
  const Vertex &a = t[0], &b = t[1], &d = t[2];
  const double den =
      static_cast<double>(b.x - a.x) * (d.y - a.y) - static_cast<double>(d.x - a.x) * (b.y - a.y);
  const double wb = ((x - a.x) * (d.y - a.y) - (d.x - a.x) * (y - a.y)) / den;
  const double wd = ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / den;
  return {1 - wb - wd, wb, wd};
}

// Distance between a texel index and an exact coordinate, on the 256-texel torus.
double wrapped(double exact, int texel) {
  const double d = std::fmod(std::fabs(exact - texel), 256);
  return std::min(d, 256 - d);
}

// The distance from the texel read to the ideal position, in texels.
double distance(const TexelCoord& ideal, const TexelPos& read) {
  return std::hypot(wrapped(std::floor(ideal.u), read.u), wrapped(std::floor(ideal.v), read.v));
}

}  // namespace

TexelCoord ideal_affine(const Triangle& t, double x, double y) {
  const auto w = barycentric(t, x, y);
  auto at = [&](int Vertex::*c) {
    return (w[0] * (t[0].*c) + w[1] * (t[1].*c) + w[2] * (t[2].*c)) / 64;
  };
  return {at(&Vertex::u), at(&Vertex::v)};
}

TexelCoord ideal_perspective(const Triangle& t, double x, double y) {
  const auto w = barycentric(t, x, y);
  const double inv_z = w[0] * t[0].inv_z + w[1] * t[1].inv_z + w[2] * t[2].inv_z;
  auto at = [&](int Vertex::*c) {
    return (w[0] * t[0].inv_z * (t[0].*c) + w[1] * t[1].inv_z * (t[1].*c) +
            w[2] * t[2].inv_z * (t[2].*c)) /
           (64 * inv_z);
  };
  return {at(&Vertex::u), at(&Vertex::v)};
}

TexelError texel_error(const Scene& scene, const RasterOptions& raster, SpanKind kind) {
  RasterOptions options = raster;
  options.clip_to(scene.screen);
  TexelError e;
  e.perspective_per_pixel.assign(
      static_cast<size_t>(scene.screen.width) * static_cast<size_t>(scene.screen.height), 0);
  double sum = 0, perspective_sum = 0;
  std::vector<int32_t> table;
  auto setup = [&](const TriangleSetup& t) {
    if (kind == SpanKind::Lookup) table = lookup_table(t, lookup_table_length(t, scene.screen));
  };
  std::vector<TexelPos> perspective;
  for (const Triangle& t : scene.triangles) {
    const PerspectivePlanes planes = perspective_planes(t);
    const bool has_area = (t[1].x - t[0].x) * int64_t{t[2].y - t[0].y} !=
                          (t[2].x - t[0].x) * int64_t{t[1].y - t[0].y};
    draw_texture_triangle(t, options, setup, [&](const Span& s) {
      if (!has_area) return;
      if (is_perspective(kind))
        perspective = perspective_texels(kind, perspective_span(planes, s.x, s.y), s.width);
      for (int i = 0; i < s.width; ++i) {
        const TexelPos p =
            is_perspective(kind)          ? perspective[static_cast<size_t>(i)]
            : kind == SpanKind::Fixed24_8 ? texel_24_8(s, i)
            : kind == SpanKind::Fixed16_16 || kind == SpanKind::Tiled ? texel_16_16(s, i)
            : kind == SpanKind::PalmerRightToLeft ? texel_palmer(s, PalmerDirection::RightToLeft, i)
            : kind == SpanKind::PalmerLeftToRight ? texel_palmer(s, PalmerDirection::LeftToRight, i)
                                                  : texel_lookup(s, table, i);
        const double d = distance(ideal_affine(t, s.x + i, s.y), p);
        const double dp = distance(ideal_perspective(t, s.x + i, s.y), p);
        sum += d;
        perspective_sum += dp;
        e.max = std::max(e.max, d);
        e.perspective_max = std::max(e.perspective_max, dp);
        e.perspective_per_pixel[static_cast<size_t>(s.y * scene.screen.width + s.x + i)] =
            static_cast<float>(dp);
        ++e.pixels;
      }
    });
  }
  if (e.pixels) {
    e.mean = sum / static_cast<double>(e.pixels);
    e.perspective_mean = perspective_sum / static_cast<double>(e.pixels);
  }
  return e;
}

}  // namespace p5::workloads
