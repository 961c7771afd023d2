#include "support/unicorn_oracle.h"

#include <unicorn/unicorn.h>

#include <stdexcept>

namespace p5::test {
namespace {

constexpr int kGprIds[] = {UC_X86_REG_EAX, UC_X86_REG_ECX, UC_X86_REG_EDX, UC_X86_REG_EBX,
                           UC_X86_REG_ESP, UC_X86_REG_EBP, UC_X86_REG_ESI, UC_X86_REG_EDI};

void check(uc_err e, const char* what) {
  if (e != UC_ERR_OK) throw std::runtime_error(std::string(what) + ": " + uc_strerror(e));
}

}  // namespace

UnicornOracle::UnicornOracle() { check(uc_open(UC_ARCH_X86, UC_MODE_32, &uc_), "uc_open"); }

UnicornOracle::~UnicornOracle() { uc_close(uc_); }

void UnicornOracle::map(Addr addr, uint32_t size) {
  const uint64_t begin = addr & ~0xFFFull;
  const uint64_t end = (static_cast<uint64_t>(addr) + size + 0xFFF) & ~0xFFFull;
  for (uint64_t p = begin; p < end; p += 0x1000) {
    uc_err e = uc_mem_map(uc_, p, 0x1000, UC_PROT_ALL);
    if (e != UC_ERR_OK && e != UC_ERR_MAP) check(e, "uc_mem_map");
  }
}

void UnicornOracle::write(Addr addr, std::span<const uint8_t> bytes) {
  check(uc_mem_write(uc_, addr, bytes.data(), bytes.size()), "uc_mem_write");
}

void UnicornOracle::read(Addr addr, std::span<uint8_t> out) const {
  check(uc_mem_read(uc_, addr, out.data(), out.size()), "uc_mem_read");
}

void UnicornOracle::set_state(const CpuState& s) {
  for (int i = 0; i < kGprCount; ++i) {
    uint32_t v = s.gpr[static_cast<size_t>(i)];
    check(uc_reg_write(uc_, kGprIds[i], &v), "uc_reg_write");
  }
  uint32_t eip = s.eip, fl = s.eflags;
  check(uc_reg_write(uc_, UC_X86_REG_EIP, &eip), "uc_reg_write eip");
  check(uc_reg_write(uc_, UC_X86_REG_EFLAGS, &fl), "uc_reg_write eflags");
  // Unicorn's x87 does not start as after FNINIT (its control word reads 0): given p5sim's,
  // so that FNSTCW and the precision and rounding in force agree.
  uint16_t control = s.fpu.control;
  check(uc_reg_write(uc_, UC_X86_REG_FPCW, &control), "uc_reg_write fpcw");
}

CpuState UnicornOracle::state() const {
  CpuState s;
  for (int i = 0; i < kGprCount; ++i) {
    uint32_t v = 0;
    uc_reg_read(uc_, kGprIds[i], &v);
    s.gpr[static_cast<size_t>(i)] = v;
  }
  uc_reg_read(uc_, UC_X86_REG_EIP, &s.eip);
  uc_reg_read(uc_, UC_X86_REG_EFLAGS, &s.eflags);
  uc_reg_read(uc_, UC_X86_REG_FPCW, &s.fpu.control);
  return s;
}

std::string UnicornOracle::step() {
  uint32_t start = 0;
  uc_reg_read(uc_, UC_X86_REG_EIP, &start);
  // A REP string instruction may stop after one iteration with EIP unchanged: go on until
  // EIP leaves it (a bounded number of times, in case of a jump to itself).
  for (int i = 0; i < 1'000'000; ++i) {
    uint32_t eip = 0;
    uc_reg_read(uc_, UC_X86_REG_EIP, &eip);
    uc_err e = uc_emu_start(uc_, eip, 0xFFFFFFFFull, 0, 1);
    if (e != UC_ERR_OK) return uc_strerror(e);
    uc_reg_read(uc_, UC_X86_REG_EIP, &eip);
    if (eip != start) return {};
  }
  return "instruction does not finish";
}

}  // namespace p5::test
