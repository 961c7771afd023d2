#pragma once
#include <cstdint>
#include <string>

namespace p5 {

// Every parameter of the simulated machine, each with its source. Later timing units add
// their fields here; presets are built by the functions below.
struct MachineConfig {
  std::string name;
  // CPUID leaf 1 EAX: family 5, model 2 (P54C, 75-200 MHz), stepping 0xC.
  // [Intel AP-485 "Processor Identification and the CPUID Instruction", table 3]
  uint32_t cpuid_signature = 0x0000052C;
  // CPUID leaf 1 EDX: FPU, VME, DE, PSE, TSC, MSR, MCE, CX8 (bits 0-5, 7, 8); no CMOV, no
  // MMX. [AP-485, table 5: feature flags of the Pentium processor]
  uint32_t cpuid_features = 0x000001BF;

  // --- Pipelines (P5-TIMING.md sections 1-7) ---
  // U/V pairing on; --no-pairing turns it off to show what pairing buys. [1.8]
  bool pairing = true;
  // Neither instruction of a pair may be longer than this many bytes, prefixes not
  // counted. [3.14, IMMX 3.3.1]
  uint8_t max_pair_length = 7;
  // Code not yet executed from the code cache pairs only after a 1-byte instruction.
  // [3.13, AF20 rule 9]
  bool first_execution_rule = true;
  // One clock when an address register was written in the previous clock; --no-agi
  // makes it free. [6.1]
  bool agi = true;
  uint8_t agi_clocks = 1;
  // Each prefix byte (and the 0Fh escape except on a near Jcc) costs one decode clock.
  // [3.11, 7.1]
  uint8_t prefix_clocks = 1;
  // Extra clocks of earlier instructions hide prefix decode clocks of the next this many
  // issue slots (Agner's shadowing rule). [7.2, 15.8]
  uint8_t prefix_shadow_slots = 2;

  // --- Branch prediction (section 8, P1) ---
  bool perfect_btb = false;  // --perfect-btb: every branch predicted right
  uint16_t btb_sets = 64;    // 256 entries, 4-way [8.1, AF20 3.2]; a power of two
  uint8_t btb_ways = 4;
  uint8_t jcc_mispredict_u = 3;  // extra clocks, Jcc in U [8.11, IDM97 2.2]
  uint8_t jcc_mispredict_v = 4;  // extra clocks, Jcc in V (verified in WB) [8.11, 1.5]
  uint8_t other_mispredict = 3;  // JMP/CALL/RET/indirect/LOOP [8.11, 15.1, AFIT note e]
  uint8_t misapplied_penalty = 3;  // a BTB entry predicting a non-branch pair [8.7]

  // --- Data cache (the memory model comes later; every access hits until then) ---
  bool perfect_dcache = false;
};

MachineConfig p54c();

}  // namespace p5
