#include "timing/fp_rules.h"

#include <algorithm>

namespace p5 {
namespace {

uint8_t clamp(int clocks) { return static_cast<uint8_t>(std::clamp(clocks, 0, 255)); }

bool is_multiply(const Insn& in) {
  return in.op == Op::Mul || in.op == Op::Imul1 || in.op == Op::Imul2 || in.op == Op::Imul3;
}

// The clocks until the instruction's result can be used, from its first EX clock.
int latency_of(const FpFacts& f, const FpScoreboard& fp) {
  return f.kind == FpKind::Divide ? fp.divide_clocks + f.latency : f.latency;
}

// FDIV's clocks at the precision control of a control word (12.3).
uint8_t divide_clocks(uint16_t control) {
  switch (control >> 8 & 3) {
    case 0: return 19;   // 24 bits
    case 2: return 33;   // 53 bits
    default: return 39;  // 64 bits (and the reserved setting)
  }
}

// Moves the entries with the stack: a push shifts them down one place, pops up (by
// index, which GCC's array-bounds analysis follows where it misreads std::rotate).
template <typename T>
void follow_stack(std::array<T, 8>& a, int change) {
  if (change > 0) {
    for (size_t i = 7; i > 0; --i) a[i] = a[i - 1];
    a[0] = T{};
  } else if (change < 0) {
    const auto n = static_cast<size_t>(-change);
    for (size_t i = 0; i < 8; ++i) a[i] = i + n < 8 ? a[i + n] : T{};
  }
}

void exchange(FpScoreboard& fp, unsigned i) {
  std::swap(fp.ready[0], fp.ready[i]);
  std::swap(fp.store_ready[0], fp.store_ready[i]);
  std::swap(fp.producer[0], fp.producer[i]);
}

}  // namespace

bool sets_fp_precision(const Insn& in) {
  return in.op == Op::Fldcw || in.op == Op::Fldenv || in.op == Op::Frstor || in.op == Op::Fninit ||
         in.op == Op::Fnsave;
}

uint16_t fp_wait(const Insn& u, const Insn* v, const FpScoreboard& fp, uint16_t after,
                 SlotRecord& r) {
  if (!fp.active) [[likely]]
    return 0;
  unsigned needed = after;
  StallReason reason = StallReason::FpOperand;
  const Insn* culprit = nullptr;
  auto need = [&](unsigned at, StallReason why, const Insn* by) {
    if (at <= needed) return;
    needed = at;
    reason = why;
    culprit = by;
  };
  const FpFacts& f = u.fp;
  if (f.kind != FpKind::None) {
    if (f.kind != FpKind::Exchange)
      for (unsigned i = 0; i < 8; ++i)
        if (f.reads >> i & 1)
          need(f.kind == FpKind::Store ? fp.store_ready[i] : fp.ready[i], StallReason::FpOperand,
               fp.producer[i]);
    need(fp.unit_busy, StallReason::FpBusy, fp.unit_holder);
    if (f.kind == FpKind::Mul) need(fp.fmul_gap, StallReason::FmulThroughput, nullptr);
    if (f.kind == FpKind::StatusRead) need(fp.status_ready, StallReason::FpStatus, nullptr);
  } else if (is_multiply(u) || (v && is_multiply(*v))) {
    need(fp.divide_left, StallReason::MultiplyAfterDivide, fp.unit_holder);
  }
  const auto wait = static_cast<uint16_t>(needed - after);
  r.add_stall(reason, wait, kNoGpr, culprit);
  // An FP instruction and FXCH followed by anything but an FP instruction: one clock.
  const uint16_t imperfect = fp.fxch_pair && f.kind == FpKind::None ? 1 : 0;
  r.add_stall(StallReason::FxchThenInteger, imperfect);
  return static_cast<uint16_t>(wait + imperfect);
}

uint8_t fp_unit_clocks(const Insn& u, const FpScoreboard& fp) {
  const FpFacts& f = u.fp;
  return f.kind == FpKind::Divide || f.kind == FpKind::Sqrt
             ? static_cast<uint8_t>(latency_of(f, fp))
             : uint8_t{0};
}

void fp_advance(FpScoreboard& fp, const SlotMember& u, const SlotMember* v, uint16_t start,
                uint16_t length) {
  if (!fp.active && u.insn->fp.kind == FpKind::None) [[likely]]
    return;
  const int elapsed = start + length;
  auto pass = [&](uint8_t& clocks) { clocks = clamp(clocks - elapsed); };
  for (unsigned i = 0; i < 8; ++i) {
    pass(fp.ready[i]);
    pass(fp.store_ready[i]);
    if (fp.ready[i] == 0 && fp.store_ready[i] == 0) fp.producer[i] = nullptr;
  }
  pass(fp.unit_busy);
  pass(fp.divide_left);
  pass(fp.fmul_gap);
  pass(fp.status_ready);
  if (fp.divide_left == 0) fp.unit_holder = nullptr;
  fp.fxch_pair = 0;
  const Insn& in = *u.insn;
  const FpFacts& f = in.fp;
  if (f.kind == FpKind::None) return;

  fp.active = 1;
  const int latency = latency_of(f, fp);
  const uint8_t ready = clamp(latency - length), store_ready = clamp(latency + 1 - length);
  const bool results = f.kind != FpKind::Store && f.kind != FpKind::Compare &&
                       f.kind != FpKind::StatusRead && f.kind != FpKind::Exchange;
  if (f.kind == FpKind::Exchange) exchange(fp, in.fpu_index);
  if (results) {
    for (unsigned i = 0; i < 8; ++i) {
      if (!(f.writes >> i & 1)) continue;
      fp.ready[i] = ready;
      fp.store_ready[i] = store_ready;
      fp.producer[i] = &in;
    }
  }
  follow_stack(fp.ready, f.stack_change);
  follow_stack(fp.store_ready, f.stack_change);
  follow_stack(fp.producer, f.stack_change);
  if (results && f.stack_change > 0) {
    fp.ready[0] = ready;
    fp.store_ready[0] = store_ready;
    fp.producer[0] = &in;
  }
  if (f.kind == FpKind::Divide || f.kind == FpKind::Sqrt) {
    fp.unit_busy = clamp(latency - 2 - length);
    fp.divide_left = clamp(latency - length);
    fp.unit_holder = &in;
  }
  if (f.kind == FpKind::Mul) fp.fmul_gap = clamp(2 - length);
  if (f.kind != FpKind::StatusRead) fp.status_ready = clamp(std::max<int>(ready, 0) + 4);
  if (sets_fp_precision(in)) fp.divide_clocks = divide_clocks(u.step->fx.fpu_control);
  if (v && v->insn->op == Op::Fxch) {
    exchange(fp, v->insn->fpu_index);
    fp.fxch_pair = 1;
  }
}

}  // namespace p5
