#pragma once
#include "decode/insn.h"

namespace p5 {

struct Context;
// Executes one decoded instruction (handlers.h declares the bodies).
using Handler = void (*)(Context&);
// The handler for a decoded instruction, chosen once, when it is decoded; null for one
// p5sim cannot run.
Handler handler_for(const Insn& in);

}  // namespace p5
