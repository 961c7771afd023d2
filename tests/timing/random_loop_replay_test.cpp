// The differential suite's random sequences (tests/diff/sequence_generator.h) as loop
// bodies, through the executor and the timing model with replay on and off. Replaying a
// remembered slot, in bulk or along the steady trace, is a shortcut and not a model, so
// every figure must come out as it does when each slot is computed from the rules. The asm
// files of the other equivalence tests are loops written for the model; these are not.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include <unistd.h>

#include "decode/program.h"
#include "diff/sequence_generator.h"
#include "driver/drive.h"
#include "exec/executor.h"
#include "support/slot_totals.h"
#include "timing/pipeline.h"

namespace p5::test {
namespace {

constexpr uint64_t kSeed = 0x5eed'1009;
constexpr int kSequences = 1200;
constexpr int kMaxLength = 40;
constexpr uint32_t kPasses = 8;    // each sequence's loop iterations
constexpr uint32_t kBulkFrom = 2;  // the first pass whose slots may come in bulk
constexpr int kPassStepLimit = 10'000;

struct Outcome {
  SlotTotals totals{kBulkFrom};
  Cycle clock = 0;
  uint64_t steps = 0;
  MemoryCounters memory;
};

// Every sequence of the run, one after the other on one machine (the BTB, the caches and
// the memos carry over from one to the next), each looped kPasses times from its start
// label to its end label with the registers reset to its start state at each pass (ESP
// then stays in its stack) and memory carried over. A pass is an iteration.
Outcome run_loops(const Program& program, const GeneratedRun& run, bool memory_system,
                  bool replay) {
  Memory mem(Memory::Mode::Strict);
  mem.map(program.origin(), static_cast<uint32_t>(program.image().size()));
  mem.load(program.origin(), program.image());
  mem.map(kDiffDataBase, kDiffDataSize);
  mem.map(kDiffStackBase, kDiffStackSize);
  MachineConfig m = p54c();
  m.perfect_dcache = m.perfect_icache = !memory_system;
  Executor ex(mem, m);
  Pipeline pipeline(m);
  pipeline.set_replay_slots(replay);
  Outcome o;
  pipeline.set_listener(&o.totals);
  ex.set_time_stamp_counter(TimeStampCounter(&pipeline.now()));
  uint32_t iteration = 0;
  for (const GeneratedSequence& seq : run.sequences) {
    std::vector<uint8_t> bytes(kDiffDataSize + kDiffStackWindowSize);
    fill_random_bytes(seq.memory_seed, bytes);
    mem.write_block(kDiffDataBase, std::span<const uint8_t>(bytes).first(kDiffDataSize));
    mem.write_block(kDiffStackWindow, std::span<const uint8_t>(bytes).subspan(kDiffDataSize));
    const Addr start = *program.symbol(seq.start_label), end = *program.symbol(seq.end_label);
    for (uint32_t pass = 0; pass < kPasses; ++pass, ++iteration) {
      ex.cpu() = seq.initial;
      ex.cpu().eip = start;
      int steps = 0;
      const Step& s = drive(ex, pipeline, iteration, [&](const Step&) {
        return ex.cpu().eip != end && ++steps < kPassStepLimit;
      });
      if (ex.cpu().eip != end) {
        ADD_FAILURE() << seq.start_label << " stopped: " << stop_reason_name(s.stop);
        return o;
      }
    }
  }
  pipeline.finish();
  o.clock = pipeline.now();
  o.steps = ex.steps();
  o.memory = pipeline.memory().counters();
  return o;
}

void expect_same_with_and_without_replay(bool memory_system) {
  const GeneratedRun run = SequenceGenerator(kSeed).generate(kSequences, kMaxLength);
  const std::string path = (std::filesystem::path(testing::TempDir()) /
                            ("p5sim-random-loops-" + std::to_string(getpid()) + ".asm"))
                               .string();
  { std::ofstream(path) << run.source; }
  auto assembled = assemble(path);
  std::filesystem::remove(path);
  if (auto* d = std::get_if<Diag>(&assembled)) FAIL() << d->format();
  const Program& program = std::get<Program>(assembled);

  const Outcome replayed = run_loops(program, run, memory_system, true);
  const Outcome computed = run_loops(program, run, memory_system, false);
  EXPECT_EQ(replayed.steps, computed.steps);
  EXPECT_EQ(replayed.clock, computed.clock);
  EXPECT_TRUE(replayed.totals.same_as(computed.totals));
  EXPECT_TRUE(replayed.memory == computed.memory);
  // Replay really ran: most slots of the later passes came in bulk, none without it.
  EXPECT_GT(replayed.totals.bulk_slots(), replayed.totals.slots() / 4);
  EXPECT_EQ(computed.totals.bulk_slots(), 0u);
}

TEST(ReplayEquivalence, RandomSequencesAsLoopsTimeAlikeReplayedAndComputedAllInL1) {
  expect_same_with_and_without_replay(false);
}

TEST(ReplayEquivalence, RandomSequencesAsLoopsTimeAlikeReplayedAndComputedWithMemory) {
  expect_same_with_and_without_replay(true);
}

}  // namespace
}  // namespace p5::test
