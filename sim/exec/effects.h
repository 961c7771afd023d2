#pragma once
#include <array>
#include <cstdint>

#include "core/flags.h"
#include "core/types.h"

namespace p5 {

// Trivially constructible: a step's access slots are filled, never cleared.
struct MemAccess {
  Addr addr;
  uint8_t size;  // bytes: 1, 2, 4 or 8
  bool write;
};

// What one executed step did, beyond the register state: the timing model's input.
struct Effects {
  static constexpr int kMaxAccesses = 8;  // PUSHAD/POPAD touch eight dwords
  std::array<MemAccess, kMaxAccesses> accesses;
  uint8_t access_count = 0;
  bool branch_taken = false;
  // A REP string instruction runs one iteration per step; true while more iterations
  // follow (EIP stays on the instruction).
  bool rep_continues = false;
  // A string instruction's direction (DF set: ESI and EDI count down), which its accesses
  // alone do not tell. Set by every string step and read only for one.
  bool string_down = false;
  Addr next_eip = 0;
  // Flags this step left undefined beyond the instruction's static set (the OF of a
  // multi-bit shift, say).
  FlagSet undefined_flags;
  // The step wrote into a line holding decoded code: only such writes can hit the code
  // cache, so only they are snooped (P5-TIMING 10.4).
  bool wrote_code = false;
  // The x87 control word an FLDCW, FLDENV, FRSTOR, FNINIT or FNSAVE left: its precision
  // times later divides. Set by those steps only, and read only for them.
  uint16_t fpu_control = 0;

  // Readies a reused Effects for the next step: resets every field a step may leave
  // unwritten. The accesses past access_count are never read, next_eip is set by every
  // step and string_down by every string step, and only a string step reads it.
  void begin_step() {
    access_count = 0;
    branch_taken = false;
    rep_continues = false;
    undefined_flags = FlagSet();
    wrote_code = false;
  }
};

enum class StopReason : uint8_t {
  None,
  Returned,     // the entry routine returned to the sentinel address
  Halted,       // HLT
  StepLimit,    // the step limit was reached
  DecodeLimit,  // the predecode cache is full: code rewritten PredecodeCache::kMaxInsns times
  MemoryFault,  // access to unmapped memory in strict mode
  FetchFault,   // EIP at bytes that hold no loaded or written code
  StackFault,   // the stack left its region (strict mode) or grew into the program image
  DivideError,  // #DE: divide by zero or quotient overflow
  Unsupported,  // an instruction p5sim does not execute
  InvalidOpcode,
  FpuException,  // an x87 exception the control word does not mask (#MF is not modelled)
};
std::string_view stop_reason_name(StopReason r);
// Aborted runs exit with code 3 (simulation aborted) or 2 (unsupported input).
inline bool is_abort(StopReason r) {
  return r != StopReason::None && r != StopReason::Returned && r != StopReason::Halted;
}

}  // namespace p5
