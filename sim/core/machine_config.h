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
  uint8_t jcc_mispredict_u = 3;    // extra clocks, Jcc in U [8.11, IDM97 2.2]
  uint8_t jcc_mispredict_v = 4;    // extra clocks, Jcc in V (verified in WB) [8.11, 1.5]
  uint8_t other_mispredict = 3;    // JMP/CALL/RET/indirect/LOOP [8.11, 15.1, AFIT note e]
  uint8_t misapplied_penalty = 3;  // a BTB entry predicting a non-branch pair [8.7]

  // --- Memory (sections 4.3-4.5, 9, 10), the Pentium 120 of seed sections 19-20 ---
  // --perfect-dcache: every data access hits L1 and writes drain at once (what the
  // loops' stated figures assume); banks and misalignment still apply.
  bool perfect_dcache = false;
  // Every code fetch hits the code cache (the pipeline rules' tests assume hot code).
  bool perfect_icache = false;
  // L1 and L2 lines [9.1, 10.1]; at most Memory's code line (kCodeLineBits), by which
  // writes to code are told.
  uint32_t line_bytes = 32;
  uint32_t l1d_bytes = 8192;  // 2-way, 128 sets, LRU, write-back, no write-allocate [9.1, 9.3]
  uint32_t l1d_ways = 2;
  uint32_t l1i_bytes = 8192;  // 2-way, LRU [10.1]
  uint32_t l1i_ways = 2;
  // The board's second-level cache: 256 KiB on the seed's machine (section 19: "Pentium
  // 120, L1:8+8k, L2:256k"); direct mapped, as the asynchronous and pipelined-burst L2s
  // of P5 boards were (an assumption: the seed does not say).
  uint32_t l2_bytes = 256 * 1024;
  uint32_t l2_ways = 1;
  // A line fill into L1 from L2: "exactly 18 clock ticks" (seed section 20, measured with
  // the time stamp counter on the Pentium 120).
  uint16_t l2_fill_clocks = 18;
  // A line fill from RAM (L2 miss): "40-45 clock ticks minimum" (seed section 20).
  uint16_t ram_fill_clocks = 42;
  // A write that misses L1 goes to a write buffer, which drains to the bus in this many
  // clocks. Seed section 19: "writing to a byte ... not present in the L1 cache takes 8
  // clock ticks (no matter if the byte is present in the L2 cache)", measured as in its
  // section 20 (a loop's time minus that of the same loop without the access, 2 clocks a
  // turn): back-to-back missing stores then run at 10 clocks a turn, one drained write per
  // 10 clocks (asm/calibration/write.asm).
  uint16_t bus_write_clocks = 10;
  // Writing back a dirty line evicted from L1 occupies the bus like a fill from L2 (a
  // 32-byte burst to the same L2; an assumption, the sources give no figure).
  uint16_t writeback_clocks = 18;
  static constexpr uint32_t write_buffers = 2;  // one per pipe [9.4]
  uint8_t bank_conflict_clocks = 1;             // V waits a clock when bits 2-4 match [4.3, 4.4]
  uint8_t misaligned_clocks = 3;                // "at least 3 extra clocks" [9.8]
  // Executing code right after writing it: "about 19 clocks on P1" [10.5].
  uint16_t smc_clocks = 19;

  // --- Effects made free, one at a time, by `analyze --bottlenecks` (no real machine) ---
  // Any two instructions pair, except that an NP instruction stays alone and a branch is
  // the last of its pair: what the pairing rules of 3.1-3.14 cost.
  bool free_pairing_rules = false;
  // Every instruction takes one clock in EX: what multi-cycle instructions cost (4.1, 11).
  bool single_clock_ex = false;
  // A data line fill arrives at once and leaves the bus free; the tags still change: what
  // data cache misses cost (9.3, 9.7).
  bool free_data_fills = false;
  // A write never waits for a write buffer and drains at once: what the write buffers
  // cost (9.4).
  bool free_write_buffers = false;
  // No FP instruction waits (for a result, the FP unit, FMUL spacing or the status word),
  // MUL/IMUL do not wait for a divide, an FP/FXCH pair costs nothing before integer code:
  // what the FP pipeline's waits cost (12).
  bool free_fp_waits = false;
};

MachineConfig p54c();  // the preset `p54c-120`, the default

}  // namespace p5
