#pragma once
#include "workloads/reference_spans.h"
#include "workloads/scene.h"

namespace p5::workloads {

// How far a loop's texels are from an ideal floating-point affine mapper: for every pixel
// drawn, the distance (in texels, wrapping at 256) between the texel the loop reads and
// the exact u, v of the triangle at that pixel's top-left corner, where fatmap samples.
struct TexelError {
  double mean = 0;
  double max = 0;
  uint64_t pixels = 0;
};
TexelError texel_error(const Scene& scene, const RasterOptions& options, SpanKind kind);

}  // namespace p5::workloads
