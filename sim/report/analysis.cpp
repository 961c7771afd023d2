#include "report/analysis.h"

#include <algorithm>
#include <cstring>
#include <numeric>

namespace p5 {
namespace {

bool same_code(const Insn& a, const Insn& b) {
  return a.length == b.length && std::memcmp(a.bytes.data(), b.bytes.data(), a.length) == 0;
}

}  // namespace

void Analysis::Counts::add(const Counts& o) {
  instructions += o.instructions;
  paired += o.paired;
  for (size_t i = 0; i < stalls.size(); ++i) stalls[i] += o.stalls[i];
}

Analysis::Analysis(const std::vector<Insn>& statics, Options options)
    : statics_(statics), options_(options), per_insn_(statics.size()) {
  for (size_t i = 0; i < statics.size(); ++i)
    rows_.push_back({&statics[i], static_cast<int>(i), 0});
  if (statics.empty()) return;
  first_addr_ = statics.front().addr;
  index_.assign(statics.back().addr + statics.back().length - first_addr_, -1);
  for (size_t i = 0; i < statics.size(); ++i)
    index_[statics[i].addr - first_addr_] = static_cast<int>(i);
}

// The records hold the rows' own Insns (stable()), so a row is found by identity among
// its address's.
int Analysis::index_of(const Insn& in) const {
  const Addr off = in.addr - first_addr_;
  if (off >= index_.size() || index_[off] < 0) return -1;
  for (size_t k = static_cast<size_t>(index_[off]);
       k < rows_.size() && rows_[k].insn->addr == in.addr; ++k)
    if (rows_[k].insn == &in) return static_cast<int>(k);
  return -1;
}

int Analysis::row_for(const Insn& in) {
  const Addr off = in.addr - first_addr_;
  if (off >= index_.size()) return -1;
  int& idx = index_[off];
  if (idx >= 0 && same_code(*rows_[static_cast<size_t>(idx)].insn, in)) [[likely]]
    return idx;
  // Other code than the row's ran at this address: a version of its own.
  std::vector<int>& at = rows_at_[in.addr];
  if (at.empty() && idx >= 0) at.push_back(idx);
  for (int k : at)
    if (same_code(*rows_[static_cast<size_t>(k)].insn, in)) return idx = k;
  if (versions_.size() >= kMaxVersions) {
    // Code rewritten without end: the later versions count with the last one kept.
    versions_capped_ = true;
    return at.empty() ? -1 : at.back();
  }
  uint32_t version = 1;
  for (int k : at) version += rows_[static_cast<size_t>(k)].version > 0;
  // The file's instruction whose bytes hold the address gives the source line.
  auto after = std::upper_bound(statics_.begin(), statics_.end(), in.addr,
                                [](Addr a, const Insn& s) { return a < s.addr; });
  int around = -1;
  if (after != statics_.begin() && in.addr < std::prev(after)->addr + std::prev(after)->length)
    around = static_cast<int>(std::prev(after) - statics_.begin());
  versions_.push_back(in);
  rows_.push_back({&versions_.back(), around, version});
  per_insn_.emplace_back();
  idx = static_cast<int>(rows_.size() - 1);
  at.push_back(idx);
  return idx;
}

const Insn* Analysis::stable(const Insn* in) const {
  if (!in) return in;
  const Addr off = in->addr - first_addr_;
  if (off >= index_.size() || index_[off] < 0) return in;
  const Insn* row = rows_[static_cast<size_t>(index_[off])].insn;
  return same_code(*row, *in) ? row : in;
}

void Analysis::on_slot(const SlotRecord& s) {
  count(s, 1, counts_of(s.u_iteration));
  const Cycle end = s.start + s.ex_clocks;
  end_iteration_at(s.u_iteration, end);
  if (s.v && s.v_iteration != s.u_iteration) [[unlikely]]
    end_iteration_at(s.v_iteration, end);
  if (keeping(s.u_iteration)) [[unlikely]]
    keep(s);
}

// The slots of iteration warmup + 1 complete the pairs sample (keep), so they must come
// one by one; so must the kept iterations'. Every bulk slot is then a steady one.
uint32_t Analysis::bulk_from_iteration() const {
  if (!options_.bulk_counting) return UINT32_MAX;
  const uint64_t after_sample = static_cast<uint64_t>(options_.warmup) + 2;
  return static_cast<uint32_t>(std::min<uint64_t>(
      UINT32_MAX, std::max<uint64_t>(options_.timeline_iterations, after_sample)));
}

Analysis::Counts& Analysis::counts_of(uint32_t iteration) {
  if (iteration == latest_) [[likely]]
    return latest_counts_;
  auto fixed = [&](uint32_t i) -> Counts& {
    if (i < kEarlyIterations) return early_[i];
    return i < options_.warmup ? warm_rest_ : later_;
  };
  if (iteration < latest_) return fixed(iteration);
  fixed(latest_).add(latest_counts_);
  latest_counts_ = Counts{};
  latest_ = iteration;
  return latest_counts_;
}

void Analysis::on_repeats(const SlotRecord& s, uint64_t times) {
  count(s, times, bulk_counts(s.u_iteration));
}

Analysis::PerInstruction* Analysis::per_instruction_of(const Insn* in) {
  const int idx = in ? row_for(*in) : -1;
  return idx >= 0 ? &per_insn_[static_cast<size_t>(idx)] : nullptr;
}

void Analysis::on_memory_stalls(const SlotRecord& s, uint64_t times) {
  count_stalls(s, times, bulk_counts(s.u_iteration));
  const Insn* members[2] = {s.u, s.v};
  for (size_t k = 0; k < 2; ++k)
    if (s.l1_misses[k])
      if (PerInstruction* p = per_instruction_of(members[k]))
        p->l1_misses += s.l1_misses[k] * times;
}

void Analysis::count_stalls(const SlotRecord& s, uint64_t times, Counts& into) {
  for (int i = 0; i < s.stall_count; ++i) {
    const StallEntry& e = s.stalls[static_cast<size_t>(i)];
    const uint64_t cycles = e.clocks * times;
    into.stalls[static_cast<size_t>(e.reason)] += cycles;
    if (PerInstruction* p = per_instruction_of(e.culprit))
      p->caused[static_cast<size_t>(e.reason)] += cycles;
  }
}

void Analysis::count(const SlotRecord& s, uint64_t times, Counts& c) {
  count_stalls(s, times, c);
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
  // As the executor counts its steps: each REP iteration is a slot of its own.
  const uint64_t n = (s.v ? 2 : 1) * times;
  c.instructions += n;
  instructions_ += n;
  if (s.v) {
    c.paired += 2 * times;
    paired_ += 2 * times;
  }
}

void Analysis::start_iteration(uint32_t iteration) {
  // Every iteration from the current one to this one ends where the last slot seen ends.
  const uint32_t from = end_iteration_ == UINT32_MAX ? 0 : end_iteration_;
  for (uint32_t i = from; i < iteration && i < kEarlyIterations; ++i) early_end_[i] = total_end_;
  if (from < options_.warmup && options_.warmup <= iteration) warmup_end_ = total_end_;
  if (from < iteration) prev_end_ = total_end_;
  end_iteration_ = iteration;
}

Cycle Analysis::end_of(uint32_t iteration) const {
  if (iteration == end_iteration_) return total_end_;
  if (iteration + 1 == end_iteration_) return prev_end_;
  if (iteration < kEarlyIterations) return early_end_[iteration];
  return warmup_end_;  // the only other end a figure asks for
}

void Analysis::keep(const SlotRecord& s) {
  // A long first iteration fills the sample's budget: its records are only counted.
  if (s.u_iteration == current_iteration_number_ &&
      current_iteration_.size() >= options_.sample_records &&
      (s.u_iteration >= options_.timeline_iterations || timeline_cut_) &&
      s.v_iteration == s.u_iteration) {
    current_dropped_ += s.v ? 2 : 1;
    return;
  }
  keep(s.u_record());
  if (s.v && keeping(s.v_iteration)) keep(s.v_record());
}

void Analysis::keep(IssueRecord r) {
  r.insn = stable(r.insn);
  r.next = stable(r.next);
  for (int i = 0; i < r.stall_count; ++i) {
    StallEntry& e = r.stalls[static_cast<size_t>(i)];
    e.culprit = stable(e.culprit);
  }
  if (r.iteration < options_.timeline_iterations && !timeline_cut_) {
    if (r.start < options_.timeline_cycles)
      timeline_.push_back(r);
    else
      timeline_cut_ = true;
  }
  // Keep iterations until the first steady one is complete, then stop copying records.
  if (sample_done_) return;
  if (r.iteration != current_iteration_number_) {
    if (!current_iteration_.empty()) {
      last_iteration_.swap(current_iteration_);
      last_dropped_ = current_dropped_;
    }
    current_iteration_.clear();
    current_dropped_ = 0;
    current_iteration_number_ = r.iteration;
    if (r.iteration > options_.warmup) {
      sample_done_ = true;
      return;
    }
  }
  if (current_iteration_.size() < options_.sample_records)
    current_iteration_.push_back(r);
  else
    ++current_dropped_;
}

void Analysis::end_of_run() {
  end_of_run(end_iteration_ == UINT32_MAX ? 0 : end_iteration_ + 1, options_.warmup);
}

// The final iteration ends the run, so its last instruction never meets a successor: an
// earlier one is the better picture of the steady state, when there is one.
void Analysis::end_of_run(uint32_t complete, uint32_t warmup) {
  done_ = std::min<uint32_t>(complete, end_iteration_ == UINT32_MAX ? 0 : end_iteration_ + 1);
  // A shortened warm-up is one of the first iterations, which are counted apart.
  warmup_ = std::min(warmup, options_.warmup);
  if (warmup_ < options_.warmup) warmup_ = std::min(warmup_, kEarlyIterations);
  warmup_ = std::min(warmup_, done_);
  steady_start_ = warmup_ > 0 ? end_of(warmup_ - 1) : 0;
  done_end_ = done_ > 0 ? end_of(done_ - 1) : 0;
  if (latest_ < done_) counts_of(latest_ + 1);  // folds the latest iteration into its counts
  steady_ = later_;
  for (uint32_t k = warmup_; k < kEarlyIterations && k < done_; ++k) steady_.add(early_[k]);
  if (warmup_ < options_.warmup) steady_.add(warm_rest_);
  if (last_iteration_.empty()) {
    last_iteration_.swap(current_iteration_);
    last_dropped_ = current_dropped_;
  }
  // The exit tail is no iteration to show.
  if (!last_iteration_.empty() && last_iteration_.front().iteration >= done_) {
    last_iteration_.clear();
    last_dropped_ = 0;
  }
  current_iteration_.clear();
  sort_rows();
}

// Rows in address order, an address's versions after its file's code, so that a view
// lists the code as it lies.
void Analysis::sort_rows() {
  std::vector<size_t> order(rows_.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return rows_[a].insn->addr < rows_[b].insn->addr; });
  std::vector<Row> rows;
  std::vector<PerInstruction> per;
  for (size_t i : order) {
    rows.push_back(rows_[i]);
    per.push_back(per_insn_[i]);
  }
  rows_.swap(rows);
  per_insn_.swap(per);
  std::fill(index_.begin(), index_.end(), -1);
  for (size_t i = rows_.size(); i-- > 0;)
    index_[rows_[i].insn->addr - first_addr_] = static_cast<int>(i);
  rows_at_.clear();
}

double Analysis::ticks_per_iteration() const {
  if (done_ == 0) return 0;
  if (!has_steady_state()) return ticks_per_iteration_cold();
  return static_cast<double>(done_end_ - steady_start_) / steady_iterations();
}

double Analysis::ticks_per_iteration_cold() const {
  return done_ ? static_cast<double>(done_end_) / done_ : 0;
}

double Analysis::stalls_per_iteration(StallReason r) const {
  const auto i = static_cast<size_t>(r);
  if (!has_steady_state()) {
    if (done_ == 0) return 0;
    Counts all = later_;
    for (const Counts& c : early_) all.add(c);
    all.add(warm_rest_);
    return static_cast<double>(all.stalls[i]) / done_;
  }
  return static_cast<double>(steady_.stalls[i]) / steady_iterations();
}

double Analysis::steady_instructions_per_iteration() const {
  return has_steady_state() ? static_cast<double>(steady_.instructions) / steady_iterations() : 0;
}

double Analysis::steady_pair_rate() const {
  return steady_.instructions
             ? static_cast<double>(steady_.paired) / static_cast<double>(steady_.instructions)
             : 0;
}

}  // namespace p5
