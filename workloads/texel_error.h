#pragma once
#include "workloads/reference_spans.h"
#include "workloads/scene.h"

namespace p5::workloads {

// The exact texture position (in texels, not wrapped) of a triangle at a screen point.
struct TexelCoord {
  double u = 0, v = 0;
};
// fatmap's mapping, exactly: u and v interpolated linearly on the screen.
TexelCoord ideal_affine(const Triangle& t, double x, double y);
// What the viewer sees: u/z, v/z and 1/z interpolated linearly on the screen, u and v
// their quotients (the vertices' inv_z); the same as affine where the depth is constant.
TexelCoord ideal_perspective(const Triangle& t, double x, double y);

// How far a loop's texels are from the ideal mappers: for every pixel drawn, the distance
// (in texels, wrapping at 256) between the texel the loop reads and the exact u, v of the
// triangle at that pixel's top-left corner, where fatmap samples. Against the affine
// mapper it measures the loop's fixed-point arithmetic; against the perspective mapper,
// also what affine mapping itself gets wrong. The pixels that the seed's rasterizer draws
// for a triangle of no area (corners on one line once rounded to pixels) have no ideal
// position and are left out.
struct TexelError {
  double mean = 0, max = 0;                          // against ideal_affine
  double perspective_mean = 0, perspective_max = 0;  // against ideal_perspective
  uint64_t pixels = 0;
  // Per pixel of the scene's screen, row by row: the distance from ideal_perspective of
  // the last span that drew it (0 where none did).
  std::vector<float> perspective_per_pixel;
};
// Clipped to the scene's screen whatever `options` says.
TexelError texel_error(const Scene& scene, const RasterOptions& options, SpanKind kind);

}  // namespace p5::workloads
