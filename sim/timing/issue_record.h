#pragma once
#include <array>
#include <cstdint>

#include "core/types.h"
#include "decode/insn.h"
#include "timing/pair_verdict.h"
#include "timing/stall_reason.h"

namespace p5 {

enum class Pipe : uint8_t { U, V };

struct StallEntry {
  StallReason reason;
  uint16_t cycles;
  uint8_t gpr;           // the register behind an AGI, else kNoGpr
  const Insn* culprit;   // the instruction that caused it (branch, producer), may be null
};

// One dynamic instruction as the pipeline issued it. A slot is one instruction alone in U
// or a U/V pair; its stalls are all recorded on the U member, so that summing stall cycles
// over records counts each lost cycle once: cycles = slots + stall cycles.
struct IssueRecord {
  static constexpr int kMaxStalls = 5;

  uint64_t seq = 0;
  const Insn* insn = nullptr;
  uint32_t iteration = 0;
  Cycle cycle = 0;      // first EX clock, from 0
  uint16_t cycles = 1;  // EX clocks of the slot
  Pipe pipe = Pipe::U;
  int64_t partner = -1;  // seq of the other member of the pair
  // On a U record: why the next instruction did not pair (rule Paired if it did).
  PairVerdict verdict;
  const Insn* next = nullptr;  // the V candidate that was refused
  std::array<StallEntry, kMaxStalls> stalls;  // the first stall_count are set
  uint8_t stall_count = 0;
  uint32_t repeats = 1;  // REP string iterations
  bool mispredicted = false;

  void add_stall(StallReason r, uint16_t n, uint8_t gpr = kNoGpr, const Insn* culprit = nullptr) {
    if (n > 0 && stall_count < kMaxStalls) stalls[stall_count++] = {r, n, gpr, culprit};
  }
  uint32_t stall_cycles() const {
    uint32_t n = 0;
    for (int i = 0; i < stall_count; ++i) n += stalls[static_cast<size_t>(i)].cycles;
    return n;
  }
};

// Views and counters receive every record as it is issued.
class IssueListener {
 public:
  virtual ~IssueListener() = default;
  virtual void on_issue(const IssueRecord& r) = 0;
};

}  // namespace p5
