#pragma once
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <variant>

#include "driver/run_session.h"
#include "driver/static_code.h"
#include "report/analysis.h"
#include "timing/pipeline.h"

namespace p5 {

struct AnalyzeOptions {
  RunOptions run;
  uint32_t iterations = 100;
  std::optional<uint32_t> warmup;  // default min(10, iterations / 4)
  uint32_t timeline_iterations = 16;
  uint32_t timeline_cycles = Analysis::kDefaultTimelineCycles;
  // --loop-label: the backward branch to this label defines an iteration.
  std::string loop_label;
  // False: every slot is computed from the rules, none replayed from a memo (slower; the
  // check that replaying is a shortcut and not a model).
  bool replay_slots = true;
  // False: no slot is counted in bulk (each is told to the analysis). run() turns it off
  // and runs again when the code stops inside an iteration after bulk counting began: the
  // bulk counts cannot tell that unfinished iteration's slots from the steady ones.
  bool bulk_counting = true;
};

// `p5sim analyze`: runs the code through executor and pipeline. Code with a backward
// jmp/jcc/loop is a loop, and an iteration is one execution of its defining branch (see
// choose_loop); what runs after the branch's last execution is the exit tail, counted in
// the whole-run figures only. Code without one is a block, repeated back to back (as
// llvm-mca does), an iteration being one pass from the entry until it returns (or halts).
// Leaving the file's code (a wild jump, running off its end) stops the run with an error.
class AnalyzeSession {
 public:
  static std::variant<std::unique_ptr<AnalyzeSession>, Diag> create(const AnalyzeOptions& o);

  // Runs to the requested iterations or a stop; the error when the run was aborted.
  std::optional<Diag> run();

  bool is_loop() const { return loop_.branch.has_value(); }
  const LoopChoice& loop() const { return loop_; }
  const Analysis& analysis() const { return *analysis_; }
  const Pipeline& pipeline() const { return *pipeline_; }
  const StaticCode& code() const { return code_; }
  const RunSession& session() const { return *session_; }
  RunSession& session() { return *session_; }
  const AnalyzeOptions& options() const { return options_; }
  // A --mem file loaded over the file's code: what runs is not what the source says.
  bool mem_over_code() const;
  // The warm-up asked for (or the default); the analysis holds the one applied.
  uint32_t warmup() const;
  // Everything that decides the figures, as the report's `parameters`: with the machine
  // profile, enough to rerun it.
  nlohmann::json parameters() const;

 private:
  AnalyzeSession() = default;
  // A new pipeline and analysis on the run's executor.
  void start_timing();

  AnalyzeOptions options_;
  std::unique_ptr<RunSession> session_;
  StaticCode code_;
  LoopChoice loop_;
  std::vector<std::pair<Addr, Addr>> mem_ranges_;  // [begin, end) of each --mem file
  std::unique_ptr<Pipeline> pipeline_;
  std::unique_ptr<Analysis> analysis_;
};

// A session created and run: the error when the input or the run failed (no session when
// it could not be created; its kind gives the exit code).
struct AnalyzeRun {
  std::unique_ptr<AnalyzeSession> session;
  std::optional<Diag> error;
};
AnalyzeRun analyze(const AnalyzeOptions& o);

}  // namespace p5
