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
#include "timing/pipeline.h"
#include "workloads/reference_spans.h"
#include "workloads/scene.h"

namespace p5 {

struct RenderOptions {
  std::string loop_file;  // a NASM file with a `span` routine (asm/span_contract.inc)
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

  struct Result {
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
    double pair_rate = 0;                   // of the span routines' instructions
    // Stall cycles per pixel by reason, in the span routines after the warm-up
    // (StallReason order).
    std::array<double, kStallReasonCount> stalls_per_pixel{};
  };
  // Renders the scene; a Diag when the loop aborts (fault, step limit, unsupported).
  std::variant<Result, Diag> render();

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
  std::optional<Diag> call(Addr entry, const char* name, Cycle& spent,
                           const SpanPixels* pixels = nullptr);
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
  struct SpanRecords : SlotListener {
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
        if (is_memory_stall(r.stalls[static_cast<size_t>(i)].reason)) memory_cycles += r.stalls[static_cast<size_t>(i)].cycles * times;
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

}  // namespace p5
