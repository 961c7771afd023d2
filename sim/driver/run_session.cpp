#include "driver/run_session.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <iterator>

namespace p5 {

std::optional<Gpr> parse_gpr(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(), ::tolower);
  for (uint8_t g = 0; g < kGprCount; ++g)
    if (gpr_name(g) == name) return static_cast<Gpr>(g);
  return std::nullopt;
}

RunSession::RunSession(Program program, Memory::Mode mode)
    : program_(std::move(program)), memory_(mode) {}

std::variant<std::unique_ptr<RunSession>, Diag> RunSession::create(const RunOptions& o) {
  auto assembled = assemble(o.file);
  if (auto* d = std::get_if<Diag>(&assembled)) return *d;
  std::unique_ptr<RunSession> s(new RunSession(std::move(std::get<Program>(assembled)),
                                               o.strict_memory ? Memory::Mode::Strict
                                                               : Memory::Mode::Sandbox));
  const Program& p = s->program_;
  s->memory_.map(p.origin(), static_cast<uint32_t>(std::max<size_t>(p.image().size(), 1)));
  s->memory_.write_block(p.origin(), p.image());
  // The stack: 64 KiB below the initial ESP, mapped so that strict mode can use it.
  s->memory_.map(kInitialEsp - 0x10000, 0x10000);

  for (const auto& [addr, path] : o.mem_files) {
    std::ifstream f(path, std::ios::binary);
    if (!f) return Diag{path, 0, "cannot read file given to --mem", {}};
    std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)), {});
    s->memory_.map(addr, static_cast<uint32_t>(std::max<size_t>(bytes.size(), 1)));
    s->memory_.write_block(addr, bytes);
  }

  if (!o.entry.empty()) {
    auto a = p.symbol(o.entry);
    if (!a) return Diag{o.file, 0, fmt::format("no label '{}' in this file", o.entry), {}};
    s->entry_ = *a;
  } else {
    s->entry_ = p.symbol("start").value_or(p.origin());
  }

  s->executor_ = std::make_unique<Executor>(s->memory_, o.machine);
  Executor& ex = *s->executor_;
  ex.cpu().reg(Gpr::Esp) = kInitialEsp;
  for (const auto& [name, value] : o.regs) {
    auto g = parse_gpr(name);
    if (!g) return Diag{"", 0, fmt::format("--reg: unknown register '{}'", name), {}};
    ex.cpu().reg(*g) = value;
  }
  ex.set_step_limit(o.max_steps);
  ex.enter(s->entry_);
  return s;
}

Step RunSession::run(const std::function<void(const Step&)>& on_step) {
  for (;;) {
    Step st = executor_->step();
    if (st.stop != StopReason::None) return st;
    if (on_step) on_step(st);
  }
}

DiagKind diag_kind_of(StopReason stop) {
  switch (stop) {
    case StopReason::StepLimit: return DiagKind::StepLimit;
    case StopReason::MemoryFault: return DiagKind::MemoryFault;
    case StopReason::DivideError: return DiagKind::DivideError;
    case StopReason::Unsupported: return DiagKind::UnsupportedInstruction;
    case StopReason::InvalidOpcode: return DiagKind::InvalidOpcode;
    case StopReason::Halted: return DiagKind::Halted;
    default: return DiagKind::Input;
  }
}

Diag RunSession::abort_diag(const Step& last) const {
  const Insn* in = last.insn;
  const Addr at = in ? in->addr : executor_->cpu().eip;
  Diag d{program_.source_path(), program_.line_at(at), "", {}, diag_kind_of(last.stop), at};
  switch (last.stop) {
    case StopReason::StepLimit:
      d.message = fmt::format("step limit of {} reached (a runaway loop?); raise it with "
                              "--max-steps", executor_->steps());
      break;
    case StopReason::MemoryFault:
      d.message = fmt::format("memory fault: access to unmapped address 0x{:08x}",
                              last.fault_addr);
      break;
    case StopReason::DivideError:
      d.message = "divide error (#DE): divisor is zero or the quotient does not fit";
      break;
    case StopReason::Unsupported:
      d.message = fmt::format("unsupported instruction '{}': {}", in->text, in->problem);
      break;
    case StopReason::InvalidOpcode:
      d.message = "invalid opcode: " + in->problem;
      break;
    default:
      d.message = std::string(stop_reason_name(last.stop));
  }
  if (in) {
    d.notes.push_back(fmt::format("at 0x{:08x}: {}  ({})", in->addr, in->text, in->hex_bytes()));
    const std::string src = program_.source_line(program_.line_at(in->addr));
    if (!src.empty()) d.notes.push_back("source: " + src);
  } else {
    d.notes.push_back(fmt::format("eip = 0x{:08x}", at));
  }
  return d;
}

}  // namespace p5
