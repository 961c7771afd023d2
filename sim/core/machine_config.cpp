#include "core/machine_config.h"

namespace p5 {

MachineConfig p54c() {
  MachineConfig c;
  c.name = "p54c";
  return c;
}

}  // namespace p5
