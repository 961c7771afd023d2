#include "workloads/reference_spans.h"

namespace p5::workloads {

void span_24_8(const Span& s, const Texture& t, Frame& f) {
  int32_t u = s.u >> 8, v = s.v >> 8;
  const int32_t du = s.dudx >> 8, dv = s.dvdx >> 8;
  for (int i = 0; i < s.width; ++i) {
    f.at(s.x + i, s.y) = t.texels[static_cast<size_t>((v & 0xFF00) + ((u & 0xFF00) >> 8))];
    u += du;
    v += dv;
  }
}

}  // namespace p5::workloads
