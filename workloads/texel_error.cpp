#include "workloads/texel_error.h"

#include <algorithm>
#include <cmath>

namespace p5::workloads {
namespace {

// Texture coordinate t (26:6 at the vertices) at screen point (x, y), exact.
double affine(const Triangle& t, int Vertex::*c, double x, double y) {
  const Vertex &a = t[0], &b = t[1], &d = t[2];
  const double den =
      static_cast<double>(b.x - a.x) * (d.y - a.y) - static_cast<double>(d.x - a.x) * (b.y - a.y);
  const double wb = ((x - a.x) * (d.y - a.y) - (d.x - a.x) * (y - a.y)) / den;
  const double wd = ((b.x - a.x) * (y - a.y) - (x - a.x) * (b.y - a.y)) / den;
  return ((1 - wb - wd) * (a.*c) + wb * (b.*c) + wd * (d.*c)) / 64;
}

// Distance between a texel index and an exact coordinate, on the 256-texel torus.
double wrapped(double exact, int texel) {
  const double d = std::fmod(std::fabs(exact - texel), 256);
  return std::min(d, 256 - d);
}

}  // namespace

TexelError texel_error(const Scene& scene, const RasterOptions& options, SpanKind kind) {
  TexelError e;
  double sum = 0;
  std::vector<int32_t> table;
  auto setup = [&](const TriangleSetup& t) {
    if (kind == SpanKind::Lookup)
      table = lookup_table(t, std::min(t.longest_width, Frame::kWidth + 1));
  };
  for (const Triangle& t : scene.triangles)
    draw_texture_triangle(t, options, setup, [&](const Span& s) {
      for (int i = 0; i < s.width; ++i) {
        const TexelPos p =
            kind == SpanKind::Fixed24_8                               ? texel_24_8(s, i)
            : kind == SpanKind::Fixed16_16 || kind == SpanKind::Tiled ? texel_16_16(s, i)
            : kind == SpanKind::PalmerRightToLeft ? texel_palmer(s, PalmerDirection::RightToLeft, i)
            : kind == SpanKind::PalmerLeftToRight ? texel_palmer(s, PalmerDirection::LeftToRight, i)
                                                  : texel_lookup(s, table, i);
        const double du = wrapped(std::floor(affine(t, &Vertex::u, s.x + i, s.y)), p.u);
        const double dv = wrapped(std::floor(affine(t, &Vertex::v, s.x + i, s.y)), p.v);
        const double d = std::hypot(du, dv);
        sum += d;
        e.max = std::max(e.max, d);
        ++e.pixels;
      }
    });
  if (e.pixels) e.mean = sum / static_cast<double>(e.pixels);
  return e;
}

}  // namespace p5::workloads
