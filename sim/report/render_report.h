#pragma once
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "core/machine_config.h"
#include "report/analysis.h"
#include "report/render_result.h"
#include "workloads/scene.h"

namespace p5 {

// `p5sim render`'s report: one loop in detail, or several as one table, as text or JSON;
// and the heatmap pictures.

// What the report says of the command's inputs, shared by every loop.
struct RenderInputs {
  const workloads::Scene& scene;
  const std::string& texture;  // as given: a built-in name or a PNG file
  uint64_t pixels;             // what the reference rasterizer draws
  const MachineConfig& machine;
};

// One loop: its figures, and where the heatmaps went (an empty path: none written).
std::string render_detail_text(const LoopRender& out, const RenderInputs& in,
                               const std::string& heatmap, const std::string& memory_heatmap);
// Several loops: a row each.
std::string render_table_text(const std::vector<LoopRender>& outs, const RenderInputs& in);
// One loop: its span routines' analyze report plus `workload`; several: one `workloads`
// entry each, with its `summary`. A failed loop's entry has its `error`.
nlohmann::json render_json(const std::vector<LoopRender>& outs, const RenderInputs& in,
                           const nlohmann::json& parameters,
                           const std::vector<std::string>& warnings);
// The span routines' analyze report (summary and instructions; iterations are scanlines).
nlohmann::json span_analysis_json(const Analysis& a, const std::vector<int>& lines,
                                  const std::string& loop_file, const MachineConfig& m);
// A heatmap PNG of clocks per pixel, its colour scale from the 1st to the 99th percentile
// of the drawn pixels, with a legend; the error message, or empty.
std::string write_heatmap(const std::string& path, const std::vector<Cycle>& per_pixel,
                          const std::vector<uint8_t>& drawn);

}  // namespace p5
