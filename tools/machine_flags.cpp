#include "tools/machine_flags.h"

namespace p5::cli {

void MachineFlags::add_to(CLI::App& command) {
  command.add_option("--cpu", cpu, "machine preset (p54c-120)")->check(CLI::IsMember({"p54c-120"}));
  command.add_flag("--perfect-dcache", perfect_dcache,
                   "every data access hits L1, writes drain at once");
  command.add_flag("--perfect-icache", perfect_icache, "every code fetch hits the code cache");
  command.add_flag("--perfect-btb", perfect_btb, "every branch predicted right");
  command.add_flag("--no-agi", no_agi, "address generation interlocks cost nothing");
  command.add_flag("--no-pairing", no_pairing, "never pair (what pairing buys)");
}

MachineConfig MachineFlags::config() const {
  MachineConfig m = p54c();
  m.perfect_dcache = perfect_dcache;
  m.perfect_icache = perfect_icache;
  m.perfect_btb = perfect_btb;
  m.agi = !no_agi;
  m.pairing = !no_pairing;
  return m;
}

}  // namespace p5::cli
