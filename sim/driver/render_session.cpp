#include "driver/render_session.h"

#include <fmt/format.h>

#include <bit>
#include <optional>

#include "driver/drive.h"
#include "report/json_report.h"
#include "report/render_report.h"
#include "workloads/perspective.h"
#include "workloads/span_contract.h"
#include "workloads/texel_error.h"

namespace p5 {

namespace contract = workloads::contract;

namespace {

// The least-squares line cycles = setup + per_pixel * width with setup >= 0 and
// per_pixel >= 0: where the free line breaks a bound, the best line on that bound (through
// the origin, or flat at the mean). From the sums over the scanlines of width, cycles,
// width^2 and width * cycles.
std::optional<RenderSession::Result::CostFit> fit_cost(const std::vector<uint64_t>& widths,
                                                       double sw, double sc, double sww, double swc,
                                                       std::string& why_not) {
  double n = 0;
  size_t distinct = 0, width = 0;
  for (size_t w = 0; w < widths.size(); ++w)
    if (widths[w]) n += static_cast<double>(widths[w]), ++distinct, width = w;
  if (distinct == 0) {
    why_not = "no scanline was drawn";
    return std::nullopt;
  }
  if (distinct == 1) {
    why_not = fmt::format("every scanline is {} pixels wide", width);
    return std::nullopt;
  }
  RenderSession::Result::CostFit f;
  f.per_pixel = (n * swc - sw * sc) / (n * sww - sw * sw);
  f.per_scanline = (sc - f.per_pixel * sw) / n;
  if (f.per_scanline < 0) f = {swc / sww, 0};
  if (f.per_pixel < 0) f = {0, sc / n};
  return f;
}

}  // namespace

std::variant<std::unique_ptr<RenderSession>, Diag> RenderSession::create(RenderOptions o) {
  RunOptions run;
  run.file = o.loop_file;
  run.linked_files = o.linked_files;
  run.build = o.build;
  run.entry = "span";
  run.machine = o.machine;
  run.max_steps = UINT64_MAX;  // the limit applies per scanline, below
  run.max_memory_mib = o.max_memory_mib;
  auto created = RunSession::create(run);
  if (auto* d = std::get_if<Diag>(&created)) {
    if (d->message.rfind("no label 'span'", 0) == 0)
      d->notes.push_back("a render loop provides a `span` routine; see asm/span_contract.inc");
    return *d;
  }
  const workloads::Screen screen = o.scene.screen;
  if (static_cast<uint64_t>(screen.width) * static_cast<uint64_t>(screen.height) >
      contract::kFrameBytes)
    return Diag{"",
                0,
                fmt::format("a {}x{} frame does not fit the {} bytes at 0x{:08x}", screen.width,
                            screen.height, contract::kFrameBytes, contract::kFrame),
                {},
                DiagKind::Usage,
                std::nullopt};
  std::unique_ptr<RenderSession> s(new RenderSession(std::move(o)));
  s->run_ = std::move(std::get<std::unique_ptr<RunSession>>(created));
  s->options_.raster.clip_to(screen);
  s->reference_ = s->simulated_ = workloads::Frame(screen);
  s->span_entry_ = s->run_->entry();
  const Program& program = s->run_->program();
  if (program.memory_end() > contract::kVars)
    return Diag{program.source_path(),
                0,
                fmt::format("the loop's code and data (0x{:08x}-0x{:08x}) run into the span "
                            "variables at 0x{:08x}",
                            program.origin(), program.memory_end() - 1, contract::kVars),
                {"see the memory map in asm/span_contract.inc"},
                DiagKind::Input,
                std::nullopt};
  s->triangle_entry_ = program.symbol("triangle");
  for (int line = 1; line <= program.line_count(); ++line) {
    const std::string text = program.source_line(line);
    const std::string key =
        std::string(line_comment(source_language(program.source_path()))) + " REFERENCE:";
    if (text.rfind(key, 0) != 0) continue;
    std::string kind = text.substr(key.size());
    kind.erase(0, kind.find_first_not_of(' '));
    kind.erase(kind.find_last_not_of(' ') + 1);
    const auto parsed = workloads::parse_span_kind(kind);
    if (!parsed)
      return Diag{program.source_path(),
                  line,
                  fmt::format("unknown reference span '{}'", kind),
                  {"one of: " + workloads::span_kind_names()}};
    s->reference_kind_ = *parsed;
    break;
  }
  s->pipeline_ = std::make_unique<Pipeline>(s->options_.machine);
  s->pipeline_->set_replay_slots(s->options_.replay_slots);
  s->code_ = static_code(program, Decoder());
  s->run_->executor().share_decoded(s->code_.insns);
  // Iterations are scanlines; the first ones are the warm-up, as in `p5sim analyze`: the
  // steady figures leave out the code's first executions and the BTB's first misses.
  uint32_t scanlines = 0;
  for (const workloads::Triangle& tri : s->options_.scene.triangles)
    scanlines += static_cast<uint32_t>(
        workloads::draw_texture_triangle(tri, s->options_.raster, [](const workloads::Span&) {}));
  s->warmup_ = std::min<uint32_t>(10, scanlines / 4);
  s->analysis_ =
      std::make_unique<Analysis>(s->code_.insns, Analysis::Options{UINT32_MAX, s->warmup_, 0});
  s->span_records_.analysis = s->analysis_.get();
  s->pipeline_->set_listener(&s->span_records_);
  s->run_->executor().set_time_stamp_counter(TimeStampCounter(&s->pipeline_->now()));
  // A tiled loop finds the texture in its tiles (section 20), every other loop row by row.
  const bool tiled = s->reference_kind_ == workloads::SpanKind::Tiled;
  if (tiled) s->tiled_texture_ = workloads::tiled_layout(s->options_.texture);
  s->run_->memory().write_block(contract::kTexture,
                                tiled ? s->tiled_texture_ : s->options_.texture.texels);
  return s;
}

// A fetch fault in a routine, said as what the routine did: ran past the end of its code,
// or jumped out of it.
Diag RenderSession::left_its_code(const char* name, Diag d, Addr at) const {
  const Program& program = run_->program();
  d.message = at == program.end()
                  ? fmt::format("{} ran past the end of its code", name)
                  : fmt::format("{} jumped to 0x{:08x}, outside its code", name, at);
  d.notes.insert(d.notes.begin(),
                 fmt::format("the code is 0x{:08x}-0x{:08x}; a routine ends with ret",
                             program.origin(), program.end() - 1));
  return d;
}

std::optional<Diag> RenderSession::call(Addr entry, const char* name, Cycle& spent,
                                        const SpanPixels* pixels, uint64_t max_steps) {
  Executor& ex = run_->executor();
  const Program& program = run_->program();
  ex.cpu().reg(Gpr::Esp) = kInitialEsp;
  ex.enter(entry);
  const Cycle before = pipeline_->now();
  const uint64_t steps_before = ex.steps();
  Cycle mark = before;    // the clock at the last write into the span
  int last_written = -1;  // the span's pixel written last
  std::optional<Diag> runaway;
  const Step& st = drive(ex, *pipeline_, scanline_, [&](const Step& fed) {
    // Outside the file's image there is no code of the routine (checked below).
    if (!program.contains(fed.insn->addr)) return false;
    if (pixels)
      for (int i = 0; i < fed.fx.access_count; ++i) {
        const MemAccess& a = fed.fx.accesses[static_cast<size_t>(i)];
        const int64_t first = std::max<int64_t>(int64_t{a.addr} - pixels->dest, 0);
        const int64_t end =
            std::min<int64_t>(int64_t{a.addr} + a.size - pixels->dest, pixels->width);
        if (!a.write || first >= end) continue;
        const Cycle now = pipeline_->now(), share = (now - mark) / static_cast<Cycle>(end - first);
        for (int64_t p = first; p < end; ++p) pixels->cycles[p] += share;
        pixels->cycles[first] += (now - mark) - share * static_cast<Cycle>(end - first);
        mark = now;
        last_written = static_cast<int>(end - 1);
      }
    if (ex.steps() - steps_before < max_steps) return true;
    runaway = Diag{program.file_at(fed.insn->addr),
                   program.line_at(fed.insn->addr),
                   fmt::format("{} did not return after {} steps", name, max_steps),
                   {fmt::format("at 0x{:08x}: {}", fed.insn->addr, fed.insn->text),
                    "a runaway loop? raise the limit per call with --max-steps"},
                   DiagKind::StepLimit,
                   fed.insn->addr};
    return false;
  });
  if (st.stop != StopReason::Returned) {
    // Outside the file's image there is no code of the routine: it fell off its end or
    // jumped away (into zero memory it would run `add [eax], al` until something faults).
    if (st.insn && !program.contains(st.insn->addr))
      return left_its_code(name,
                           {program.source_path(), 0, "", {}, DiagKind::FetchFault, st.insn->addr},
                           st.insn->addr);
    if (runaway) return runaway;
    Diag d = run_->abort_diag(st);
    if (d.kind == DiagKind::FetchFault) return left_its_code(name, std::move(d), st.fault_addr);
    if (d.kind == DiagKind::Halted)
      d.message = fmt::format("{} executed hlt (a render routine returns with ret)", name);
    return d;
  }
  pipeline_->finish();
  spent = pipeline_->now() - before;
  if (pixels && pixels->width > 0) {
    if (last_written >= 0) {
      pixels->cycles[last_written] += pipeline_->now() - mark;
    } else {
      const Cycle share = spent / static_cast<Cycle>(pixels->width);
      for (int p = 0; p < pixels->width; ++p) pixels->cycles[p] = share;
      pixels->cycles[0] += spent - share * static_cast<Cycle>(pixels->width);
    }
  }
  return std::nullopt;
}

std::optional<workloads::PerspectiveSpan>
RenderSession::draw_reference(const workloads::Span& sp, const std::vector<int32_t>& table,
                              const workloads::PerspectivePlanes& planes) {
  switch (reference_kind_) {
    case workloads::SpanKind::Fixed24_8:
      workloads::span_24_8(sp, options_.texture, reference_);
      return std::nullopt;
    case workloads::SpanKind::Fixed16_16:
      workloads::span_16_16(sp, options_.texture, reference_);
      return std::nullopt;
    case workloads::SpanKind::Lookup:
      workloads::span_lookup(sp, table, options_.texture, reference_);
      return std::nullopt;
    case workloads::SpanKind::PalmerRightToLeft:
      workloads::span_palmer(sp, workloads::PalmerDirection::RightToLeft, options_.texture,
                             reference_);
      return std::nullopt;
    case workloads::SpanKind::PalmerLeftToRight:
      workloads::span_palmer(sp, workloads::PalmerDirection::LeftToRight, options_.texture,
                             reference_);
      return std::nullopt;
    case workloads::SpanKind::Tiled:
      workloads::span_tiled(sp, tiled_texture_, reference_);
      return std::nullopt;
    default: {
      const workloads::PerspectiveSpan perspective =
          workloads::perspective_span(planes, sp.x, sp.y);
      workloads::span_perspective(reference_kind_, sp, perspective, options_.texture, reference_);
      return perspective;
    }
  }
}

std::variant<RenderSession::WholeTriangles, Diag> RenderSession::render_whole_triangles() {
  const Program& program = run_->program();
  const auto entry = program.symbol("draw_triangle");
  if (!entry)
    return Diag{
        options_.triangle_file, 0,           "no draw_triangle routine", {"see asm/triangle.c"},
        DiagKind::Input,        std::nullopt};
  if (workloads::is_perspective(reference_kind_) ||
      options_.raster.formula == workloads::DeltaFormula::Pursey)
    return Diag{options_.triangle_file,
                0,
                "the triangle routine gives a loop the affine contract with the longest "
                "scanline's deltas: not a perspective loop, not --pursey",
                {},
                DiagKind::Usage,
                std::nullopt};
  Memory& mem = run_->memory();
  const workloads::Screen screen = options_.scene.screen;
  const uint32_t fixed[][2] = {{contract::kTriPrestep, options_.raster.prestep ? 1u : 0u},
                               {contract::kClipLeft, 0},
                               {contract::kClipTop, 0},
                               {contract::kClipRight, static_cast<uint32_t>(screen.width)},
                               {contract::kClipBottom, static_cast<uint32_t>(screen.height)},
                               {contract::kFrameWidth, static_cast<uint32_t>(screen.width)},
                               {contract::kTableVar, contract::kTable}};
  for (const auto& [addr, value] : fixed) mem.write(addr, 4, value);
  WholeTriangles w;
  std::vector<int32_t> table;
  for (const workloads::Triangle& tri : options_.scene.triangles) {
    const workloads::PerspectivePlanes planes = workloads::perspective_planes(tri);
    uint64_t spans = 0;
    workloads::draw_texture_triangle(
        tri, options_.raster,
        [&](const workloads::TriangleSetup& t) {
          const int length = workloads::lookup_table_length(t, screen);
          if (reference_kind_ == workloads::SpanKind::Lookup)
            table = workloads::lookup_table(t, length);
          mem.write(contract::kTableLength, 4, static_cast<uint32_t>(length));
        },
        [&](const workloads::Span& sp) {
          draw_reference(sp, table, planes);
          w.pixels += static_cast<uint64_t>(sp.width);
          ++spans;
        });
    for (size_t k = 0; k < tri.size(); ++k) {
      const int corner[] = {tri[k].x, tri[k].y, tri[k].u, tri[k].v};
      for (size_t i = 0; i < 4; ++i)
        mem.write(contract::kTriCorners + static_cast<Addr>(16 * k + 4 * i), 4,
                  static_cast<uint32_t>(corner[i]));
    }
    Cycle spent = 0;
    // The step limit is per scanline, as for the span calls.
    if (auto d = call(*entry, "draw_triangle", spent, nullptr,
                      options_.max_steps_per_span * std::max<uint64_t>(1, spans + 1)))
      return *d;
    w.cycles += spent;
  }
  mem.read_block(contract::kFrame, simulated_.pixels);
  for (size_t i = 0; i < simulated_.pixels.size(); ++i)
    if (simulated_.pixels[i] != reference_.pixels[i]) ++w.mismatched_pixels;
  return w;
}

std::variant<RenderSession::Result, Diag> RenderSession::render() {
  Result r;
  r.screen = options_.scene.screen;
  r.cycles_per_pixel.assign(reference_.pixels.size(), 0);
  r.memory_cycles_per_pixel.assign(r.cycles_per_pixel.size(), 0);
  r.drawn.assign(r.cycles_per_pixel.size(), 0);
  std::vector<Cycle> span_cycles;
  Memory& mem = run_->memory();
  // Sums for the least-squares line cycles = overhead + loop * width.
  double sw = 0, sc = 0, sww = 0, swc = 0;
  Cycle steady_cycles = 0;
  uint64_t steady_pixels = 0;
  std::optional<Diag> error;
  std::vector<int32_t> table;
  auto on_setup = [&](const workloads::TriangleSetup& t) {
    if (error) return;
    ++r.triangles;
    const int length = workloads::lookup_table_length(t, options_.scene.screen);
    if (reference_kind_ == workloads::SpanKind::Lookup) table = workloads::lookup_table(t, length);
    if (!triangle_entry_) return;
    const uint32_t vars[][2] = {{contract::kDudx, static_cast<uint32_t>(t.dudx)},
                                {contract::kDvdx, static_cast<uint32_t>(t.dvdx)},
                                {contract::kDu, static_cast<uint32_t>(t.dudx >> 8)},
                                {contract::kDv, static_cast<uint32_t>(t.dvdx >> 8)},
                                {contract::kTableVar, contract::kTable},
                                {contract::kTableLength, static_cast<uint32_t>(length)}};
    for (const auto& [addr, value] : vars) mem.write(addr, 4, value);
    Cycle spent = 0;
    if (auto d = call(*triangle_entry_, "triangle", spent, nullptr, options_.max_steps_per_span)) {
      d->notes.push_back(fmt::format("in the triangle setup of triangle {}", r.triangles - 1));
      error = std::move(*d);
    }
    r.triangle_cycles += spent;
  };
  for (const workloads::Triangle& tri : options_.scene.triangles) {
    const workloads::PerspectivePlanes planes = workloads::perspective_planes(tri);
    workloads::draw_texture_triangle(
        tri, options_.raster, on_setup, [&](const workloads::Span& sp) {
          if (error) return;
          const std::optional<workloads::PerspectiveSpan> perspective =
              draw_reference(sp, table, planes);
          const Addr dest = contract::kFrame + static_cast<Addr>(sp.y * reference_.width + sp.x);
          const uint32_t vars[] = {dest,
                                   static_cast<uint32_t>(sp.width),
                                   static_cast<uint32_t>(sp.u),
                                   static_cast<uint32_t>(sp.v),
                                   static_cast<uint32_t>(sp.dudx),
                                   static_cast<uint32_t>(sp.dvdx),
                                   static_cast<uint32_t>(sp.dudx >> 8),
                                   static_cast<uint32_t>(sp.dvdx >> 8),
                                   contract::kTexture};
          for (size_t i = 0; i < std::size(vars); ++i)
            mem.write(contract::kVars + 4 * static_cast<Addr>(i), 4, vars[i]);
          mem.write(contract::kSpanY, 4, static_cast<uint32_t>(sp.y));
          if (perspective) {
            const float floats[] = {perspective->w,  perspective->uw,  perspective->vw,
                                    perspective->dw, perspective->duw, perspective->dvw};
            for (size_t i = 0; i < std::size(floats); ++i)
              mem.write(contract::kLeftW + 4 * static_cast<Addr>(i), 4,
                        std::bit_cast<uint32_t>(floats[i]));
          }
          Cycle spent = 0;
          const Cycle memory_before = span_records_.memory_cycles;
          span_records_.in_span = true;
          span_cycles.assign(static_cast<size_t>(sp.width), 0);
          const SpanPixels pixels{dest, sp.width, span_cycles.data()};
          auto failed = call(span_entry_, "span", spent, &pixels, options_.max_steps_per_span);
          span_records_.in_span = false;
          if (auto d = failed) {
            d->notes.push_back(
                fmt::format("while drawing the scanline y={} x={} width={}", sp.y, sp.x, sp.width));
            error = std::move(*d);
            return;
          }
          r.cycles += spent;
          if (r.scanlines >= warmup_) {
            steady_cycles += spent;
            steady_pixels += static_cast<uint64_t>(sp.width);
          }
          ++r.scanlines;
          ++scanline_;
          r.pixels += static_cast<uint64_t>(sp.width);
          if (r.width_histogram.size() <= static_cast<size_t>(sp.width))
            r.width_histogram.resize(static_cast<size_t>(sp.width) + 1, 0);
          ++r.width_histogram[static_cast<size_t>(sp.width)];
          const Cycle memory = span_records_.memory_cycles - memory_before;
          for (int i = 0; i < sp.width; ++i) {
            const size_t at = static_cast<size_t>(sp.y * reference_.width + sp.x + i);
            r.drawn[at] = 1;
            r.cycles_per_pixel[at] = span_cycles[static_cast<size_t>(i)];
            r.memory_cycles_per_pixel[at] = memory / static_cast<Cycle>(sp.width);
          }
          sw += sp.width;
          sc += static_cast<double>(spent);
          sww += static_cast<double>(sp.width) * sp.width;
          swc += static_cast<double>(sp.width) * static_cast<double>(spent);
        });
    if (error) return *error;
  }
  mem.read_block(contract::kFrame, simulated_.pixels);
  for (size_t i = 0; i < simulated_.pixels.size(); ++i)
    if (simulated_.pixels[i] != reference_.pixels[i]) ++r.mismatched_pixels;
  analysis_->end_of_run();
  if (r.pixels) {
    r.ticks_per_pixel_cold = static_cast<double>(r.cycles) / static_cast<double>(r.pixels);
    r.ticks_per_pixel =
        steady_pixels ? static_cast<double>(steady_cycles) / static_cast<double>(steady_pixels)
                      : r.ticks_per_pixel_cold;
    const double scanlines_per_pixel =
        steady_pixels ? static_cast<double>(analysis_->steady_iterations()) /
                            static_cast<double>(steady_pixels)
                      : static_cast<double>(r.scanlines) / static_cast<double>(r.pixels);
    for (int k = 0; k < kStallReasonCount; ++k)
      r.stalls_per_pixel[static_cast<size_t>(k)] =
          analysis_->stalls_per_iteration(static_cast<StallReason>(k)) * scanlines_per_pixel;
  }
  if (analysis_->instructions())
    r.pair_rate = static_cast<double>(analysis_->paired_instructions()) /
                  static_cast<double>(analysis_->instructions());
  for (size_t i = 0; i < analysis_->rows().size(); ++i) {
    const Insn* in = analysis_->rows()[i].insn;
    if (!in || in->fp.kind != FpKind::Divide) continue;
    const Analysis::PerInstruction& p = analysis_->per_instruction(static_cast<int>(i));
    r.divides += p.executed;
    for (StallReason k :
         {StallReason::FpOperand, StallReason::FpBusy, StallReason::MultiplyAfterDivide})
      r.divide_exposed_clocks += p.caused[static_cast<size_t>(k)];
  }
  r.fit = fit_cost(r.width_histogram, sw, sc, sww, swc, r.no_fit);
  return r;
}

namespace {

// The loop's steady ticks per pixel with all data in L1 (the loop ran fine once already).
double ticks_per_pixel_all_in_l1(RenderOptions o) {
  o.machine.perfect_dcache = true;
  auto created = RenderSession::create(o);
  if (!std::holds_alternative<std::unique_ptr<RenderSession>>(created)) return 0;
  auto rendered = std::get<std::unique_ptr<RenderSession>>(created)->render();
  auto* r = std::get_if<RenderResult>(&rendered);
  return r ? r->ticks_per_pixel : 0;
}

}  // namespace

LoopRender render_loop(const RenderOptions& o, const std::string& loop) {
  LoopRender out{loop, o.loop_file};
  auto created = RenderSession::create(o);
  if (auto* d = std::get_if<Diag>(&created)) {
    out.error = *d;
    return out;
  }
  auto& session = *std::get<std::unique_ptr<RenderSession>>(created);
  auto rendered = session.render();
  if (auto* d = std::get_if<Diag>(&rendered)) {
    out.error = *d;
    return out;
  }
  out.result = std::get<RenderResult>(rendered);
  // The texel error measures the span kind's arithmetic: it stands for the loop only when
  // the loop drew what its reference span draws.
  if (!out.result.mismatched_pixels)
    out.texel = workloads::texel_error(o.scene, o.raster, session.reference_kind());
  out.frame = session.simulated();
  out.memory = memory_json(session.pipeline().memory().counters());
  out.analysis =
      span_analysis_json(session.analysis(), session.code().lines, o.loop_file, o.machine);
  out.ticks_per_pixel_all_in_l1 =
      o.machine.perfect_dcache ? out.result.ticks_per_pixel : ticks_per_pixel_all_in_l1(o);
  if (!o.triangle_file.empty()) {
    RenderOptions whole = o;
    whole.linked_files.push_back(o.triangle_file);
    auto with_triangles = RenderSession::create(whole);
    if (auto* d = std::get_if<Diag>(&with_triangles)) {
      out.error = *d;
      return out;
    }
    auto drawn = std::get<std::unique_ptr<RenderSession>>(with_triangles)->render_whole_triangles();
    if (auto* d = std::get_if<Diag>(&drawn)) {
      out.error = *d;
      return out;
    }
    const auto& w = std::get<RenderSession::WholeTriangles>(drawn);
    out.whole_triangle = LoopRender::WholeTriangle{
        w.pixels ? static_cast<double>(w.cycles) / static_cast<double>(w.pixels) : 0,
        w.mismatched_pixels};
  }
  return out;
}

}  // namespace p5
