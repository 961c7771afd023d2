#pragma once
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "core/machine_config.h"
#include "report/analysis.h"
#include "report/render_result.h"
#include "workloads/rasterizer.h"
#include "workloads/scene.h"

namespace p5 {

// `p5sim render`'s report: one loop in detail, or several as one table, as text or JSON;
// and the heatmap pictures.

// The command's inputs, shared by every loop: what the report says of them, and its
// `parameters`.
struct RenderInputs {
  const workloads::Scene& scene;
  const std::string& texture;  // as given: a built-in name or a PNG file
  uint64_t pixels;             // what the reference rasterizer draws
  const MachineConfig& machine;
  const workloads::RasterOptions& raster;
  std::optional<workloads::Placement> placement;  // where a mesh scene sits; none on the screen
  uint64_t max_steps_per_span;
  uint32_t max_memory_mib;
  size_t max_faces;  // of an OBJ file
};

// Why the scene draws no pixel, for a warning (`name` as the user gave it); empty when it
// draws some.
std::string nothing_drawn(const RenderInputs& in, const std::string& name);

// Where a loop's pictures go; an empty path: none written.
struct PicturePaths {
  std::string frame, heatmap, memory_heatmap, error_image;
};
// One loop: its figures, and what its heatmaps and texel-error image show.
std::string render_detail_text(const LoopRender& out, const RenderInputs& in,
                               const PicturePaths& pictures);
// Several loops: a row each.
std::string render_table_text(const std::vector<LoopRender>& outs, const RenderInputs& in);
// One loop: its span routines' analyze report plus `workload`; several: one `workloads`
// entry each, with its `summary`. A failed loop's entry has its `error`.
nlohmann::json render_json(const std::vector<LoopRender>& outs, const RenderInputs& in,
                           const std::vector<std::string>& warnings);
// The span routines' analyze report (summary and instructions; iterations are scanlines).
nlohmann::json span_analysis_json(const Analysis& a, const std::vector<int>& lines,
                                  const std::string& loop_file, const MachineConfig& m);
// A heatmap PNG of clocks per pixel, its colour scale from the 1st to the 99th percentile
// of the drawn pixels, with a legend; the error message, or empty.
std::string write_heatmap(const std::string& path, const std::vector<Cycle>& per_pixel,
                          const std::vector<uint8_t>& drawn, workloads::Screen screen);
// The texel-error image: each drawn pixel's distance from the exact perspective mapper
// (TexelError::perspective_per_pixel) on a fixed logarithmic scale, blue = 0.01 texels or
// less, red = 1, yellow = 100 or more, with the same legend.
std::string write_error_image(const std::string& path, const std::vector<float>& per_pixel,
                              const std::vector<uint8_t>& drawn, workloads::Screen screen);

}  // namespace p5
