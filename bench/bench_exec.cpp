// Functional execution speed: simulated instructions per second of p5sim's executor on a
// fatmap inner loop, and of Unicorn (QEMU's JIT) on the same code in the same run.
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <unicorn/unicorn.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "decode/program.h"
#include "driver/analyze_session.h"
#include "exec/executor.h"

namespace {

const p5::Program& program() {
  static const p5::Program p = [] {
    auto r = p5::assemble(P5SIM_BENCH_LOOP);
    if (auto* d = std::get_if<p5::Diag>(&r)) {
      fmt::print(stderr, "{}", d->format());
      std::exit(2);
    }
    return std::get<p5::Program>(std::move(r));
  }();
  return p;
}

void BM_P5simExecutor(benchmark::State& state) {
  const p5::Program& p = program();
  uint64_t instructions = 0;
  for (auto _ : state) {
    p5::Memory mem;
    mem.load(p.origin(), p.image());
    mem.map(0x00500000, 0x10000);  // the texture, mapped as in Unicorn below
    p5::Executor ex(mem, p5::p54c());
    ex.cpu().reg(p5::Gpr::Esp) = p5::kInitialEsp;
    ex.enter(*p.symbol("start"));
    p5::Step last = ex.run();
    if (last.stop != p5::StopReason::Returned) state.SkipWithError("run did not return");
    instructions += ex.steps();
  }
  state.SetItemsProcessed(static_cast<int64_t>(instructions));
}
BENCHMARK(BM_P5simExecutor)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

// The same run as `p5sim analyze` does it: executor, timing model and analysis, as many
// iterations as the loop runs (an iteration is one of its last backward branch: the fatmap
// loop's 10,000 scanlines of 320 pixels, the FP workload's 10,000 passes over 16 vectors);
// with the p54c-120 memory system, or with every data access an L1 hit (the pipeline model
// alone). Exactly as many: a run that returns before the iterations asked is counted
// again slot by slot (AnalyzeSession::run), which is not what this measures.
void run_timing(benchmark::State& state, const char* file, bool perfect_dcache) {
  p5::AnalyzeOptions o;
  o.run.file = file;
  o.run.machine.perfect_dcache = perfect_dcache;
  o.iterations = 10'000;
  uint64_t instructions = 0;
  for (auto _ : state) {
    auto created = p5::AnalyzeSession::create(o);
    auto& session = *std::get<std::unique_ptr<p5::AnalyzeSession>>(created);
    session.session().memory().map(0x00500000, 0x10000);  // the texture, as above
    session.run();
    instructions += session.analysis().instructions();
    benchmark::DoNotOptimize(session.analysis().cycles());
  }
  state.SetItemsProcessed(static_cast<int64_t>(instructions));
}
void BM_P5simTiming(benchmark::State& state) { run_timing(state, P5SIM_BENCH_LOOP, false); }
void BM_P5simTimingAllInL1(benchmark::State& state) { run_timing(state, P5SIM_BENCH_LOOP, true); }
// FP-heavy code: 52 of the 56 instructions a vector are x87 ones (FLD, FMUL, FADDP and FSTP
// m32, computed in software for such operands, and FXCH), each timed by the FP rules.
void BM_P5simTimingFp(benchmark::State& state) { run_timing(state, P5SIM_BENCH_FP_LOOP, false); }
BENCHMARK(BM_P5simTiming)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_P5simTimingFp)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_P5simTimingAllInL1)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

void BM_Unicorn(benchmark::State& state) {
  const p5::Program& p = program();
  // The same run executes the same instruction count as p5sim's: measure it once there.
  p5::Memory mem;
  mem.load(p.origin(), p.image());
  p5::Executor ex(mem, p5::p54c());
  ex.cpu().reg(p5::Gpr::Esp) = p5::kInitialEsp;
  ex.enter(*p.symbol("start"));
  ex.run();
  const uint64_t per_run = ex.steps();

  uint64_t instructions = 0;
  for (auto _ : state) {
    uc_engine* uc = nullptr;
    uc_open(UC_ARCH_X86, UC_MODE_32, &uc);
    uc_mem_map(uc, p.origin(), 0x10000, UC_PROT_ALL);
    uc_mem_map(uc, 0x00500000, 0x10000, UC_PROT_ALL);
    uc_mem_map(uc, 0x00600000, 0x11000, UC_PROT_ALL);
    uc_mem_map(uc, p5::kInitialEsp - 0x1000, 0x1000, UC_PROT_ALL);
    uc_mem_write(uc, p.origin(), p.image().data(), p.image().size());
    uint32_t esp = p5::kInitialEsp - 4, sentinel = p5::kReturnSentinel;
    uc_mem_write(uc, esp, &sentinel, 4);
    uc_reg_write(uc, UC_X86_REG_ESP, &esp);
    if (uc_emu_start(uc, *p.symbol("start"), sentinel, 0, 0) != UC_ERR_OK)
      state.SkipWithError("unicorn run failed");
    uc_close(uc);
    instructions += per_run;
  }
  state.SetItemsProcessed(static_cast<int64_t>(instructions));
}
BENCHMARK(BM_Unicorn)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// Prints the usual table, then the ratios of the medians of this run (the machines are
// noisy: medians of five repetitions, all measured in the same run).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs) {
      if (r.run_type != Run::RT_Aggregate || r.aggregate_name != "median") continue;
      auto it = r.counters.find("items_per_second");
      if (it != r.counters.end()) rates_[r.run_name.function_name] = it->second.value;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    auto p = rates_.find("BM_P5simExecutor"), t = rates_.find("BM_P5simTiming"),
         l = rates_.find("BM_P5simTimingAllInL1"), u = rates_.find("BM_Unicorn");
    if (p == rates_.end() || t == rates_.end() || l == rates_.end() || u == rates_.end()) return;
    fmt::print(
        "p5sim functional: {:.1f} M instructions/s, with the pipeline model (all data in L1): "
        "{:.1f} M/s, with the memory system too: {:.1f} M/s, Unicorn: {:.1f} M/s; "
        "functional/Unicorn = {:.2f}, pipeline/Unicorn = {:.2f}, memory/Unicorn = {:.2f}\n",
        p->second / 1e6, l->second / 1e6, t->second / 1e6, u->second / 1e6, p->second / u->second,
        l->second / u->second, t->second / u->second);
    if (auto f = rates_.find("BM_P5simTimingFp"); f != rates_.end())
      fmt::print("FP workload with the memory system: {:.1f} M instructions/s, {:.2f} of the "
                 "integer loop's rate\n",
                 f->second / 1e6, f->second / t->second);
  }

 private:
  std::map<std::string, double> rates_;
};

}  // namespace

int main(int argc, char** argv) {
  // The machines' speed drifts over a run: the benchmarks' repetitions are
  // interleaved, so that a slow phase slows them all and their ratios hold.
  std::vector<char*> args(argv, argv + argc);
  std::string interleave = "--benchmark_enable_random_interleaving=true";
  const bool chosen = std::any_of(args.begin(), args.end(), [](const char* a) {
    return std::string_view(a).starts_with("--benchmark_enable_random_interleaving");
  });
  if (!chosen) args.insert(args.begin() + 1, interleave.data());
  argc = static_cast<int>(args.size());
  argv = args.data();
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
