#pragma once
#include <cstdint>
#include <span>
#include <string>

#include "core/types.h"
#include "exec/cpu_state.h"

struct uc_struct;

namespace p5::test {

// Unicorn (QEMU's x86 in UC_MODE_32) as the functional oracle for p5sim's executor.
class UnicornOracle {
 public:
  UnicornOracle();
  ~UnicornOracle();
  UnicornOracle(const UnicornOracle&) = delete;
  UnicornOracle& operator=(const UnicornOracle&) = delete;

  // Maps [addr, addr+size) rounded out to 4 KiB pages, read/write/execute.
  void map(Addr addr, uint32_t size);
  void write(Addr addr, std::span<const uint8_t> bytes);
  void read(Addr addr, std::span<uint8_t> out) const;

  // The general registers, EIP, EFLAGS and the x87 control word (the rest of the x87
  // state stays Unicorn's).
  void set_state(const CpuState& s);
  CpuState state() const;

  // Executes one whole instruction (all iterations of a REP string instruction).
  // Returns an empty string on success, else Unicorn's error text.
  std::string step();

 private:
  uc_struct* uc_ = nullptr;
};

}  // namespace p5::test
