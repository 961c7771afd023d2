#pragma once
#include <CLI/CLI.hpp>

#include <string>

#include "core/machine_config.h"

namespace p5::cli {

// The machine options `analyze` and `render` share: the preset and the effects made free.
struct MachineFlags {
  std::string cpu = "p54c-120";
  bool perfect_dcache = false, perfect_icache = false, perfect_btb = false, no_agi = false,
       no_pairing = false;

  // Declares --cpu, --perfect-dcache, --perfect-icache, --perfect-btb, --no-agi, --no-pairing.
  void add_to(CLI::App& command);
  // The preset with the flags applied.
  MachineConfig config() const;
};

}  // namespace p5::cli
