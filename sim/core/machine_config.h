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
};

MachineConfig p54c();

}  // namespace p5
