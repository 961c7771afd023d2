#pragma once
#include <span>

#include "decode/insn.h"

// What p5sim derives from the raw bytes instead of trusting Capstone 4.0.2.
namespace p5::fixups {

struct Prefixes {
  uint8_t count = 0;          // every prefix byte, repeats included (Capstone keeps one per group)
  bool operand_size = false;  // 66
  bool address_size = false;  // 67
  Rep rep = Rep::None;        // the last of F2/F3, which is the one the CPU obeys
};

// Scans the legacy prefixes at the start of an instruction's bytes.
Prefixes scan_prefixes(std::span<const uint8_t> bytes);

// Operand size of a string instruction from its opcode and 66h: Capstone 4.0.2 decodes
// 66 F3 AB as "rep stosd" although the CPU stores words.
uint8_t string_operand_size(uint8_t opcode, const Prefixes& p);

// Capstone names only the REP prefix for REPE/REPNE on SCAS/CMPS in some orders; the CPU
// uses F3 as REPE and F2 as REPNE on them, and F2 as plain REP elsewhere.
Rep string_rep(Op op, Rep raw);

// 0F 1F /0 (multi-byte NOP) and 0F 18 (prefetch hints) decode as NOP in Capstone but are
// P6 instructions: a Pentium raises #UD.
bool is_p6_nop(std::span<const uint8_t> opcode_bytes);

// Expands an op_table.def implicit-register token set for an operand size.
RegSet implicit_regs(uint32_t tokens, uint8_t op_size);

// Implicit-register tokens used in op_table.def.
enum ImplicitToken : uint32_t {
  ImpAcc = 1u << 0,      // AL/AX/EAX by operand size
  ImpAccHigh = 1u << 1,  // AH/DX/EDX by operand size (high half of MUL/DIV results)
  ImpAl = 1u << 2,
  ImpAh = 1u << 3,
  ImpAx = 1u << 4,
  ImpDx = 1u << 5,
  ImpEax = 1u << 6,
  ImpEcx = 1u << 7,
  ImpEdx = 1u << 8,
  ImpEbx = 1u << 9,
  ImpEsp = 1u << 10,
  ImpEbp = 1u << 11,
  ImpEsi = 1u << 12,
  ImpEdi = 1u << 13,
  ImpAll = 1u << 14,
};

}  // namespace p5::fixups
