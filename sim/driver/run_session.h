#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "decode/front_end.h"
#include "decode/program.h"
#include "exec/executor.h"
#include "report/run_report.h"

namespace p5 {

// Prints "warning: TEXT" on stderr.
void warn_on_stderr(const std::string& text);

struct RunOptions {
  std::string file;  // NASM, GNU as or C, by its extension (decode/front_end.h)
  std::vector<std::string> linked_files;  // more files linked with it into one program
  BuildOptions build;
  std::string entry;  // label; empty means `start` if defined, else the first byte
  std::vector<std::pair<std::string, uint32_t>> regs;   // "eax" = value
  std::vector<std::pair<Addr, std::string>> mem_files;  // load file contents at address
  uint64_t max_steps = Executor::kDefaultStepLimit;
  uint32_t max_memory_mib = Memory::kDefaultPageLimit / Memory::kPagesPerMiB;  // sandbox writes
  bool strict_memory = false;  // unmapped accesses fault instead of reading zero
  MachineConfig machine = p54c();
  // Where warnings about the inputs go (a --mem file over the program); none when empty.
  std::function<void(const std::string&)> warn = warn_on_stderr;
};

// One functional run of an assembled file: memory laid out, registers set, entry entered.
class RunSession {
 public:
  // Assembles and lays out the program (its image, its nobits sections zeroed, the stack,
  // the --mem files); a Diag for bad input (exit code 2).
  static std::variant<std::unique_ptr<RunSession>, Diag> create(const RunOptions& options);

  Executor& executor() { return *executor_; }
  const Program& program() const { return program_; }
  Memory& memory() { return memory_; }
  Addr entry() const { return entry_; }

  // Runs to a stop, calling on_step for every executed step.
  Step run(const std::function<void(const Step&)>& on_step = {});

  // The user-facing error for an aborted run: the instruction, its bytes and source line.
  Diag abort_diag(const Step& last) const;
  // The sandbox's warning that the stack left its region, if it did (once per run).
  std::optional<Diag> stack_warning() const;

 private:
  RunSession(Program program, Memory::Mode mode);
  Diag fetch_fault_diag(Addr target) const;
  Diag stack_fault_diag(const Step& last) const;

  Program program_;
  Memory memory_;
  std::unique_ptr<Executor> executor_;
  Addr entry_ = 0;
};

// --trace: a line per step to the caller's sink, or with as_json an object per step in the
// outcome's trace array; at most max_lines of them (the step limit allows far more).
struct TraceOptions {
  bool on = false;
  bool as_json = false;
  uint64_t max_lines = 1'000'000;
};
// `p5sim run`: the program run to its stop, traced as asked, and how it ended: the error
// of an aborted run, the warnings (the trace cut, the stack left its region) and the
// notes (what RDTSC returned); `file` as the user named it, for the warnings.
RunOutcome run_to_stop(RunSession& session, const std::string& file, const TraceOptions& trace,
                       const std::function<void(const std::string&)>& print_line);

// The address of a label given to an option (--entry, --loop-label): its full name, or a
// local label (".l") without its parent when only one parent has it.
std::variant<Addr, Diag> label_address(const Program& p, const std::string& label,
                                       std::string_view option);

// The kind of error a stopped run is (the exit code follows from it).
DiagKind diag_kind_of(StopReason stop);

// Parses a register name for --reg: the 32-bit GPR names, case-insensitive.
std::optional<Gpr> parse_gpr(std::string name);

}  // namespace p5
