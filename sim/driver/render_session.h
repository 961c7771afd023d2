#pragma once
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/machine_config.h"
#include "driver/run_session.h"
#include "driver/static_code.h"
#include "report/analysis.h"
#include "report/render_result.h"
#include "timing/pipeline.h"
#include "workloads/perspective.h"
#include "workloads/reference_spans.h"
#include "workloads/scene.h"

namespace p5 {

struct RenderOptions {
  std::string loop_file;                  // a source with a `span` routine (asm/span_contract.inc)
  std::vector<std::string> linked_files;  // linked with the loop's file (render --link)
  // A triangle routine (asm/triangle.c) linked with the loop for render_loop's
  // whole-triangle figure; empty: none.
  std::string triangle_file;
  BuildOptions build;  // for a loop in C
  workloads::Scene scene;
  workloads::Texture texture;
  workloads::RasterOptions raster;
  MachineConfig machine = p54c();
  // Per call of `span` (or `triangle`): a routine that has not returned by then is a runaway.
  uint64_t max_steps_per_span = kDefaultMaxStepsPerSpan;
  static constexpr uint64_t kDefaultMaxStepsPerSpan = 1'000'000;
  uint32_t max_memory_mib = RunOptions{}.max_memory_mib;
  // False: every slot is computed from the rules, none replayed from a memo (as
  // AnalyzeOptions::replay_slots).
  bool replay_slots = true;
};

// `p5sim render`: the reference rasterizer walks the scene; for every scanline the reference
// span draws into the reference frame and the loop's `span` routine runs in the simulator
// (executor and pipeline, whose state carries over from span to span as on real hardware)
// drawing into simulated memory. The frames must be equal pixel for pixel.
class RenderSession {
 public:
  static std::variant<std::unique_ptr<RenderSession>, Diag> create(RenderOptions o);

  using Result = RenderResult;
  // Renders the scene; a Diag when the loop aborts (fault, step limit, unsupported).
  std::variant<Result, Diag> render();
  // Renders it with the program's draw_triangle routine called once per triangle (its
  // corners, the prestep flag, the clip rectangle and the frame's row stored as
  // asm/span_contract.h says), which calls `span` per scanline: the per-triangle and
  // per-scanline setup in the simulator too. Compared with the reference pixel for pixel.
  struct WholeTriangles {
    Cycle cycles = 0;
    uint64_t pixels = 0;
    uint64_t mismatched_pixels = 0;
  };
  std::variant<WholeTriangles, Diag> render_whole_triangles();

  // The C++ span whose arithmetic the loop reproduces (`; REFERENCE:` in its header).
  workloads::SpanKind reference_kind() const { return reference_kind_; }
  const workloads::Frame& reference() const { return reference_; }
  const workloads::Frame& simulated() const { return simulated_; }
  // The span routines' analysis (iterations are scanlines) and the file's instructions.
  const Analysis& analysis() const { return *analysis_; }
  const StaticCode& code() const { return code_; }
  const Pipeline& pipeline() const { return *pipeline_; }
  // Scanlines left out of the steady figures: min(10, scanlines / 4), as analyze does.
  uint32_t warmup() const { return warmup_; }

 private:
  explicit RenderSession(RenderOptions o) : options_(std::move(o)) {}
  // Runs a routine of the loop (`name`) to its return through the pipeline; its cycles in
  // `spent`. With a span, each of its pixels gets the clocks up to its write (`pixel_cycles`
  // from the span's first pixel).
  struct SpanPixels {
    Addr dest = 0;
    int width = 0;
    Cycle* cycles = nullptr;
  };
  std::optional<Diag> call(Addr entry, const char* name, Cycle& spent, const SpanPixels* pixels,
                           uint64_t max_steps);
  // Draws a span of the reference frame by the loop's reference kind; the perspective
  // values it used, for a perspective loop.
  std::optional<workloads::PerspectiveSpan>
  draw_reference(const workloads::Span& sp, const std::vector<int32_t>& table,
                 const workloads::PerspectivePlanes& planes);
  // A fetch fault of a routine reworded: it ran past the end of its code or jumped to `to`.
  Diag left_its_code(const char* name, Diag fetch_fault, Addr to) const;

  RenderOptions options_;
  std::unique_ptr<RunSession> run_;
  std::unique_ptr<Pipeline> pipeline_;
  StaticCode code_;
  std::unique_ptr<Analysis> analysis_;  // of the span routines; an iteration is a scanline
  uint32_t scanline_ = 0;
  uint32_t warmup_ = 0;
  // Passes the span routines' slots to the analysis, not the triangle routine's: each
  // call ends with Pipeline::finish(), so a call's records all arrive during the call.
  struct SpanRecords : BulkSlotListener {
    Analysis* analysis = nullptr;
    bool in_span = false;
    Cycle memory_cycles = 0;  // the span routines' memory stall clocks so far
    void on_slot(const SlotRecord& r) override {
      if (!in_span) return;
      analysis->on_slot(r);
      count_memory_stalls(r, 1);
    }
    void on_memory_stalls(const SlotRecord& r, uint64_t times) override {
      if (!in_span) return;
      analysis->on_memory_stalls(r, times);
      count_memory_stalls(r, times);
    }
    void count_memory_stalls(const SlotRecord& r, uint64_t times) {
      for (int i = 0; i < r.stall_count; ++i)
        if (is_memory_stall(r.stalls[static_cast<size_t>(i)].reason))
          memory_cycles += r.stalls[static_cast<size_t>(i)].clocks * times;
    }
    uint32_t bulk_from_iteration() const override { return analysis->bulk_from_iteration(); }
    void on_repeats(const SlotRecord& r, uint64_t times) override {
      if (in_span) analysis->on_repeats(r, times);
    }
    void on_progress(uint32_t scanline, Cycle end) override {
      if (in_span) analysis->on_progress(scanline, end);
    }
  };
  SpanRecords span_records_;
  Addr span_entry_ = 0;
  std::optional<Addr> triangle_entry_;
  workloads::SpanKind reference_kind_ = workloads::SpanKind::Fixed24_8;
  std::vector<uint8_t> tiled_texture_;  // the texture in tiles, for a `tiled` loop
  workloads::Frame reference_;
  workloads::Frame simulated_;
};

// One loop rendered with `o` and everything reported about it, `loop` its name in the
// report: when its pixels match, the texel error of its reference span, and its steady
// ticks per pixel with all data in L1 (a second render unless the machine has them so).
LoopRender render_loop(const RenderOptions& o, const std::string& loop);

}  // namespace p5
