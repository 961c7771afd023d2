#include "workloads/rasterizer.h"

#include <algorithm>
#include <cstdlib>

namespace p5::workloads {
namespace {

struct Edge {
  const Vertex* chain[3] = {};
  int section = 0;
  int height = 0;
  int32_t x = 0, dx = 0;
  int32_t u = 0, du = 0, v = 0, dv = 0;

  // Sets up the section from chain[section] to chain[section - 1]; 0 for zero height.
  int begin_section(bool with_uv) {
    const Vertex* a = chain[section];
    const Vertex* b = chain[section - 1];
    height = b->y - a->y;
    if (height == 0) return 0;
    dx = wrap(static_cast<int64_t>(b->x - a->x) * 65536 / height);
    x = wrap(static_cast<int64_t>(a->x) * 65536);
    if (with_uv) {
      du = wrap(static_cast<int64_t>(b->u - a->u) * 1024 / height);
      u = wrap(static_cast<int64_t>(a->u) * 1024);
      dv = wrap(static_cast<int64_t>(b->v - a->v) * 1024 / height);
      v = wrap(static_cast<int64_t>(a->v) * 1024);
    }
    return height;
  }
  // Steps one scanline down; false when the edge has no sections left.
  bool step(bool with_uv) {
    if (--height <= 0) {
      if (--section <= 0) return false;
      return begin_section(with_uv) > 0;
    }
    x = wrap(int64_t{x} + dx);
    if (with_uv) {
      u = wrap(int64_t{u} + du);
      v = wrap(int64_t{v} + dv);
    }
    return true;
  }
  // n steps at once, as n calls of step() compute them (the 16:16 sums wrap alike);
  // false when the edge ends on the way.
  bool skip(int64_t n, bool with_uv) {
    while (n >= height) {
      n -= height;
      if (--section <= 0 || begin_section(with_uv) <= 0) return false;
    }
    height -= static_cast<int>(n);
    x = wrap(x + n * dx);
    if (with_uv) {
      u = wrap(u + n * du);
      v = wrap(v + n * dv);
    }
    return true;
  }
};

// Mark Pursey's gradient: ((At-Ct)(By-Cy) - (Bt-Ct)(Ay-Cy)) / ((Ax-Cx)(By-Cy) - (Bx-Cx)(Ay-Cy)),
// t in 26:6, result in 16:16.
int32_t pursey_delta(const Vertex& a, const Vertex& b, const Vertex& c, int Vertex::*t) {
  const int64_t num = static_cast<int64_t>(a.*t - c.*t) * (b.y - c.y) -
                      static_cast<int64_t>(b.*t - c.*t) * (a.y - c.y);
  const int64_t den =
      static_cast<int64_t>(a.x - c.x) * (b.y - c.y) - static_cast<int64_t>(b.x - c.x) * (a.y - c.y);
  return den == 0 ? 0 : wrap(num * 1024 / den);
}

}  // namespace

int32_t shl10idiv(int32_t x, int32_t y) { return wrap(static_cast<int64_t>(x) * 1024 / y); }

int draw_texture_triangle(const std::array<Vertex, 3>& vertices, const RasterOptions& o,
                          const SpanSink& sink) {
  return draw_texture_triangle(vertices, o, nullptr, sink);
}

int draw_texture_triangle(const std::array<Vertex, 3>& vertices, const RasterOptions& o,
                          const SetupSink& on_setup, const SpanSink& sink) {
  const Vertex* v1 = &vertices[0];
  const Vertex* v2 = &vertices[1];
  const Vertex* v3 = &vertices[2];
  if (v1->y > v2->y) std::swap(v1, v2);
  if (v1->y > v3->y) std::swap(v1, v3);
  if (v2->y > v3->y) std::swap(v2, v3);

  const int height = v3->y - v1->y;
  if (height == 0) return 0;
  const int32_t temp = wrap(static_cast<int64_t>(v2->y - v1->y) * 65536 / height);
  int32_t longest = wrap(static_cast<int64_t>(temp) * (v3->x - v1->x) +
                         static_cast<int64_t>(v1->x - v2->x) * 65536);
  if (longest == 0) return 0;

  Edge left, right;
  if (longest < 0) {  // the middle vertex is on the right
    right.chain[0] = v3, right.chain[1] = v2, right.chain[2] = v1, right.section = 2;
    left.chain[0] = v3, left.chain[1] = v1, left.section = 1;
    if (left.begin_section(true) <= 0) return 0;
    if (right.begin_section(false) <= 0) {
      --right.section;
      if (right.begin_section(false) <= 0) return 0;
    }
    longest = std::min(longest, -0x1000);  // keeps the divides below from overflowing
  } else {
    left.chain[0] = v3, left.chain[1] = v2, left.chain[2] = v1, left.section = 2;
    right.chain[0] = v3, right.chain[1] = v1, right.section = 1;
    if (right.begin_section(false) <= 0) return 0;
    if (left.begin_section(true) <= 0) {
      --left.section;
      if (left.begin_section(true) <= 0) return 0;
    }
    longest = std::max(longest, 0x1000);
  }

  int32_t dudx, dvdx;
  if (o.formula == DeltaFormula::Pursey) {
    dudx = pursey_delta(*v1, *v2, *v3, &Vertex::u);
    dvdx = pursey_delta(*v1, *v2, *v3, &Vertex::v);
  } else {
    dudx = shl10idiv(wrap(static_cast<int64_t>(temp) * (v3->u - v1->u) +
                          static_cast<int64_t>(v1->u - v2->u) * 65536),
                     longest);
    dvdx = shl10idiv(wrap(static_cast<int64_t>(temp) * (v3->v - v1->v) +
                          static_cast<int64_t>(v1->v - v2->v) * 65536),
                     longest);
  }

  if (on_setup) {
    // |longest| is the longest scanline in 16:16; before the divide guard changed it.
    const int64_t width = std::abs(static_cast<int64_t>(temp) * (v3->x - v1->x) +
                                   static_cast<int64_t>(v1->x - v2->x) * 65536);
    on_setup({dudx, dvdx, static_cast<int>((width + 0xFFFF) >> 16) + 1});
  }
  int drawn = 0;
  int y = v1->y;
  // Rows above the clip window are stepped over at once, rows below it not walked: a
  // triangle thousands of rows tall costs what its visible rows cost.
  if (o.clip && y < o.clip_top) {
    const int64_t rows = int64_t{o.clip_top} - y;
    if (!left.skip(rows, true) || !right.skip(rows, false)) return 0;
    y = o.clip_top;
  }
  for (;; ++y) {
    if (o.clip && y >= o.clip_bottom) break;
    Span s{y, left.x >> 16, (right.x >> 16) - (left.x >> 16), left.u, left.v, dudx, dvdx};
    if (o.prestep) {
      const int64_t cut = left.x & 0xFFFF;  // the fraction of x the truncation dropped
      s.u = wrap(s.u - (static_cast<int64_t>(dudx) * cut >> 16));
      s.v = wrap(s.v - (static_cast<int64_t>(dvdx) * cut >> 16));
    }
    bool visible = s.width > 0;
    if (visible && o.clip) {
      visible = y >= o.clip_top && y < o.clip_bottom;
      const int end = std::min(s.x + s.width, o.clip_right);
      if (s.x < o.clip_left) {
        const int skip = o.clip_left - s.x;
        s.u = wrap(s.u + static_cast<int64_t>(skip) * dudx);
        s.v = wrap(s.v + static_cast<int64_t>(skip) * dvdx);
        s.x = o.clip_left;
      }
      s.width = end - s.x;
      visible = visible && s.width > 0;
    }
    if (visible) {
      sink(s);
      ++drawn;
    }
    if (!left.step(true) || !right.step(false)) break;
  }
  return drawn;
}

}  // namespace p5::workloads
