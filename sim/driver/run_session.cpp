#include "driver/run_session.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace p5 {
namespace {

namespace fs = std::filesystem;

constexpr uint64_t kAddressSpace = uint64_t{1} << 32;

// The contents of a --mem file for addr: a regular file that fits the address space from
// addr (a device could be read forever, a directory not at all).
std::variant<std::vector<uint8_t>, Diag> read_mem_file(Addr addr, const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) return Diag{path, 0, "--mem: no such file", {}};
  if (!fs::is_regular_file(st))
    return Diag{path,
                0,
                fs::is_directory(st) ? "--mem: is a directory, not a regular file"
                                     : "--mem: not a regular file",
                {}};
  const uintmax_t size = fs::file_size(path, ec);
  if (ec) return Diag{path, 0, "--mem: cannot read the file", {}};
  if (size >= kAddressSpace)
    return Diag{
        path,
        0,
        fmt::format("--mem: the file ({} bytes) is larger than the 4 GiB address space", size),
        {}};
  if (addr + size > kAddressSpace)
    return Diag{
        path, 0, fmt::format("--mem: {} bytes from 0x{:08x} runs past 0xFFFFFFFF", size, addr), {}};
  std::vector<uint8_t> bytes(size);
  std::ifstream f(path, std::ios::binary);
  f.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (!f || static_cast<uintmax_t>(f.gcount()) != size)
    return Diag{path, 0, "--mem: cannot read the file", {}};
  return bytes;
}

// Bytes outside the data sections are code, however they were written (`db` included).
bool holds_code(const Program& p) {
  for (const Program::Section& sec : p.sections())
    if (!sec.nobits && sec.length > 0 && sec.name != ".data" && sec.name != ".rodata") return true;
  return false;
}

constexpr StackRegion kStack{kInitialEsp - 0x10000, kInitialEsp};

std::string at_text(const Insn& in) {
  return fmt::format("at 0x{:08x}: {}  ({})", in.addr, in.text, in.hex_bytes());
}

// A source line for a message: without its comment, blanks collapsed, at most 60 characters.
std::string brief_source(std::string_view line) {
  line = line.substr(0, line.find(';'));
  std::string out;
  for (char ch : line) {
    const bool blank = ch == ' ' || ch == '\t';
    if (blank && (out.empty() || out.back() == ' ')) continue;
    out += blank ? ' ' : ch;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  if (out.size() > 60) out = out.substr(0, 57) + "...";
  return out;
}

}  // namespace

std::variant<Addr, Diag> label_address(const Program& p, const std::string& label,
                                       std::string_view option) {
  if (auto a = p.symbol(label)) return *a;
  std::vector<std::string> candidates;
  if (label.starts_with('.'))
    for (const auto& [name, addr] : p.symbols())
      if (name.size() > label.size() && name.ends_with(label)) candidates.push_back(name);
  if (candidates.size() == 1) return *p.symbol(candidates.front());
  if (candidates.size() > 1)
    return Diag{p.source_path(),
                0,
                fmt::format("{} {}: the local label is in several places, name one of: {}", option,
                            label, fmt::join(candidates, ", ")),
                {},
                DiagKind::Usage};
  return Diag{p.source_path(), 0, fmt::format("{}: no label '{}' in this file", option, label), {}};
}

void warn_on_stderr(const std::string& text) { fmt::print(stderr, "warning: {}\n", text); }

std::optional<Gpr> parse_gpr(std::string name) {
  for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (uint8_t g = 0; g < kGprCount; ++g)
    if (gpr_name(g) == name) return static_cast<Gpr>(g);
  return std::nullopt;
}

RunSession::RunSession(Program program, Memory::Mode mode)
    : program_(std::move(program)), memory_(mode) {}

std::variant<std::unique_ptr<RunSession>, Diag> RunSession::create(const RunOptions& o) {
  std::vector<std::string> files = {o.file};
  files.insert(files.end(), o.linked_files.begin(), o.linked_files.end());
  auto assembled = build_program(files, o.build);
  if (auto* d = std::get_if<Diag>(&assembled)) return *d;
  if (const Program& p = std::get<Program>(assembled); !holds_code(p))
    return Diag{o.file, 0, "no code in this file",
                p.image().empty() ? std::vector<std::string>{}
                                  : std::vector<std::string>{"it holds only data sections"}};
  std::unique_ptr<RunSession> s(
      new RunSession(std::move(std::get<Program>(assembled)),
                     o.strict_memory ? Memory::Mode::Strict : Memory::Mode::Sandbox));
  const Program& p = s->program_;
  s->memory_.set_page_limit(o.max_memory_mib * Memory::kPagesPerMiB);
  s->memory_.map(p.origin(), static_cast<uint32_t>(std::max<size_t>(p.image().size(), 1)));
  s->memory_.load(p.origin(), p.image());
  for (const Program::Section& sec : p.sections())
    if (sec.nobits) s->memory_.map(sec.start, sec.length);  // fresh pages read as zero
  // The stack: 64 KiB below the initial ESP, mapped so that strict mode can use it.
  s->memory_.map(kStack.lo, kStack.hi - kStack.lo);

  for (const auto& [addr, path] : o.mem_files) {
    auto read = read_mem_file(addr, path);
    if (auto* d = std::get_if<Diag>(&read)) return *d;
    const auto& bytes = std::get<std::vector<uint8_t>>(read);
    const uint64_t last = uint64_t{addr} + std::max<size_t>(bytes.size(), 1) - 1;
    // Over the image, the bytes that run or are read are not the ones assembled (reports
    // show the assembled code); over .bss it is a buffer being filled, which is fine.
    if (o.warn && addr < p.end() && last >= p.origin())
      o.warn(fmt::format("--mem {} at 0x{:08x}-0x{:08x} overlaps the program image of {} at "
                         "0x{:08x}-0x{:08x}: its bytes replace the assembled ones",
                         path, addr, last, o.file, p.origin(), p.end() - 1));
    s->memory_.map(addr, static_cast<uint32_t>(last - addr + 1));
    s->memory_.load(addr, bytes);
  }

  if (!o.entry.empty()) {
    auto a = label_address(p, o.entry, "--entry");
    if (auto* d = std::get_if<Diag>(&a)) return *d;
    s->entry_ = std::get<Addr>(a);
  } else {
    s->entry_ = p.symbol("start").value_or(p.origin());
  }

  s->executor_ = std::make_unique<Executor>(s->memory_, o.machine);
  Executor& ex = *s->executor_;
  ex.cpu().reg(Gpr::Esp) = kInitialEsp;
  ex.set_stack(kStack);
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
    case StopReason::StepLimit:
    case StopReason::DecodeLimit: return DiagKind::StepLimit;
    case StopReason::MemoryFault: return DiagKind::MemoryFault;
    case StopReason::FetchFault: return DiagKind::FetchFault;
    case StopReason::StackFault: return DiagKind::StackFault;
    case StopReason::DivideError: return DiagKind::DivideError;
    case StopReason::FpuException: return DiagKind::FpuException;
    case StopReason::Unsupported: return DiagKind::UnsupportedInstruction;
    case StopReason::InvalidOpcode: return DiagKind::InvalidOpcode;
    case StopReason::Halted: return DiagKind::Halted;
    default: return DiagKind::Input;
  }
}

// Named after the instruction that led there: the branch, or the last one before the gap.
Diag RunSession::fetch_fault_diag(Addr target) const {
  const Insn* from = executor_->last_insn();
  Diag d{program_.file_at(target), program_.line_at(target), "", {}, DiagKind::FetchFault, target};
  d.notes.push_back("code is the program image, --mem files and bytes the program wrote");
  if (memory_.holds_code(target, 1)) {
    d.message = fmt::format("the instruction at 0x{:08x} runs past the end of the code", target);
    return d;
  }
  if (!from) {
    d.message = fmt::format("execution starts at 0x{:08x}, which holds no code", target);
    return d;
  }
  d.file = program_.file_at(from->addr);
  d.line = program_.line_at(from->addr);
  d.address = from->addr;
  if (from->addr + from->length == target) {
    d.message = fmt::format("execution ran past the end of the code at 0x{:08x}", target);
  } else {
    const char* what = from->op == Op::Call ? "call" : from->op == Op::Ret ? "return" : "jump";
    d.message = fmt::format("{} to 0x{:08x}, which holds no code", what, target);
  }
  const std::string src = brief_source(program_.source_text_at(from->addr));
  if (d.line && !src.empty()) d.message += fmt::format(" (from line {}: {})", d.line, src);
  d.notes.insert(d.notes.begin(), at_text(*from));
  return d;
}

Diag RunSession::stack_fault_diag(const Step& last) const {
  const Insn& in = *last.insn;
  const Addr esp = executor_->cpu().reg(Gpr::Esp);
  const StackRegion& st = executor_->stack();
  Diag d{
      program_.file_at(in.addr), program_.line_at(in.addr), "", {}, DiagKind::StackFault, in.addr};
  if (last.fault_addr >= st.hi)
    d.message = fmt::format("stack underflow: access at 0x{:08x}, above the initial ESP "
                            "0x{:08x} (more pops than pushes?)",
                            last.fault_addr, st.hi);
  else if (memory_.is_loaded(last.fault_addr))
    d.message = fmt::format("stack overflow: the stack grew down into {} at 0x{:08x} "
                            "(ESP = 0x{:08x}; a runaway recursion?)",
                            program_.contains(last.fault_addr & ~(Memory::kPageSize - 1)) ||
                                    program_.contains(last.fault_addr)
                                ? "the program"
                                : "a --mem file",
                            last.fault_addr, esp);
  else
    d.message = fmt::format("stack overflow: access at 0x{:08x}, below the 64 KiB stack "
                            "0x{:08x}-0x{:08x} (ESP = 0x{:08x}; a runaway recursion?)",
                            last.fault_addr, st.lo, st.hi, esp);
  d.notes.push_back(at_text(in));
  return d;
}

std::optional<Diag> RunSession::stack_warning() const {
  const auto& w = executor_->stack_warning();
  if (!w) return std::nullopt;
  const StackRegion& st = executor_->stack();
  Diag d{program_.file_at(w->insn_addr),
         program_.line_at(w->insn_addr),
         fmt::format("the stack left its 64 KiB region 0x{:08x}-0x{:08x}: ESP = 0x{:08x}", st.lo,
                     st.hi, w->esp),
         {},
         DiagKind::StackFault,
         w->insn_addr};
  if (const Insn* in = executor_->insn_at(w->insn_addr)) d.notes.push_back(at_text(*in));
  d.notes.push_back("with --strict-memory this is a stack fault");
  return d;
}

Diag RunSession::abort_diag(const Step& last) const {
  if (last.stop == StopReason::FetchFault) return fetch_fault_diag(last.fault_addr);
  if (last.stop == StopReason::StackFault) return stack_fault_diag(last);
  const Insn* in = last.insn;
  const Addr at = in ? in->addr : executor_->cpu().eip;
  Diag d{program_.file_at(at), program_.line_at(at), "", {}, diag_kind_of(last.stop), at};
  switch (last.stop) {
    case StopReason::StepLimit:
      d.message = fmt::format("step limit of {} reached (a runaway loop?); raise it with "
                              "--max-steps",
                              executor_->steps());
      break;
    case StopReason::DecodeLimit:
      d.message = fmt::format("p5sim holds {} decoded instructions, its limit (code "
                              "rewritten without end, or a runaway through memory the "
                              "program wrote?)",
                              executor_->insn_count());
      break;
    case StopReason::MemoryFault:
      d.message =
          memory_.out_of_pages()
              ? fmt::format("memory fault: the write to 0x{:08x} needs more than the "
                            "sandbox's {} MiB (a runaway pointer?); raise it with "
                            "--max-memory",
                            last.fault_addr, memory_.page_limit() / Memory::kPagesPerMiB)
              : fmt::format("memory fault: access to unmapped address 0x{:08x}", last.fault_addr);
      break;
    case StopReason::DivideError:
      d.message = "divide error (#DE): divisor is zero or the quotient does not fit";
      break;
    case StopReason::FpuException:
      d.message = fmt::format("unmasked x87 exception: {} (the hardware would raise #MF, which "
                              "p5sim does not model; mask it in the control word)",
                              x87::exception_names(static_cast<uint16_t>(last.fault_addr)));
      break;
    case StopReason::Unsupported:
      d.message = fmt::format("unsupported instruction '{}': {}", in->text, in->problem);
      break;
    case StopReason::InvalidOpcode: d.message = "invalid opcode: " + in->problem; break;
    default: d.message = std::string(stop_reason_name(last.stop));
  }
  // A step limit stops before its next instruction: name that one.
  const Insn* shown = in ? in : executor_->insn_at(at);
  if (shown) {
    d.notes.push_back((in ? "" : "next: ") + at_text(*shown));
    const std::string src = program_.source_text_at(shown->addr);
    if (!src.empty()) d.notes.push_back("source: " + src);
  } else {
    d.notes.push_back(fmt::format("eip = 0x{:08x}", at));
  }
  return d;
}

RunOutcome run_to_stop(RunSession& session, const std::string& file, const TraceOptions& trace,
                       const std::function<void(const std::string&)>& print_line) {
  Executor& ex = session.executor();
  RunOutcome o;
  if (trace.on && trace.as_json) o.trace = nlohmann::json::array();
  bool rdtsc = false;
  uint64_t traced = 0, untraced = 0;
  X87State fpu_before = ex.cpu().fpu;
  const Step last = session.run([&](const Step& s) {
    rdtsc |= s.insn->op == Op::Rdtsc;
    o.used_fpu |= has_trait(s.insn->op, OpTrait::X87);
    if (!trace.on) return;
    if (traced == trace.max_lines) {
      ++untraced;
      return;
    }
    ++traced;
    if (o.trace)
      o.trace->push_back(trace_json(session.program(), ex.cpu(), *s.insn, s.fx, fpu_before));
    else
      print_line(trace_line(session.program(), ex.cpu(), *s.insn, s.fx, fpu_before));
    fpu_before = ex.cpu().fpu;
  });
  o.stop = last.stop;
  o.exit_reason = stop_reason_name(last.stop);
  if (last.insn) o.exit_address = last.insn->addr;
  if (untraced)
    o.warnings.push_back({file,
                          0,
                          fmt::format("the trace shows the first {} instructions, not the {} "
                                      "after them; raise the limit with --trace-max-lines",
                                      traced, untraced),
                          {}});
  o.steps = ex.steps();
  if (is_abort(last.stop)) o.error = session.abort_diag(last);
  if (auto w = session.stack_warning()) o.warnings.push_back(*w);
  if (rdtsc)
    o.notes.push_back("RDTSC returned the count of instructions executed before it: `run` "
                      "has no timing model (`analyze` gives the simulated clock)");
  return o;
}

}  // namespace p5
