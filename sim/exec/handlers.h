#pragma once
#include "decode/insn.h"
#include "exec/handler.h"
#include "exec/shapes.h"

namespace p5 {

// Defines an op's two entry points from its body: exec_<name> for any form, and
// shaped_<name>, the handler for an instruction of a common form.
#define P5_SHAPED_OP(name, Body, forms)                                     \
  void exec_##name(Context& c) { Body::run<AnyShape>(c); }                  \
  Handler shaped_##name(const Insn& in) { return shaped_handler<Body>(in, forms{}); }

// One body per Op, in the family files (alu.cpp, shift.cpp, ...).
#define P5_OP(name, ...) void exec_##name(Context& c);
#include "decode/op_table.def"
#undef P5_OP
// The ops with shaped bodies: their handler is chosen once per decoded instruction.
#define P5_SHAPED(name) Handler shaped_##name(const Insn& in);
#include "exec/shaped_ops.def"
#undef P5_SHAPED

}  // namespace p5
