#include "report/analysis.h"

#include <algorithm>

namespace p5 {

Analysis::Analysis(const std::vector<Insn>& statics, Options options)
    : statics_(statics), options_(options), per_insn_(statics.size()) {
  if (statics.empty()) return;
  first_addr_ = statics.front().addr;
  index_.assign(statics.back().addr - first_addr_ + 1, -1);
  for (size_t i = 0; i < statics.size(); ++i) index_[statics[i].addr - first_addr_] = static_cast<int>(i);
}

int Analysis::index_of(Addr a) const {
  const Addr off = a - first_addr_;
  return off < index_.size() ? index_[off] : -1;
}

void Analysis::on_slot(const SlotRecord& s) {
  count(s, 1, s.u_iteration >= options_.warmup);
  const Cycle end = s.cycle + s.cycles;
  end_iteration_at(s.u_iteration, end);
  if (s.v && s.v_iteration != s.u_iteration) [[unlikely]] end_iteration_at(s.v_iteration, end);
  if (keeping(s.u_iteration)) [[unlikely]] keep(s);
}

// The slots of iteration warmup + 1 complete the pairs sample (keep), so they must come
// one by one; so must the kept iterations'. Every bulk slot is then a steady one.
uint32_t Analysis::bulk_from_iteration() const {
  const uint64_t after_sample = static_cast<uint64_t>(options_.warmup) + 2;
  return static_cast<uint32_t>(
      std::min<uint64_t>(UINT32_MAX, std::max<uint64_t>(options_.timeline_iterations, after_sample)));
}

void Analysis::on_repeats(const SlotRecord& s, uint64_t times) { count(s, times, true); }

Analysis::PerInstruction* Analysis::per_instruction_of(const Insn* in) {
  const int idx = in ? index_of(in->addr) : -1;
  return idx >= 0 ? &per_insn_[static_cast<size_t>(idx)] : nullptr;
}

void Analysis::on_memory_stalls(const SlotRecord& s, uint64_t times) {
  count_stalls(s, times, true);
  const Insn* members[2] = {s.u, s.v};
  for (size_t k = 0; k < 2; ++k)
    if (s.l1_misses[k])
      if (PerInstruction* p = per_instruction_of(members[k])) p->l1_misses += s.l1_misses[k] * times;
}

void Analysis::count_stalls(const SlotRecord& s, uint64_t times, bool steady) {
  for (int i = 0; i < s.stall_count; ++i) {
    const StallEntry& e = s.stalls[static_cast<size_t>(i)];
    const uint64_t cycles = e.cycles * times;
    stalls_total_[static_cast<size_t>(e.reason)] += cycles;
    if (steady) stalls_steady_[static_cast<size_t>(e.reason)] += cycles;
    if (PerInstruction* p = per_instruction_of(e.culprit)) p->caused[static_cast<size_t>(e.reason)] += cycles;
  }
}

void Analysis::count(const SlotRecord& s, uint64_t times, bool steady) {
  count_stalls(s, times, steady);
  const Insn* members[2] = {s.u, s.v};
  for (size_t k = 0; k < 2; ++k) {
    PerInstruction* p = per_instruction_of(members[k]);
    if (!p) continue;
    p->executed += times;
    (k == 0 ? p->in_u : p->in_v) += times;
    p->accesses += s.accesses[k] * times;
    p->l1_misses += s.l1_misses[k] * times;
    if (!s.v) {
      p->alone += times;
      p->refusals[static_cast<size_t>(s.verdict.rule)] += times;
    }
  }
  instructions_ += (s.v ? 2 : 1) * times;
  if (s.v) paired_ += 2 * times;
}

void Analysis::start_iteration(uint32_t iteration) {
  if (end_iteration_ != UINT32_MAX) iteration_end_[end_iteration_] = total_end_;
  // push_back, not resize: one iteration at a time is the usual step, and resize's fill
  // path costs more than the push.
  while (iteration >= iteration_end_.size())
    iteration_end_.push_back(iteration_end_.empty() ? 0 : iteration_end_.back());
  end_iteration_ = iteration;
}

void Analysis::keep(const SlotRecord& s) {
  keep(s.u_record());
  if (s.v && keeping(s.v_iteration)) keep(s.v_record());
}

void Analysis::keep(const IssueRecord& r) {
  if (r.iteration < options_.timeline_iterations) timeline_.push_back(r);
  // Keep iterations until the first steady one is complete, then stop copying records.
  if (sample_done_) return;
  if (r.iteration != current_iteration_number_) {
    if (!current_iteration_.empty()) last_iteration_.swap(current_iteration_);
    current_iteration_.clear();
    current_iteration_number_ = r.iteration;
    if (r.iteration > options_.warmup) {
      sample_done_ = true;
      return;
    }
  }
  current_iteration_.push_back(r);
}

// The final iteration ends the run, so its last instruction never meets a successor: an
// earlier one is the better picture of the steady state, when there is one.
void Analysis::end_of_run() {
  if (end_iteration_ != UINT32_MAX) iteration_end_[end_iteration_] = total_end_;
  if (last_iteration_.empty()) last_iteration_.swap(current_iteration_);
  current_iteration_.clear();
}

uint32_t Analysis::steady_iterations() const {
  const uint32_t done = iterations_done();
  return done > options_.warmup ? done - options_.warmup : 0;
}

double Analysis::ticks_per_iteration() const {
  const uint32_t done = iterations_done();
  if (done == 0) return 0;
  if (steady_iterations() == 0) return ticks_per_iteration_cold();
  const Cycle start = options_.warmup > 0 ? iteration_end_[options_.warmup - 1] : 0;
  return static_cast<double>(iteration_end_[done - 1] - start) / steady_iterations();
}

double Analysis::ticks_per_iteration_cold() const {
  const uint32_t done = iterations_done();
  return done ? static_cast<double>(iteration_end_[done - 1]) / done : 0;
}

double Analysis::stalls_per_iteration(StallReason r) const {
  const uint32_t n = steady_iterations();
  if (n == 0) {
    const uint32_t done = iterations_done();
    return done ? static_cast<double>(stalls_total_[static_cast<size_t>(r)]) / done : 0;
  }
  return static_cast<double>(stalls_steady_[static_cast<size_t>(r)]) / n;
}

}  // namespace p5
