#include "workloads/reference_spans.h"

namespace p5::workloads {

// Pixel i of a 24:8 loop: u and v stepped i times by the 24:8 deltas (which drop the low
// 8 bits of dudx, dvdx: the seed's "shaky textures").
TexelPos texel_24_8(const Span& s, int i) {
  const int32_t u = (s.u >> 8) + i * (s.dudx >> 8), v = (s.v >> 8) + i * (s.dvdx >> 8);
  return {(u >> 8) & 0xFF, (v >> 8) & 0xFF};
}

TexelPos texel_16_16(const Span& s, int i) {
  const int32_t u = s.u + i * s.dudx, v = s.v + i * s.dvdx;
  return {(u >> 16) & 0xFF, (v >> 16) & 0xFF};
}

namespace {

void draw(const Span& s, const Texture& t, Frame& f, TexelRule rule) {
  for (int i = 0; i < s.width; ++i) {
    const TexelPos p = rule(s, i);
    f.at(s.x + i, s.y) = t.at(p.u, p.v);
  }
}

}  // namespace

void span_24_8(const Span& s, const Texture& t, Frame& f) { draw(s, t, f, texel_24_8); }
void span_16_16(const Span& s, const Texture& t, Frame& f) { draw(s, t, f, texel_16_16); }

}  // namespace p5::workloads
