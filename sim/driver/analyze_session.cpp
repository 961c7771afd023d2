#include "driver/analyze_session.h"

#include <algorithm>

namespace p5 {

uint32_t AnalyzeSession::warmup() const {
  return options_.warmup.value_or(std::min<uint32_t>(10, options_.iterations / 4));
}

std::variant<std::unique_ptr<AnalyzeSession>, Diag> AnalyzeSession::create(const AnalyzeOptions& o) {
  auto run = RunSession::create(o.run);
  if (auto* d = std::get_if<Diag>(&run)) return *d;
  std::unique_ptr<AnalyzeSession> a(new AnalyzeSession());
  a->options_ = o;
  a->session_ = std::move(std::get<std::unique_ptr<RunSession>>(run));
  a->code_ = static_code(a->session_->program(), Decoder());
  a->loop_branch_ = last_backward_branch(a->code_);
  a->pipeline_ = std::make_unique<Pipeline>(o.run.machine);
  a->pipeline_->set_replay_slots(o.replay_slots);
  a->analysis_ = std::make_unique<Analysis>(
      a->code_.insns, Analysis::Options{o.iterations, a->warmup(), o.timeline_iterations});
  a->pipeline_->set_listener(a->analysis_.get());
  a->session_->executor().set_clock(&a->pipeline_->now());
  return a;
}

Step AnalyzeSession::run() {
  Executor& ex = session_->executor();
  const Program& program = session_->program();
  const Addr entry = session_->entry();
  uint32_t iteration = 0;
  const bool loop = loop_branch_.has_value();
  // The sentinel never holds an instruction, so no step matches it in block mode.
  const Addr loop_addr = loop_branch_.value_or(kReturnSentinel);
  const Addr origin = program.origin();
  const Addr code_size = program.end() - origin;
  Step last;
  while (iteration < options_.iterations) {
    const Addr eip = ex.cpu().eip;
    if (eip - origin >= code_size && eip != kReturnSentinel) [[unlikely]] {
      // Leaving the file's code ends a block pass (and a loop run).
      if (loop) break;
      ++iteration;
      ex.cpu().eip = entry;
      continue;
    }
    Step& s = pipeline_->next_step();
    ex.step(s);
    if (s.stop != StopReason::None) [[unlikely]] {
      last = s;
      if (s.stop == StopReason::Returned && !loop) {
        if (++iteration < options_.iterations) ex.enter(entry);
        continue;
      }
      break;
    }
    pipeline_->feed(s, iteration);
    if (s.insn->addr == loop_addr && !s.fx.rep_continues) ++iteration;
  }
  pipeline_->finish();
  analysis_->end_of_run();
  return last;
}

}  // namespace p5
