#include "workloads/perspective.h"

#include <cmath>

namespace p5::workloads {

PerspectivePlanes perspective_planes(const Triangle& t) {
  const Vertex &a = t[0], &b = t[1], &c = t[2];
  const double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
  const double den = bx * cy - cx * by;
  auto plane = [&](double qa, double qb, double qc) {
    PerspectivePlanes::Plane p;
    p.at = qa;
    if (den != 0) {
      p.ddx = ((qb - qa) * cy - (qc - qa) * by) / den;
      p.ddy = ((qc - qa) * bx - (qb - qa) * cx) / den;
    }
    return p;
  };
  PerspectivePlanes p;
  p.x0 = a.x;
  p.y0 = a.y;
  p.w = plane(a.inv_z, b.inv_z, c.inv_z);
  p.uw = plane(a.inv_z * a.u / 64, b.inv_z * b.u / 64, c.inv_z * c.u / 64);
  p.vw = plane(a.inv_z * a.v / 64, b.inv_z * b.v / 64, c.inv_z * c.v / 64);
  return p;
}

PerspectiveSpan perspective_span(const PerspectivePlanes& p, int x, int y) {
  auto at = [&](const PerspectivePlanes::Plane& q) {
    return static_cast<float>(q.at + q.ddx * (x - p.x0) + q.ddy * (y - p.y0));
  };
  return {at(p.w),
          at(p.uw),
          at(p.vw),
          static_cast<float>(p.w.ddx),
          static_cast<float>(p.uw.ddx),
          static_cast<float>(p.vw.ddx)};
}

int32_t fistp32(long double x) {
  if (!(x >= -2147483648.5L && x < 2147483647.5L)) return INT32_MIN;
  return static_cast<int32_t>(std::llrint(x));
}

std::vector<TexelPos> perspective_fdiv_texels(const PerspectiveSpan& s, int width) {
  std::vector<TexelPos> texels;
  texels.reserve(static_cast<size_t>(width));
  long double w = s.w, uw = s.uw, vw = s.vw;
  for (int i = 0; i < width; ++i) {
    const long double z = 1.0L / w;
    const int32_t u = fistp32(uw * z - 0.5L), v = fistp32(z * vw - 0.5L);
    texels.push_back({u & 0xFF, v & 0xFF});
    vw += s.dvw;
    uw += s.duw;
    w += s.dw;
  }
  return texels;
}

void span_perspective_fdiv(const Span& s, const PerspectiveSpan& p, const Texture& t, Frame& f) {
  const std::vector<TexelPos> texels = perspective_fdiv_texels(p, s.width);
  for (int i = 0; i < s.width; ++i) {
    const TexelPos& q = texels[static_cast<size_t>(i)];
    f.at(s.x + i, s.y) = t.at(q.u, q.v);
  }
}

}  // namespace p5::workloads
