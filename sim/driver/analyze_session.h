#pragma once
#include <memory>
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
  // False: every slot is computed from the rules, none replayed from a memo (slower; the
  // check that replaying is a shortcut and not a model).
  bool replay_slots = true;
};

// `p5sim analyze`: runs the code through executor and pipeline. Code with a backward
// jmp/jcc/loop is a loop, and an iteration is one execution of the last backward branch
// in address order (see last_backward_branch); code without one is a block, repeated back
// to back (as llvm-mca does), an iteration being one pass from the entry until it returns
// or leaves the file's code.
class AnalyzeSession {
 public:
  static std::variant<std::unique_ptr<AnalyzeSession>, Diag> create(const AnalyzeOptions& o);

  // Runs to the requested iterations or a stop; returns the last step.
  Step run();

  bool is_loop() const { return loop_branch_.has_value(); }
  const Analysis& analysis() const { return *analysis_; }
  const Pipeline& pipeline() const { return *pipeline_; }
  const StaticCode& code() const { return code_; }
  const RunSession& session() const { return *session_; }
  RunSession& session() { return *session_; }
  const AnalyzeOptions& options() const { return options_; }
  uint32_t warmup() const;

 private:
  AnalyzeSession() = default;

  AnalyzeOptions options_;
  std::unique_ptr<RunSession> session_;
  StaticCode code_;
  std::optional<Addr> loop_branch_;
  std::unique_ptr<Pipeline> pipeline_;
  std::unique_ptr<Analysis> analysis_;
};

}  // namespace p5
