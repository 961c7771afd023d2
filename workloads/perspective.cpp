#include "workloads/perspective.h"

#include <algorithm>
#include <bit>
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

namespace {

// FISTP m32 under rounding toward zero.
int32_t fistp32_chop(long double x) {
  if (!(x > -2147483649.0L && x < 2147483648.0L)) return INT32_MIN;
  return static_cast<int32_t>(x);
}

// The host's x87 control word, set for a scope and restored (inline asm: C++ has no
// precision control).
class X87ControlWord {
 public:
  explicit X87ControlWord(uint16_t cw) {
    asm volatile("fnstcw %0" : "=m"(saved_));
    asm volatile("fldcw %0" : : "m"(cw));
  }
  ~X87ControlWord() { asm volatile("fldcw %0" : : "m"(saved_)); }
  X87ControlWord(const X87ControlWord&) = delete;
  X87ControlWord& operator=(const X87ControlWord&) = delete;

 private:
  uint16_t saved_;
};
constexpr uint16_t kSingleChop = 0x0C7F;  // 24-bit precision, toward zero, all masked

// Out of line, so that no x87 operation of it moves past the control word's change.
// The magic-number conversion: x + 1.5 * 2^36 rounded to a double (53-bit precision), whose
// low dword is x * 65536 rounded to nearest.
int32_t magic_16_16(long double x) {
  const double d = static_cast<double>(x + 0x1.8p36L);
  return static_cast<int32_t>(static_cast<uint32_t>(std::bit_cast<uint64_t>(d)));
}
constexpr uint16_t kDoubleNearest = 0x027F;  // 53-bit precision, to nearest, all masked

// 16:16 texels from (u, v) by (du, dv), wrapping like the loops' registers.
void linear_texels(uint32_t u, uint32_t v, int32_t du, int32_t dv, int length,
                   std::vector<TexelPos>& texels) {
  for (int i = 0; i < length; ++i) {
    texels.push_back({static_cast<int>(u >> 16 & 0xFF), static_cast<int>(v >> 16 & 0xFF)});
    u += static_cast<uint32_t>(du);
    v += static_cast<uint32_t>(dv);
  }
}

[[gnu::noinline]] std::vector<TexelPos> segment_texels(const PerspectiveSpan& s, int width,
                                                       int segment, bool magic) {
  const int shift = std::countr_zero(static_cast<unsigned>(segment));
  std::vector<TexelPos> texels;
  texels.reserve(static_cast<size_t>(width));
  long double w = s.w, uw = s.uw, vw = s.vw;
  auto convert = [&](int32_t& u, int32_t& v) {
    const long double z = 1.0L / w;
    u = magic ? magic_16_16(z * uw) : fistp32_chop(z * uw * 65536.0L);
    v = magic ? magic_16_16(z * vw) : fistp32_chop(z * vw * 65536.0L);
  };
  auto step = [&](int pixels) {
    const long double n = pixels;
    w += n * s.dw;
    uw += n * s.duw;
    vw += n * s.dvw;
  };
  auto per_pixel = [segment, shift](int32_t end, int32_t start, int length) {
    const int32_t d = wrap(int64_t{end} - start);
    return length == segment ? d >> shift : d / length;
  };
  int32_t u = 0, v = 0, u_end = 0, v_end = 0;
  convert(u, v);
  int left = width, length = std::min(left, segment);
  step(length);
  convert(u_end, v_end);
  for (;;) {
    const int32_t du = per_pixel(u_end, u, length), dv = per_pixel(v_end, v, length);
    left -= length;
    const int next = std::min(left, segment);
    if (left > 0) step(next);
    linear_texels(static_cast<uint32_t>(u), static_cast<uint32_t>(v), du, dv, length, texels);
    u = u_end;
    v = v_end;
    if (left == 0) break;
    convert(u_end, v_end);
    length = next;
  }
  return texels;
}

[[gnu::noinline]] std::vector<TexelPos> unrolled_texels(const PerspectiveSpan& s, int width) {
  constexpr int kSegment = 16;
  std::vector<TexelPos> texels;
  texels.reserve(static_cast<size_t>(width));
  if (width == 1) {  // one pixel: its texel from 65536 / w
    const long double z = 65536.0L / s.w;
    const int32_t u = fistp32_chop(z * s.uw), v = fistp32_chop(z * s.vw);
    texels.push_back({u >> 16 & 0xFF, v >> 16 & 0xFF});
    return texels;
  }
  // A segment of n pixels ends p pixels on, n rounded up to a power of two.
  auto end_of = [](int n) { return static_cast<int>(std::bit_ceil(static_cast<unsigned>(n))); };
  int left = width, length = std::min(left, kSegment), p = end_of(length);
  left -= length;
  // In the loop's order: the first segment's end, one divide for the reciprocals (times
  // 65536) at the start and at that end, the start converted.
  const long double w0 = s.w;
  long double w = p * static_cast<long double>(s.dw) + w0;
  const long double r = 65536.0L / (w0 * w);
  long double uu = p * static_cast<long double>(s.duw) + s.uw;
  long double vv = p * static_cast<long double>(s.dvw) + s.vw;
  const long double z0 = r * w;
  long double z = r * w0;
  int32_t u = fistp32_chop(z0 * s.uw), v = fistp32_chop(z0 * s.vw);
  for (;;) {
    const int shift = std::countr_zero(static_cast<unsigned>(p));
    const int32_t u_end = fistp32_chop(z * uu), v_end = fistp32_chop(z * vv);
    const int32_t du = wrap(int64_t{u_end} - u) >> shift, dv = wrap(int64_t{v_end} - v) >> shift;
    const int drawn = length;
    if (left > 0) {
      length = std::min(left, kSegment);
      left -= length;
      p = end_of(length);
      w += p * static_cast<long double>(s.dw);
      uu += p * static_cast<long double>(s.duw);
      vv += p * static_cast<long double>(s.dvw);
      z = 65536.0L / w;
    } else {
      length = 0;
    }
    linear_texels(static_cast<uint32_t>(u), static_cast<uint32_t>(v), du, dv, drawn, texels);
    if (length == 0) return texels;
    u = u_end;
    v = v_end;
  }
}

}  // namespace

std::vector<TexelPos> perspective_unrolled_texels(const PerspectiveSpan& s, int width) {
  const X87ControlWord loops(kSingleChop);
  return unrolled_texels(s, width);
}

std::vector<TexelPos> perspective_segment_texels(const PerspectiveSpan& s, int width, int segment,
                                                 bool magic) {
  const X87ControlWord loops(magic ? kDoubleNearest : kSingleChop);
  return segment_texels(s, width, segment, magic);
}

bool is_perspective(SpanKind kind) {
  return kind == SpanKind::PerspectiveFdiv || kind == SpanKind::Perspective16 ||
         kind == SpanKind::Perspective8 || kind == SpanKind::Perspective4Magic ||
         kind == SpanKind::Perspective16Unrolled;
}

std::vector<TexelPos> perspective_texels(SpanKind kind, const PerspectiveSpan& s, int width) {
  switch (kind) {
    case SpanKind::Perspective16: return perspective_segment_texels(s, width, 16);
    case SpanKind::Perspective8: return perspective_segment_texels(s, width, 8);
    case SpanKind::Perspective4Magic: return perspective_segment_texels(s, width, 4, true);
    case SpanKind::Perspective16Unrolled: return perspective_unrolled_texels(s, width);
    default: return perspective_fdiv_texels(s, width);
  }
}

void span_perspective(SpanKind kind, const Span& s, const PerspectiveSpan& p, const Texture& t,
                      Frame& f) {
  const std::vector<TexelPos> texels = perspective_texels(kind, p, s.width);
  for (int i = 0; i < s.width; ++i) {
    const TexelPos& q = texels[static_cast<size_t>(i)];
    f.at(s.x + i, s.y) = t.at(q.u, q.v);
  }
}

}  // namespace p5::workloads
