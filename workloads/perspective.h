#pragma once
#include <vector>

#include "workloads/reference_spans.h"
#include "workloads/scene.h"

namespace p5::workloads {

// A triangle's 1/z, u/z and v/z (u and v in texels) as planes on the screen: each is
// exactly linear in x and y, from the vertices' inv_z (P = at + ddx (x - x0) + ddy (y - y0)
// from the first vertex), in double.
struct PerspectivePlanes {
  struct Plane {
    double at = 0, ddx = 0, ddy = 0;
  };
  int x0 = 0, y0 = 0;
  Plane w, uw, vw;  // 1/z, u/z, v/z
};
PerspectivePlanes perspective_planes(const Triangle& t);

// What the harness stores for a perspective loop before a scanline (asm/span_contract.inc):
// the values at the first pixel's top-left corner, where fatmap samples, and their steps per
// pixel, in single precision as the loop loads them.
struct PerspectiveSpan {
  float w, uw, vw;
  float dw, duw, dvw;
};
PerspectiveSpan perspective_span(const PerspectivePlanes& p, int x, int y);

// The texels that asm/tmap_persp_fdiv.asm reads, pixel by pixel, computed as its x87
// instructions compute them (the host's long double is the x87's 80-bit format, and its
// control word the FNINIT one the loop keeps: 64-bit precision, rounding to nearest): w,
// u/z and v/z kept in registers and stepped by the single-precision steps, z = 1 / w per
// pixel, u = u/z * z - 1/2 and v likewise converted by FISTP to the nearest integer, which
// is the texel the point lies in.
std::vector<TexelPos> perspective_fdiv_texels(const PerspectiveSpan& s, int width);

// The texels that asm/tmap_persp16.asm, tmap_persp8.asm and tmap_persp4.asm read
// (asm/persp_segments.inc):
// one divide per `segment` pixels (a power of two), u and v stepped linearly (16:16) in
// between, with the x87 at single precision and rounding toward zero, as the loop sets
// them (FLDCW) for its span. Per segment: z = 1 / w at the segment's end, u = (z * u/z) *
// 65536 and v likewise converted by FISTP (truncated); the steps are the difference to the
// segment's start over its length (an arithmetic shift for a whole segment, IDIV for the
// last, shorter one), each segment starting exactly at the previous one's end. w, u/z and
// v/z move to a segment's end by adding its length times their steps.
// With `magic`, as asm/tmap_persp4.asm (MAGIC_CONVERSION): 53-bit precision and rounding
// to nearest, and u and v converted by adding 1.5 * 2^36 and taking the low dword of the
// double, which is (z * u/z) * 65536 rounded to the nearest integer.
std::vector<TexelPos> perspective_segment_texels(const PerspectiveSpan& s, int width, int segment,
                                                 bool magic = false);

// The texels that asm/tmap_persp_unrolled.asm reads: perspective_segment_texels' arithmetic
// for 16-pixel segments (single precision, toward zero) with two changes. The span's
// first two reciprocals come from one divide: r = 1 / (w1 * w0), 1/w0 = r * w1 and 1/w1 =
// w0 * r, w1 = 16 * dw + w0. And every segment ends 16 pixels on, the last one too, past
// the span's end when it is shorter: its steps are those of a whole segment, a shift.
// u/z and v/z are kept times 65536, which changes no rounding.
std::vector<TexelPos> perspective_unrolled_texels(const PerspectiveSpan& s, int width);

// The perspective family's reference kinds (their loops get the contract's floats), and
// the texels a kind's loop reads on a span, which span_perspective draws.
bool is_perspective(SpanKind kind);
std::vector<TexelPos> perspective_texels(SpanKind kind, const PerspectiveSpan& s, int width);
void span_perspective(SpanKind kind, const Span& s, const PerspectiveSpan& p, const Texture& t,
                      Frame& f);

// FISTP m32 of an x87 value under rounding to nearest: the integer indefinite (INT32_MIN)
// when it does not fit.
int32_t fistp32(long double x);

}  // namespace p5::workloads
