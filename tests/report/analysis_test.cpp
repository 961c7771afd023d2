// What `p5sim analyze` measures and keeps: the iterations its defining branch counts, the
// records it keeps (bounded, whatever the run's length), and the code that ran.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "driver/analyze_session.h"

namespace p5 {
namespace {

std::string write_source(const std::string& name, const std::string& text) {
  const auto path =
      std::filesystem::temp_directory_path() / ("p5sim_analysis_test_" + name + ".asm");
  std::ofstream(path) << text;
  return path.string();
}

std::unique_ptr<AnalyzeSession> run(AnalyzeOptions o) {
  o.run.machine.perfect_dcache = true;
  o.run.machine.perfect_icache = true;
  auto created = AnalyzeSession::create(o);
  auto* session = std::get_if<std::unique_ptr<AnalyzeSession>>(&created);
  if (!session) {
    ADD_FAILURE() << std::get<Diag>(created).format();
    return nullptr;
  }
  auto error = (*session)->run();
  EXPECT_FALSE(error) << error->format();
  return std::move(*session);
}

// 20000 turns of a LOOP before the measured loop: a first iteration of 20005 instructions.
const char* kLongFirstIteration = R"(start:  mov ecx, 20000
.init:  loop .init
        mov edx, 100
.main:  add eax, 1
        sub edx, 1
        jnz .main
        ret
)";

// One of the CLI tests' inputs, run with the default options.
std::unique_ptr<AnalyzeSession> run_input(const std::string& name) {
  AnalyzeOptions o;
  o.run.file = std::string(P5SIM_SOURCE_DIR) + "/tests/cli/inputs/" + name;
  return run(o);
}

TEST(Analysis, PairsSampleKeepsAtMostItsRecordBudget) {
  AnalyzeOptions o;
  o.run.file = write_source("budget", kLongFirstIteration);
  o.iterations = 1;
  auto s = run(o);
  ASSERT_TRUE(s);
  const Analysis& a = s->analysis();
  EXPECT_EQ(a.last_iteration().size(), Analysis::kDefaultSampleRecords);
  EXPECT_EQ(a.last_iteration().size() + a.sample_dropped(), 20005u);
}

TEST(Analysis, TimelineStopsAtItsClockLimit) {
  AnalyzeOptions o;
  o.run.file = write_source("timeline", kLongFirstIteration);
  o.iterations = 3;
  o.timeline_iterations = 3;
  o.timeline_cycles = 50;
  auto s = run(o);
  ASSERT_TRUE(s);
  const Analysis& a = s->analysis();
  ASSERT_FALSE(a.timeline().empty());
  for (const IssueRecord& r : a.timeline()) EXPECT_LT(r.start, 50u);
  EXPECT_TRUE(a.timeline_cut());
}

TEST(Analysis, ExitTailIsNotAnIteration) {
  auto s = run_input("nested.asm");
  ASSERT_TRUE(s);
  const Analysis& a = s->analysis();
  EXPECT_EQ(a.iterations_done(), 10u);
  EXPECT_EQ(a.warmup(), 2u);  // the default for the 10 that ran, not the 10 asked for
  EXPECT_DOUBLE_EQ(a.ticks_per_iteration(), 207.0);
  EXPECT_EQ(a.facts().ended, "returned");
}

TEST(Analysis, SelfModifiedCodeGetsARowOfItsOwn) {
  auto s = run_input("smc.asm");
  ASSERT_TRUE(s);
  const Analysis& a = s->analysis();
  bool found = false;
  for (size_t i = 0; i < a.rows().size(); ++i) {
    const Analysis::Row& row = a.rows()[i];
    if (row.insn->text == "add eax, 1") {
      EXPECT_EQ(a.per_instruction(static_cast<int>(i)).executed, 0u);
    }
    if (row.insn->text == "add eax, 5") {
      found = true;
      EXPECT_EQ(row.version, 1u);
      EXPECT_EQ(a.per_instruction(static_cast<int>(i)).executed, 3u);
    }
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace p5
