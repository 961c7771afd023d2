// PUSH/POP in all forms, PUSHAD/POPAD, PUSHFD/POPFD, LEAVE. The operand-size attribute
// (66h) selects 2- or 4-byte stack slots.
#include "exec/context.h"
#include "exec/handlers.h"
#include "exec/operand_access.h"

namespace p5 {

void exec_Push(Context& c) { c.push(c.read(0), c.in.op_size); }

// POP into memory addresses with the incremented ESP, as the processor does.
void exec_Pop(Context& c) { c.write(0, c.pop(c.in.op_size)); }

void exec_Pushad(Context& c) {
  const unsigned size = c.in.op_size;
  const Lane lane = lane_for_size(size);
  const uint32_t original_sp = c.cpu.get({static_cast<uint8_t>(Gpr::Esp), lane});
  for (uint8_t g = 0; g < kGprCount; ++g)
    c.push(g == static_cast<uint8_t>(Gpr::Esp) ? original_sp : c.cpu.get({g, lane}), size);
}

void exec_Popad(Context& c) {
  const unsigned size = c.in.op_size;
  const Lane lane = lane_for_size(size);
  for (int g = kGprCount - 1; g >= 0; --g) {
    const uint32_t v = c.pop(size);
    if (g != static_cast<int>(Gpr::Esp)) c.set_reg({static_cast<uint8_t>(g), lane}, v);
  }
}

void exec_Pushfd(Context& c) { c.push(c.cpu.eflags, c.in.op_size); }

void exec_Popfd(Context& c) {
  const uint32_t v = c.pop(c.in.op_size);
  c.set_flags(eflags::kUserWritable, v);
}

// ESP takes all of EBP (the stack is 32-bit); with 66h only BP is popped.
void exec_Leave(Context& c) {
  c.set_gpr(Gpr::Esp, c.cpu.reg(Gpr::Ebp));
  const uint32_t v = c.pop(c.in.op_size);
  c.set_reg({static_cast<uint8_t>(Gpr::Ebp), lane_for_size(c.in.op_size)}, v);
}

}  // namespace p5
