#include "support/timing_harness.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "driver/drive.h"
#include "timing/pair_verdict.h"

namespace p5::test {
namespace {

struct Collector : SlotListener {
  void on_slot(const SlotRecord& s) override {
    records.push_back(s.u_record());
    if (s.v) records.push_back(s.v_record());
  }
  std::vector<IssueRecord> records;
};

constexpr uint64_t kStepLimit = 1'000'000;

}  // namespace

IssueTrace issue(const std::string& nasm, MachineConfig m, int runs) {
  IssueTrace t;
  t.loaded = load_snippet(nasm + "\nsection .text\nhlt\n");
  t.pipeline = std::make_unique<Pipeline>(m);
  auto collector = std::make_unique<Collector>();
  Collector& c = *collector;
  t.collector = std::move(collector);
  t.pipeline->set_listener(t.collector.get());
  Executor& ex = *t.loaded.executor;
  ex.set_time_stamp_counter(TimeStampCounter(&t.pipeline->now()));
  ex.set_step_limit(kStepLimit);
  const Addr entry = t.loaded.program->symbol("start").value_or(t.loaded.program->origin());
  for (int k = 0; k < runs; ++k) {
    if (k > 0) {
      for (int g = 0; g < kGprCount; ++g) ex.cpu().gpr[static_cast<size_t>(g)] = 0;
      ex.cpu().reg(Gpr::Esp) = kInitialEsp;
      ex.enter(entry);
    }
    t.run_begin.push_back(c.records.size());
    const uint32_t iteration = static_cast<uint32_t>(k);
    const Step& s = drive(ex, *t.pipeline, iteration, [](const Step&) { return true; });
    if (is_abort(s.stop)) {
      ADD_FAILURE() << "run " << k << " stopped: " << stop_reason_name(s.stop);
      throw std::runtime_error("snippet aborted");
    }
    t.pipeline->finish();
  }
  t.records = c.records;
  return t;
}

std::vector<IssueRecord> IssueTrace::run(int k) const {
  const size_t begin = run_begin.at(static_cast<size_t>(k));
  const size_t end = static_cast<size_t>(k) + 1 < run_begin.size()
                         ? run_begin[static_cast<size_t>(k) + 1]
                         : records.size();
  std::vector<IssueRecord> out(records.begin() + static_cast<std::ptrdiff_t>(begin),
                               records.begin() + static_cast<std::ptrdiff_t>(end));
  if (!out.empty()) {
    const Cycle base = out.front().start;
    for (IssueRecord& r : out) r.start -= base;
  }
  return out;
}

std::vector<std::string> IssueTrace::slots(int k) const {
  std::vector<std::string> out;
  for (const IssueRecord& r : run(k)) {
    if (r.pipe == Pipe::V)
      out.push_back(fmt::format("{} V", r.start));
    else
      out.push_back(fmt::format("{} U {}", r.start, pair_rule_key(r.verdict.rule)));
  }
  return out;
}

Addr IssueTrace::addr(const std::string& label) const {
  const auto a = loaded.program->symbol(label);
  if (!a) throw std::runtime_error("no label " + label);
  return *a;
}

std::vector<IssueRecord> IssueTrace::at(const std::string& label) const {
  const Addr a = addr(label);
  std::vector<IssueRecord> out;
  for (const IssueRecord& r : records)
    if (r.insn->addr == a) out.push_back(r);
  return out;
}

uint64_t IssueTrace::stall_cycles() const {
  uint64_t n = 0;
  for (const IssueRecord& r : records) n += r.stall_clocks();
  return n;
}

std::string why(const IssueRecord& r) { return describe(r.verdict, *r.insn, r.next); }

uint32_t stall(const IssueRecord& r, StallReason reason) {
  uint32_t n = 0;
  for (int i = 0; i < r.stall_count; ++i) {
    const StallEntry& e = r.stalls[static_cast<size_t>(i)];
    if (e.reason == reason) n += e.clocks;
  }
  return n;
}

}  // namespace p5::test
