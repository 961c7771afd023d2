#include "exec/executor.h"

namespace p5 {
namespace {

constexpr Handler kHandlers[] = {
#define P5_OP(name, ...) &exec_##name,
#include "decode/op_table.def"
#undef P5_OP
};

}  // namespace

Handler handler_for(const Insn& in) {
  switch (in.op) {
#define P5_SHAPED(name) \
  case Op::name:        \
    if (Handler h = shaped_##name(in)) return h; \
    break;
#include "exec/shaped_ops.def"
#undef P5_SHAPED
    default: break;
  }
  return kHandlers[static_cast<int>(in.op)];
}

std::string_view stop_reason_name(StopReason r) {
  switch (r) {
    case StopReason::None: return "none";
    case StopReason::Returned: return "returned";
    case StopReason::Halted: return "hlt";
    case StopReason::StepLimit: return "step_limit";
    case StopReason::MemoryFault: return "memory_fault";
    case StopReason::DivideError: return "divide_error";
    case StopReason::Unsupported: return "unsupported_instruction";
    case StopReason::InvalidOpcode: return "invalid_opcode";
  }
  return "?";
}

Executor::Executor(Memory& mem, MachineConfig config)
    : mem_(mem), config_(std::move(config)), cache_(mem) {}

void Executor::enter(Addr entry) {
  cpu_.reg(Gpr::Esp) -= 4;
  mem_.write(cpu_.reg(Gpr::Esp), 4, kReturnSentinel);
  cpu_.eip = entry;
}

const PredecodeCache::Entry* Executor::start_rarely(Step& s, const PredecodeCache::Entry* e) {
  s.insn = nullptr;
  s.fx.next_eip = 0;
  if (steps_ >= step_limit_) {
    s.stop = StopReason::StepLimit;
    return nullptr;
  }
  if (!e && rep_entry_ && steps_ == rep_step_ && cpu_.eip == rep_entry_->insn.addr) {
    ++rep_step_;
    return rep_entry_;
  }
  if (!e) {
    // The sentinel is never decoded, so only a cache miss can be a return to it.
    if (cpu_.eip == kReturnSentinel) {
      s.stop = StopReason::Returned;
      return nullptr;
    }
    e = &cache_.decode(cpu_.eip);
  }
  if (!e->handler) {
    s.insn = &e->insn;
    s.stop = e->insn.op == Op::Invalid ? StopReason::InvalidOpcode : StopReason::Unsupported;
    return nullptr;
  }
  return e;
}

void Executor::stopped(Step& s, const Context& c) {
  s.stop = c.stop;
  s.fault_addr = c.fault_addr;
  if (c.stop == StopReason::Halted) {
    cpu_.eip = s.fx.next_eip;
    ++steps_;
  }
}

void Executor::drop_written_code(Step& s, const PredecodeCache::Entry& e) {
  s.fx.wrote_code = true;
  for (const auto& w : mem_.code_writes()) cache_.invalidate(w.addr, w.size);
  mem_.clear_code_writes();
  if (s.fx.rep_continues && cache_.cached(e.insn.addr) != &e) {
    rep_entry_ = &e;
    rep_step_ = steps_;
  }
}

Step Executor::run() {
  for (;;) {
    Step s = step();
    if (s.stop != StopReason::None) return s;
  }
}

}  // namespace p5
