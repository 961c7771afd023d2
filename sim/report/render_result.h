#pragma once
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/diag.h"
#include "core/types.h"
#include "timing/stall_reason.h"
#include "workloads/texel_error.h"

namespace p5 {

// What `p5sim render` measured of one loop (RenderSession::render), for the report.
struct RenderResult {
  uint64_t triangles = 0;
  Cycle triangle_cycles = 0;  // in the `triangle` routine, when the loop has one
  uint64_t scanlines = 0;
  uint64_t pixels = 0;
  uint64_t mismatched_pixels = 0;
  Cycle cycles = 0;                 // in the span routine, its setup included
  double ticks_per_pixel = 0;       // cycles / pixels after the warm-up scanlines
  double ticks_per_pixel_cold = 0;  // cycles / pixels over every scanline
  // cycles = setup + per_pixel * width over the scanlines, least squares with both
  // terms >= 0; none when the widths cannot tell them apart (`no_fit` says why).
  struct CostFit {
    double per_pixel = 0;
    double per_scanline = 0;
  };
  std::optional<CostFit> fit;
  std::string no_fit;
  std::vector<uint64_t> width_histogram;  // scanlines by width (index = width)
  workloads::Screen screen;               // of the per-pixel maps below
  // Per frame pixel: whether a span of the reference rasterizer covers it.
  std::vector<uint8_t> drawn;
  // Per frame pixel: the clocks from the loop's previous write into its scanline to its
  // write of this pixel (a write of several pixels shares them), so the first pixel carries
  // the scanline's setup and the last the routine's exit; a span that writes none of its
  // pixels spreads its cycles over them.
  std::vector<Cycle> cycles_per_pixel;
  // Per frame pixel: its scanline's memory stall clocks (fills, write buffers, banks,
  // misalignment, code fetch) / width, to show where the misses fall. Per scanline: bulk
  // replays tell their stalls late, so the clock of a write does not place them.
  std::vector<Cycle> memory_cycles_per_pixel;
  double pair_rate = 0;  // of the span routines' instructions
  // The divides the span routines ran (FDIV, FDIVR, FIDIV, FIDIVR and the P forms), and the
  // stall clocks they caused (the FP waits and the multiplies held up for them): what the
  // integer work between them did not hide. Whole run.
  uint64_t divides = 0;
  uint64_t divide_exposed_clocks = 0;
  // Stall cycles per pixel by reason, in the span routines after the warm-up
  // (StallReason order).
  std::array<double, kStallReasonCount> stalls_per_pixel{};
};
// One loop's render and everything reported about it.
struct LoopRender {
  std::string loop;           // as the user named it
  std::string file;           // its asm file
  std::optional<Diag> error;  // the loop could not be assembled, or its run aborted
  RenderResult result;
  std::optional<workloads::TexelError> texel;  // only when the pixels match the reference
  workloads::Frame frame;
  nlohmann::json analysis;  // the span routines' analyze report (iterations are scanlines)
  nlohmann::json memory;    // the memory hierarchy's counters
  // Steady ticks per pixel with every data access an L1 hit: the figure the loops' headers
  // derive, beside the memory system's.
  double ticks_per_pixel_all_in_l1 = 0;
  // With a triangle routine (render --triangle): every clock of drawing the scene per
  // pixel, its per-triangle and per-scanline setup included, and that run's pixels
  // differing from the reference.
  struct WholeTriangle {
    double ticks_per_pixel = 0;
    uint64_t mismatched_pixels = 0;
  };
  std::optional<WholeTriangle> whole_triangle;
};

}  // namespace p5
