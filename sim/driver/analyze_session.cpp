#include "driver/analyze_session.h"

#include "driver/drive.h"
#include "report/json_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

namespace p5 {

uint32_t AnalyzeSession::warmup() const {
  return options_.warmup.value_or(std::min<uint32_t>(10, options_.iterations / 4));
}

std::variant<std::unique_ptr<AnalyzeSession>, Diag>
AnalyzeSession::create(const AnalyzeOptions& o) {
  if (o.warmup && *o.warmup >= o.iterations)
    return Diag{"",
                0,
                fmt::format("--warmup {} leaves no steady iteration of --iterations {}", *o.warmup,
                            o.iterations),
                {},
                DiagKind::Usage};
  auto run = RunSession::create(o.run);
  if (auto* d = std::get_if<Diag>(&run)) return *d;
  std::unique_ptr<AnalyzeSession> a(new AnalyzeSession());
  a->options_ = o;
  a->session_ = std::move(std::get<std::unique_ptr<RunSession>>(run));
  a->code_ = static_code(a->session_->program(), Decoder());
  a->session_->executor().share_decoded(a->code_.insns);
  auto loop = choose_loop(a->session_->program(), a->code_, o.loop_label);
  if (auto* d = std::get_if<Diag>(&loop)) return *d;
  a->loop_ = std::get<LoopChoice>(loop);
  for (const auto& [addr, path] : o.run.mem_files) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec) a->mem_ranges_.emplace_back(addr, addr + static_cast<Addr>(size));
  }
  a->start_timing();
  return a;
}

void AnalyzeSession::start_timing() {
  const AnalyzeOptions& o = options_;
  pipeline_ = std::make_unique<Pipeline>(o.run.machine);
  pipeline_->set_replay_slots(o.replay_slots);
  Analysis::Options counting{o.iterations, warmup(), o.timeline_iterations, o.timeline_cycles};
  counting.bulk_counting = o.bulk_counting;
  analysis_ = std::make_unique<Analysis>(code_.insns, counting);
  pipeline_->set_listener(analysis_.get());
  session_->executor().set_time_stamp_counter(TimeStampCounter(&pipeline_->now()));
  IterationFacts facts;
  facts.rule = is_loop() ? loop_.rule : "one pass from the entry to its return (or hlt)";
  if (loop_.branch) {
    const Program& p = session_->program();
    facts.branch = loop_.branch;
    facts.branch_line = p.line_at(*loop_.branch);
    for (const Insn& in : code_.insns)
      if (in.addr == *loop_.branch) facts.branch_text = in.text;
  }
  facts.requested = o.iterations;
  facts.warmup_requested = warmup();
  analysis_->set_facts(facts);
}

AnalyzeRun analyze(const AnalyzeOptions& o) {
  AnalyzeRun r;
  auto created = AnalyzeSession::create(o);
  if (auto* d = std::get_if<Diag>(&created)) {
    r.error = *d;
    return r;
  }
  r.session = std::move(std::get<std::unique_ptr<AnalyzeSession>>(created));
  r.error = r.session->run();
  return r;
}

nlohmann::json AnalyzeSession::parameters() const {
  const auto& o = options_;
  nlohmann::json regs = nlohmann::json::object();
  for (const auto& [name, value] : o.run.regs) regs[name] = value;
  nlohmann::json mem = nlohmann::json::array();
  for (const auto& [addr, file] : o.run.mem_files)
    mem.push_back({{"address", addr}, {"file", file}});
  nlohmann::json p = {
      {"file", o.run.file},
      {"entry", o.run.entry.empty() ? "start" : o.run.entry},
      {"mode", is_loop() ? "loop" : "block"},
      {"loop_label", o.loop_label.empty() ? nlohmann::json() : nlohmann::json(o.loop_label)},
      {"iterations", o.iterations},
      {"warmup", warmup()},
      {"registers", regs},
      {"mem", mem},
      {"max_steps", o.run.max_steps},
      {"max_memory_mib", o.run.max_memory_mib},
      {"strict_memory", o.run.strict_memory},
      {"timeline_max_iterations", o.timeline_iterations},
      {"timeline_max_cycles", o.timeline_cycles}};
  add_machine_parameters(p, o.run.machine);
  return p;
}

bool AnalyzeSession::mem_over_code() const {
  const Program& p = session_->program();
  return std::any_of(mem_ranges_.begin(), mem_ranges_.end(),
                     [&](const auto& r) { return r.first < p.end() && r.second > p.origin(); });
}

std::optional<Diag> AnalyzeSession::run() {
  Executor& ex = session_->executor();
  const Addr entry = session_->entry();
  uint32_t iteration = 0;
  const bool loop = is_loop();
  // The sentinel never holds an instruction, so no step matches it in block mode.
  const Addr loop_addr = loop_.branch.value_or(kReturnSentinel);
  std::optional<Diag> error;
  std::string ended;
  while (iteration < options_.iterations) {
    const Step& s = drive(ex, *pipeline_, iteration, [&](const Step& fed) {
      if (fed.insn->addr == loop_addr && !fed.fx.rep_continues) ++iteration;
      return iteration < options_.iterations;
    });
    if (s.stop == StopReason::None) break;  // the last iteration is done
    if (s.stop == StopReason::Returned && !loop) {
      if (++iteration < options_.iterations) ex.enter(entry);
      continue;
    }
    if (s.stop == StopReason::Halted) {
      // HLT ends the run; like the executor, the analysis does not count it as executed.
      if (!loop) ++iteration;
      ended = "hlt";
    } else if (s.stop == StopReason::Returned) {
      ended = "returned";
    } else {
      error = session_->abort_diag(s);
    }
    break;
  }
  pipeline_->finish();
  // The unfinished iteration is number `iteration`: counted in bulk once that is past
  // bulk_from_iteration. The same program again from its start, every slot told one by one.
  if (!error && iteration < options_.iterations && options_.bulk_counting &&
      iteration >= analysis_->bulk_from_iteration()) {
    options_.bulk_counting = false;
    auto again = RunSession::create(options_.run);
    if (auto* d = std::get_if<Diag>(&again)) return *d;  // its files changed meanwhile
    session_ = std::move(std::get<std::unique_ptr<RunSession>>(again));
    session_->executor().share_decoded(code_.insns);
    start_timing();
    return run();
  }
  IterationFacts facts = analysis_->facts();
  uint32_t warmup = this->warmup();
  if (iteration < options_.iterations) {
    facts.ended = ended;
    // A run shorter than asked for gets the default warm-up of its length.
    warmup = std::min(warmup, std::min<uint32_t>(10, iteration / 4));
  }
  analysis_->set_facts(facts);
  analysis_->end_of_run(iteration, warmup);
  return error;
}

}  // namespace p5
