// Flag instructions, LAHF/SAHF, NOP, CPUID, RDTSC, HLT.
#include "exec/context.h"
#include "exec/executor.h"
#include "exec/handlers.h"

namespace p5 {

using namespace eflags;

void exec_Clc(Context& c) { c.set_flags(CF, 0); }
void exec_Stc(Context& c) { c.set_flags(CF, CF); }
void exec_Cmc(Context& c) { c.set_flags(CF, c.cpu.eflags ^ CF); }
void exec_Cld(Context& c) { c.set_flags(DF, 0); }
void exec_Std(Context& c) { c.set_flags(DF, DF); }

constexpr uint32_t kLahfFlags = SF | ZF | AF | PF | CF;
void exec_Lahf(Context& c) {
  c.set_reg({0, Lane::High8}, (c.cpu.eflags & kLahfFlags) | kReserved1);
}
void exec_Sahf(Context& c) { c.set_flags(kLahfFlags, c.cpu.get({0, Lane::High8})); }

void exec_Nop(Context&) {}

// Leaf 0: highest leaf 1 and "GenuineIntel"; leaf 1: signature and feature flags of the
// configured machine. Higher leaves return leaf 1's data, as Intel documents for
// out-of-range inputs.
void exec_Cpuid(Context& c) {
  if (c.cpu.reg(Gpr::Eax) == 0) {
    c.set_gpr(Gpr::Eax, 1);
    c.set_gpr(Gpr::Ebx, 0x756E6547);  // "Genu"
    c.set_gpr(Gpr::Edx, 0x49656E69);  // "ineI"
    c.set_gpr(Gpr::Ecx, 0x6C65746E);  // "ntel"
    return;
  }
  c.set_gpr(Gpr::Eax, c.machine.config().cpuid_signature);
  c.set_gpr(Gpr::Ebx, 0);
  c.set_gpr(Gpr::Ecx, 0);
  c.set_gpr(Gpr::Edx, c.machine.config().cpuid_features);
}

void exec_Rdtsc(Context& c) {
  const uint64_t t = c.machine.time_stamp();
  c.set_gpr(Gpr::Eax, static_cast<uint32_t>(t));
  c.set_gpr(Gpr::Edx, static_cast<uint32_t>(t >> 32));
}

void exec_Hlt(Context& c) { c.stop = StopReason::Halted; }

}  // namespace p5
