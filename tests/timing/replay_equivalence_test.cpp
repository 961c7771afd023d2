// The analysis takes a loop's steady slots in bulk (BulkSlotListener::on_repeats and
// on_memory_stalls) instead of one by one, and the pipeline replays remembered slots
// instead of computing them (sim/timing/replay/: the slot memo, the trace, the charge memo).
// Those are shortcuts, not models: every figure must come out as it does when each slot
// is passed on its own, which keeping every iteration for the timeline forces, and as it
// does when every slot is computed from the rules.
#include <gtest/gtest.h>

#include <filesystem>

#include "driver/analyze_session.h"
#include "driver/render_session.h"
#include "support/render_loops.h"
#include "workloads/textures.h"

namespace p5 {
namespace {

struct Figures {
  uint32_t iterations = 0;
  Cycle cycles = 0;
  double ticks = 0, ticks_cold = 0;
  uint64_t instructions = 0, paired = 0, slots = 0;
  std::vector<double> stalls;
  std::vector<Analysis::PerInstruction> per_insn;
  MemoryCounters memory;
};

Figures analyze(const std::string& file, bool perfect_dcache, uint32_t timeline_iterations,
                bool replay_slots = true) {
  AnalyzeOptions o;
  o.run.file = file;
  o.run.machine.perfect_dcache = perfect_dcache;
  o.iterations = 120;
  o.timeline_iterations = timeline_iterations;
  o.replay_slots = replay_slots;
  auto created = AnalyzeSession::create(o);
  auto* session = std::get_if<std::unique_ptr<AnalyzeSession>>(&created);
  if (!session) {
    ADD_FAILURE() << file << ": " << std::get<Diag>(created).format();
    return {};
  }
  (*session)->run();
  const Analysis& a = (*session)->analysis();
  Figures f;
  f.iterations = a.iterations_done();
  f.cycles = a.cycles();
  f.ticks = a.ticks_per_iteration();
  f.ticks_cold = a.ticks_per_iteration_cold();
  f.instructions = a.instructions();
  f.paired = a.paired_instructions();
  f.slots = (*session)->pipeline().slots();
  for (int r = 0; r < kStallReasonCount; ++r)
    f.stalls.push_back(a.stalls_per_iteration(static_cast<StallReason>(r)));
  for (size_t i = 0; i < a.statics().size(); ++i)
    f.per_insn.push_back(a.per_instruction(static_cast<int>(i)));
  f.memory = (*session)->pipeline().memory().counters();
  return f;
}

// For a failure message; the comparison itself is MemoryCounters' own, of every counter.
std::string counters_text(const MemoryCounters& m) {
  return "reads " + std::to_string(m.reads) + ", read misses " + std::to_string(m.read_misses) +
         ", writes " + std::to_string(m.writes) + ", write misses " +
         std::to_string(m.write_misses) + ", L2 hits " + std::to_string(m.l2_hits) +
         ", L2 misses " + std::to_string(m.l2_misses) + ", writebacks " +
         std::to_string(m.writebacks) + ", misaligned " + std::to_string(m.misaligned) +
         ", code fills " + std::to_string(m.code_fills) + ", code writes " +
         std::to_string(m.code_writes);
}

void expect_same(const Figures& bulk, const Figures& each, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(bulk.iterations, each.iterations);
  EXPECT_EQ(bulk.cycles, each.cycles);
  EXPECT_EQ(bulk.ticks, each.ticks);
  EXPECT_EQ(bulk.ticks_cold, each.ticks_cold);
  EXPECT_EQ(bulk.instructions, each.instructions);
  EXPECT_EQ(bulk.paired, each.paired);
  EXPECT_EQ(bulk.slots, each.slots);
  EXPECT_EQ(bulk.stalls, each.stalls);
  ASSERT_EQ(bulk.per_insn.size(), each.per_insn.size());
  for (size_t i = 0; i < bulk.per_insn.size(); ++i) {
    const auto& b = bulk.per_insn[i];
    const auto& e = each.per_insn[i];
    SCOPED_TRACE("static instruction " + std::to_string(i));
    EXPECT_EQ(b.executed, e.executed);
    EXPECT_EQ(b.in_u, e.in_u);
    EXPECT_EQ(b.in_v, e.in_v);
    EXPECT_EQ(b.alone, e.alone);
    EXPECT_EQ(b.refusals, e.refusals);
    EXPECT_EQ(b.accesses, e.accesses);
    EXPECT_EQ(b.l1_misses, e.l1_misses);
    EXPECT_EQ(b.caused, e.caused);
  }
  EXPECT_TRUE(bulk.memory == each.memory)
      << "memory counters differ:\n  " << counters_text(bulk.memory) << "\n  "
      << counters_text(each.memory);
}

// Each file of the directories below P5SIM_SOURCE_DIR, with all data in L1 and with the
// memory system: counted in bulk, slot by slot, and computed slot by slot. Returns how
// many files it ran.
int expect_same_figures_for_files_in(std::initializer_list<const char*> dirs) {
  int files = 0;
  for (const char* dir : dirs) {
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(P5SIM_SOURCE_DIR) + dir)) {
      if (entry.path().extension() != ".asm") continue;
      ++files;
      for (bool perfect : {true, false}) {
        const std::string file = entry.path().string();
        const Figures bulk = analyze(file, perfect, 16);
        const Figures each = analyze(file, perfect, UINT32_MAX);
        expect_same(bulk, each, file + (perfect ? " all in L1" : " with memory"));
        const Figures computed = analyze(file, perfect, 16, false);
        expect_same(bulk, computed,
                    file + (perfect ? " all in L1, computed" : " with memory, computed"));
      }
    }
  }
  return files;
}

// Every loop and tutorial file of asm/: the loops' steady state is where the bulk path
// runs, with and without memory stalls.
TEST(ReplayEquivalence, EveryFigureMatchesSlotBySlotCountingAndComputing) {
  EXPECT_GT(expect_same_figures_for_files_in({"/asm", "/asm/rules", "/asm/math"}), 40);
}

// A run that returns inside an iteration after bulk counting began (tests/report/
// early_return/): the unfinished iteration is not steady, and its slots, which repeat
// steady ones, must not be counted as such.
TEST(ReplayEquivalence, ARunThatReturnsInsideAnIterationMatchesSlotBySlot) {
  EXPECT_GE(expect_same_figures_for_files_in({"/tests/report/early_return"}), 1);
  const Figures f = analyze(
      std::string(P5SIM_SOURCE_DIR) + "/tests/report/early_return/inner_loop_tail.asm", true, 16);
  EXPECT_EQ(f.iterations, 39u);
  EXPECT_EQ(f.stalls[static_cast<size_t>(StallReason::MultiCycle)], 16);
}

// Nested loops (tests/report/nested/): the inner loop's steady trace is left at its exit
// and walked again on the next pass, across its branch's BTB entry leaving state 3 and
// coming back to it, and across the pass's first slots, issued from other carried states
// than the trace's memos hold.
TEST(ReplayEquivalence, NestedLoopFiguresMatchSlotBySlotCountingAndComputing) {
  EXPECT_GE(expect_same_figures_for_files_in({"/tests/report/nested"}), 2);
}

// REP string loops (tests/report/rep/): each iteration of a REP is a slot, its further
// iterations replayed from one memo and their write misses from one charge memo
// (P5-TIMING 11, 9.4), and none of it in a trace.
TEST(ReplayEquivalence, RepStringFiguresMatchSlotBySlotCountingAndComputing) {
  EXPECT_GE(expect_same_figures_for_files_in({"/tests/report/rep"}), 8);
}

// A remembered slot's timing depends on the BTB entry at its key, which other slots can
// change: replaying it must wait for a prediction like the one it was computed with.
TEST(ReplayEquivalence, ASlotIsReplayedOnlyWithTheBtbPredictionItWasComputedWith) {
  const std::string file = std::string(P5SIM_SOURCE_DIR) + "/tests/report/shared_btb_key.asm";
  const Figures replayed = analyze(file, true, 16);
  expect_same(replayed, analyze(file, true, 16, false), file);
  EXPECT_GT(replayed.stalls[static_cast<size_t>(StallReason::Misapplied)], 0.0);
}

struct RenderFigures {
  RenderResult result;
  MemoryCounters memory;
};

RenderFigures render(const std::string& loop, const std::string& scene, bool replay_slots) {
  RenderOptions o;
  o.loop_file = std::string(P5SIM_SOURCE_DIR) + "/asm/" + loop + ".asm";
  o.scene = *workloads::builtin_scene(scene);
  o.texture = *workloads::builtin_texture("xor");
  o.replay_slots = replay_slots;
  auto created = RenderSession::create(std::move(o));
  if (auto* d = std::get_if<Diag>(&created)) {
    ADD_FAILURE() << d->format();
    return {};
  }
  auto& session = *std::get<std::unique_ptr<RenderSession>>(created);
  auto rendered = session.render();
  if (auto* d = std::get_if<Diag>(&rendered)) {
    ADD_FAILURE() << d->format();
    return {};
  }
  return {std::get<RenderResult>(rendered), session.pipeline().memory().counters()};
}

void expect_same(const RenderFigures& replayed, const RenderFigures& computed) {
  const RenderResult& r = replayed.result;
  const RenderResult& c = computed.result;
  EXPECT_EQ(r.scanlines, c.scanlines);
  EXPECT_EQ(r.pixels, c.pixels);
  EXPECT_EQ(r.mismatched_pixels, c.mismatched_pixels);
  EXPECT_EQ(r.cycles, c.cycles);
  EXPECT_EQ(r.triangle_cycles, c.triangle_cycles);
  EXPECT_EQ(r.ticks_per_pixel, c.ticks_per_pixel);
  EXPECT_EQ(r.ticks_per_pixel_cold, c.ticks_per_pixel_cold);
  EXPECT_EQ(r.pair_rate, c.pair_rate);
  EXPECT_EQ(r.stalls_per_pixel, c.stalls_per_pixel);
  EXPECT_EQ(r.cycles_per_pixel, c.cycles_per_pixel);
  EXPECT_EQ(r.memory_cycles_per_pixel, c.memory_cycles_per_pixel);
  EXPECT_EQ(r.fit.has_value(), c.fit.has_value());
  if (r.fit && c.fit) {
    EXPECT_EQ(r.fit->per_pixel, c.fit->per_pixel);
    EXPECT_EQ(r.fit->per_scanline, c.fit->per_scanline);
  }
  EXPECT_TRUE(replayed.memory == computed.memory)
      << "memory counters differ:\n  " << counters_text(replayed.memory) << "\n  "
      << counters_text(computed.memory);
}

// Render mode, where memos churn most: short spans on the mesh, the carried state changing
// at each scanline's end, the span routine entered once per scanline. Every loop of asm/
// that tools/run renders, with the memory system: every figure of the render as it is
// when every slot is computed from the rules.
TEST(ReplayEquivalence, EveryRenderFigureMatchesComputingEverySlot) {
  const auto loops = test::render_loops(std::string(P5SIM_SOURCE_DIR) + "/asm");
  EXPECT_GT(loops.size(), 10u);
  for (const std::string& loop : loops) {
    for (const char* scene : {"mesh", "quad45"}) {
      SCOPED_TRACE(loop + " on " + scene);
      expect_same(render(loop, scene, true), render(loop, scene, false));
    }
  }
}

}  // namespace
}  // namespace p5
