#include "core/machine_config.h"

namespace p5 {

// The Pentium 120 of the seed's measurements (sections 19-20): the P54C core with an
// 8+8 KiB L1, 256 KiB of L2 and the fill and write latencies measured there.
MachineConfig p54c() {
  MachineConfig c;
  c.name = "p54c-120";
  return c;
}

}  // namespace p5
