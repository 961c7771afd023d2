#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/machine_config.h"
#include "support/nasm_snippet.h"
#include "timing/issue_record.h"
#include "timing/pipeline.h"

namespace p5::test {

// The P54C with every data access an L1 hit and every fetch a code-cache hit: the
// conditions of the pipeline rules (P5-TIMING 1-8), which the memory tests leave.
inline MachineConfig l1_machine() {
  MachineConfig m = p54c();
  m.perfect_dcache = true;
  m.perfect_icache = true;
  return m;
}

// Real data cache, hot code: the data rules without code fills in between.
inline MachineConfig data_machine() {
  MachineConfig m = p54c();
  m.perfect_icache = true;
  return m;
}

// Real code cache, data in L1: the fetch rules alone.
inline MachineConfig code_machine() {
  MachineConfig m = p54c();
  m.perfect_dcache = true;
  return m;
}

// Expected rows of IssueTrace::slots(), "<cycle> <pipe> <rule>".
using Slots = std::vector<std::string>;

// A snippet run through Executor and Pipeline. Keeps the program, executor and pipeline
// alive so that the records' Insn pointers stay valid.
struct IssueTrace {
  Loaded loaded;
  std::unique_ptr<Pipeline> pipeline;
  std::unique_ptr<SlotListener> collector;
  std::vector<IssueRecord> records;  // every record, in issue order, cycles absolute
  std::vector<size_t> run_begin;     // index of the first record of each run

  // The records of run k (0-based), cycles relative to that run's first record.
  std::vector<IssueRecord> run(int k) const;
  // One line per record of run k, in issue order: "<cycle> U <rule>" for a U record
  // (the rule says why the next instruction did not pair, "paired" if it did) and
  // "<cycle> V" for a V record; cycles relative to the run's first record.
  std::vector<std::string> slots(int k) const;
  // Every record of the instruction at label, in execution order (cycles absolute).
  std::vector<IssueRecord> at(const std::string& label) const;
  Addr addr(const std::string& label) const;
  Executor& executor() const { return *loaded.executor; }
  // Sum of all stall cycles over all records.
  uint64_t stall_cycles() const;
};

// Assembles the snippet, appends a `hlt` to its .text (the stop, never issued) and runs it
// `runs` times, each time entered at `start` (or the first byte) with the registers
// reset, the pipeline drained between runs (Pipeline::finish) and everything else (BTB,
// executed code, clock, data memory) carried over. Run 0 is the first execution of the
// code (P5-TIMING 3.13), run 1 a repeated one.
IssueTrace issue(const std::string& nasm, MachineConfig m = l1_machine(), int runs = 1);

// p5::describe for a U record's verdict.
std::string why(const IssueRecord& r);

// The cycles of a record's stalls for one reason.
uint32_t stall(const IssueRecord& r, StallReason reason);

}  // namespace p5::test
