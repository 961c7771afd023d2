// The x87 instructions. p5sim keeps the register stack, TOP, the empty registers, stack
// faults, the control instructions and the pointers, and converts FLD m32/m64 (exact);
// FADD, FSUB and FMUL and FST m32/m64 of ordinary operands are computed in software
// (x87_soft.h); every other arithmetic result, conversion, comparison and exception flag
// comes from the host's x87 (x87_host.h).
#include <algorithm>
#include <cstring>

#include "exec/context.h"
#include "exec/x87.h"
#include "exec/x87_host.h"
#include "exec/x87_soft.h"

namespace p5 {

namespace x87 {

std::string exception_names(uint16_t flags) {
  static constexpr const char* kNames[] = {"invalid operation (IE", "denormal operand (DE",
                                           "zero divide (ZE",       "overflow (OE",
                                           "underflow (UE",         "precision (PE"};
  std::string out;
  for (unsigned b = 0; b < 6; ++b) {
    if (!(flags >> b & 1)) continue;
    if (!out.empty()) out += ", ";
    out += kNames[b];
    out += b == 0 && (flags & SF) ? ", stack fault)" : ")";
  }
  return out;
}

}  // namespace x87

uint16_t X87State::tag_word() const {
  uint16_t w = 0;
  for (unsigned p = 0; p < 8; ++p) {
    const x87::Tag t = (empty >> p & 1) ? x87::Tag::Empty : x87::tag_of(regs[p]);
    w = static_cast<uint16_t>(w | static_cast<unsigned>(t) << (2 * p));
  }
  return w;
}

void X87State::initialize() {
  control = x87::kInitialControl;
  status = 0;
  empty = 0xFF;
  last_ip = last_operand = 0;
  last_opcode = 0;
}

namespace {

using namespace x87;

// The control word as FLDCW keeps it: bits 6 reads as 1; 7, 13-15 as 0.
uint16_t canonical_control(uint16_t v) { return static_cast<uint16_t>((v & 0x1F3F) | 0x40); }

uint8_t opcode_of(const Insn& in) { return in.bytes[in.prefix_count]; }
uint8_t modrm_of(const Insn& in) { return in.bytes[in.prefix_count + 1]; }
const Operand* memory_operand(const Insn& in) {
  return in.operand_count == 1 && in.operands[0].kind == OperandKind::Mem ? &in.operands[0]
                                                                          : nullptr;
}

// Stops the run on an exception the control word does not mask: the hardware would
// raise #MF (or IRQ13), which p5sim does not model. The step's fault_addr carries the
// exception flags (SF beside an unmasked IE).
bool stops_on(Context& c, uint16_t flags) {
  const uint16_t unmasked = flags & ~c.cpu.fpu.control & kExceptions;
  if (unmasked == 0) return false;
  c.stop = StopReason::FpuException;
  c.fault_addr = unmasked | (unmasked & IE ? flags & SF : 0);
  return true;
}
// A waiting instruction first takes any pending unmasked exception (one that FLDCW
// unmasked, or FLDENV or FRSTOR loaded).
bool takes_pending(Context& c) { return stops_on(c, c.cpu.fpu.status); }

// Bytes of memory, in accesses of at most 8 bytes as the timing model sees them.
bool read_bytes(Context& c, Addr a, unsigned n, uint8_t* out) {
  if (n <= 8) [[likely]] {  // m16, m32, m64: one access
    const uint64_t v = c.load(a, n);
    std::memcpy(out, &v, 8);
    return c.ok();
  }
  for (unsigned off = 0; off < n;) {
    const unsigned k = n - off >= 8 ? 8 : n - off >= 4 ? 4 : 2;
    const uint64_t v = c.load(a + off, k);
    if (!c.ok()) return false;
    std::memcpy(out + off, &v, k);
    off += k;
  }
  return true;
}
bool write_bytes(Context& c, Addr a, unsigned n, const uint8_t* in) {
  if (n <= 8) [[likely]] {
    uint64_t v = 0;
    std::memcpy(&v, in, n);
    c.store(a, n, v);
    return c.ok();
  }
  for (unsigned off = 0; off < n;) {
    const unsigned k = n - off >= 8 ? 8 : n - off >= 4 ? 4 : 2;
    uint64_t v = 0;
    std::memcpy(&v, in + off, k);
    c.store(a + off, k, v);
    if (!c.ok()) return false;
    off += k;
  }
  return true;
}
F80 f80_at(const uint8_t* p) {
  F80 v;
  std::memcpy(&v.significand, p, 8);
  std::memcpy(&v.sign_exponent, p + 8, 2);
  return v;
}
void put_f80(uint8_t* p, const F80& v) {
  std::memcpy(p, &v.significand, 8);
  std::memcpy(p + 8, &v.sign_exponent, 2);
}

// FIP, FOP and FDP: kept for every non-control instruction.
// `address`: the memory operand's, when the instruction has one.
void note_pointers(Context& c, Addr address) {
  X87State& f = c.cpu.fpu;
  f.last_ip = c.in.addr;
  f.last_opcode = static_cast<uint16_t>((opcode_of(c.in) & 7) << 8 | modrm_of(c.in));
  if (memory_operand(c.in)) f.last_operand = address;
}
void note_pointers(Context& c) {
  const Operand* m = memory_operand(c.in);
  note_pointers(c, m ? c.effective_address(m->mem) : 0);
}
void set_conditions(X87State& f, uint16_t mask, uint16_t values) {
  f.status = static_cast<uint16_t>((f.status & ~mask) | (values & mask));
}
void set_empty(X87State& f, unsigned st, bool empty) {
  const unsigned bit = 1u << f.physical(st);
  f.empty = static_cast<uint8_t>(empty ? f.empty | bit : f.empty & ~bit);
}
// A push would land on a register that is not empty: a stack overflow.
bool push_overflows(const X87State& f) { return (f.empty >> ((f.top() - 1) & 7) & 1) == 0; }
void push(X87State& f, const F80& v) {
  f.set_top(f.top() - 1);
  f.regs[f.physical(0)] = v;
  set_empty(f, 0, false);
}
void pop(X87State& f) {
  set_empty(f, 0, true);
  f.set_top(f.top() + 1);
}

// The comparisons: they write no register, only C0-C3 (and pop).
bool is_compare(Op op) {
  switch (op) {
    case Op::Fcom:
    case Op::Fcomp:
    case Op::Fcompp:
    case Op::Fucom:
    case Op::Fucomp:
    case Op::Fucompp:
    case Op::Ficom:
    case Op::Ficomp:
    case Op::Ftst:
    case Op::Fxam: return true;
    default: return false;
  }
}

// The condition codes an instruction defines; the others it leaves as they were.
uint16_t conditions_defined(Op op) {
  if (is_compare(op)) return kConditions;
  switch (op) {
    case Op::Fprem:
    case Op::Fprem1: return kConditions;
    case Op::Fsin:
    case Op::Fcos:
    case Op::Fsincos:
    case Op::Fptan: return C1 | C2;
    default: return C1;
  }
}

// Whether the instruction's ST(i) comes from the ModRM byte (FADD ST(0), ST(i)) or is
// fixed (FYL2X, FCOMPP: ST(1)).
bool indexed_register_form(const Insn& in) {
  const uint8_t opcode = opcode_of(in);
  return opcode != 0xD9 && opcode != 0xDA && !(opcode == 0xDE && modrm_of(in) == 0xD9);
}

// Where a result goes, of the places below: none for a store to memory (-2); ST(i) for
// the register forms of DC and DE (FADD ST(i), ST(0); FADDP) and for FYL2X, FPATAN and
// FYL2XP1 (ST(1), then a pop); else ST(0). A push also writes the new ST(0).
int destination_place(const Insn& in, unsigned second) {
  const uint8_t opcode = opcode_of(in);
  const Operand* m = memory_operand(in);
  if (m && writes(m->access)) return -2;
  if ((opcode == 0xDC || opcode == 0xDE) && !m) return second == 0 ? 0 : 1;
  return in.op == Op::Fyl2x || in.op == Op::Fpatan || in.op == Op::Fyl2xp1 ? 1 : 0;
}

// Every x87 instruction the host computes: operands from the stack (and memory) onto the
// host's stack, the native form, then its results back where the program's instruction
// puts them. A stack fault's masked response is the hardware's: IE and SF, the real
// indefinite in each register written (values stored to memory are the native form's
// of an indefinite operand), C1 = 1 for an overflow, 0 for an underflow.
// `memory`: the memory operand's bytes when a caller has read them already.
void exec_native(Context& c, const uint8_t* memory) {
  if (takes_pending(c)) return;
  X87State& f = c.cpu.fpu;
  const Insn& in = c.in;
  const uint8_t opcode = opcode_of(in), modrm = modrm_of(in);
  const Operand* m = memory_operand(in);
  const Addr address = m ? c.effective_address(m->mem) : 0;
  unsigned second = 1;  // ST(i) of the second register loaded
  uint8_t native_modrm = modrm;
  if (m) {
    native_modrm = static_cast<uint8_t>((modrm & 0x38) | 7);
  } else if (indexed_register_form(in)) {
    second = in.fpu_index;
    native_modrm = static_cast<uint8_t>((modrm & 0xF8) | (second == 0 ? 0 : 1));
  }
  // The register P forms (FADDP ST(i), ST(0)) run as their DC form and pop here: the
  // register popped keeps what the result left in it, as FSAVE shows.
  const bool pop_after = opcode == 0xDE && !m && modrm != 0xD9;
  const uint8_t native_opcode = pop_after ? 0xDC : opcode;
  const x87host::Shape s = x87host::shape(native_opcode, native_modrm);
  int change = s.stores - s.loads;  // pushes less pops, on the host's stack

  // Physical registers of the places before the instruction: 0 is ST(0), 1 is ST(second),
  // -1 the register pushed.
  const unsigned top = f.top();
  const unsigned physical[3] = {(top - 1) & 7, top, (top + second) & 7};
  auto physical_of = [&](int place) { return physical[place + 1]; };
  auto empty_at = [&](int place) { return (f.empty >> physical_of(place) & 1) != 0; };

  x87host::Call call;
  call.control = f.control;
  const bool underflow = (s.loads >= 1 && empty_at(0)) || (s.loads >= 2 && empty_at(1));
  const bool overflow = change > 0 && !underflow && !empty_at(-1);
  // An empty operand loads as the real indefinite; after an overflow the operation does
  // not happen, and its conditions are those of a NaN's.
  for (int k = 0; k < s.loads; ++k)
    call.in[k] = empty_at(k) || overflow ? kRealIndefinite : f.regs[physical_of(k)];
  if (m && reads(m->access)) {
    if (memory)
      std::memcpy(call.memory, memory, m->size);
    else if (!read_bytes(c, address, m->size, call.memory))
      return;
  }

  x87host::run(native_opcode, native_modrm, call, f.status & kExceptions);
  uint16_t raised = call.raised;
  uint16_t conditions = call.status;
  uint16_t defined = conditions_defined(in.op);
  const bool no_push =
      (in.op == Op::Fptan || in.op == Op::Fsincos) && (call.status & C2) && !underflow && !overflow;
  if (no_push) change = 0;  // operand out of range: ST(0) stays
  if (underflow || overflow) {
    raised = IE | SF;  // the operation itself does not happen: no other exception
    // The native form ran on indefinite operands: its conditions (unordered for a
    // comparison), with C1 telling the fault.
    conditions = static_cast<uint16_t>((conditions & ~C1) | (overflow ? C1 : 0));
    defined |= C1;
    for (F80& out : call.out) out = kRealIndefinite;
  }
  // An FPREM without a remainder (invalid, or of a NaN) clears C1 and C2 and leaves C0
  // and C3, as the hardware does.
  const bool nan_result = call.out[0].exponent() == 0x7FFF && call.out[0].significand << 1 != 0;
  if ((in.op == Op::Fprem || in.op == Op::Fprem1) && nan_result) defined = C1 | C2;
  if (stops_on(c, raised)) return;
  if (m && writes(m->access) && !write_bytes(c, address, m->size, call.memory)) return;

  // The host's stack also gives back the operands it did not change: written back alike,
  // except after a stack fault, which writes only the destination.
  const int stores = is_compare(in.op) ? 0 : s.loads + change;
  const int destination = destination_place(in, second);
  uint8_t empty = f.empty;
  for (int j = 0; j < stores; ++j) {
    const int place = j - change;
    if ((underflow || overflow) && place >= 0 && place != destination) continue;
    const unsigned p = physical_of(place);
    f.regs[p] = call.out[j];
    empty = static_cast<uint8_t>(empty & ~(1u << p));
  }
  if (pop_after) change = -1;
  for (int place = 0; place < -change; ++place)
    empty |= static_cast<uint8_t>(1u << physical_of(place));
  f.empty = empty;
  f.set_top(static_cast<unsigned>(static_cast<int>(top) - change));
  f.status |= raised;
  set_conditions(f, defined, conditions);
  note_pointers(c, address);
}
void exec_native(Context& c) { exec_native(c, nullptr); }

// The result of a computation without the host (x87_soft.h): C1 from its rounding.
void set_rounding(X87State& f, uint16_t raised, bool rounded_up) {
  f.status |= raised;
  set_conditions(f, C1, rounded_up ? C1 : 0);
}

// FADD, FSUB, FSUBR and FMUL, m32, m64 and register forms, P forms too: computed without
// the host when x87_soft can; else, and on a stack fault, by exec_native. One body for
// each operation and form, chosen when the instruction is decoded (arithmetic_handler).
enum class Arithmetic : uint8_t { Add, Multiply, Subtract, ReverseSubtract };
enum class ArithmeticForm : uint8_t {
  M32,      // ST(0) op m32
  M64,      // ST(0) op m64
  ToSt0,    // ST(0) op ST(i) into ST(0) (D8)
  ToSti,    // ST(i) op ST(0) into ST(i) (DC)
  ToStiPop  // the same, then a pop (DE)
};
template <Arithmetic Kind>
std::optional<x87soft::Result> compute(const F80& destination, const F80& source,
                                       uint16_t control) {
  if constexpr (Kind == Arithmetic::Add) return x87soft::add(destination, source, control);
  if constexpr (Kind == Arithmetic::Multiply)
    return x87soft::multiply(destination, source, control);
  if constexpr (Kind == Arithmetic::Subtract)
    return x87soft::subtract(destination, source, control);
  if constexpr (Kind == Arithmetic::ReverseSubtract)
    return x87soft::subtract(source, destination, control);
}

template <Arithmetic Kind, ArithmeticForm Form>
void exec_arithmetic(Context& c) {
  constexpr bool kMemory = Form == ArithmeticForm::M32 || Form == ArithmeticForm::M64;
  constexpr bool kToSti = Form == ArithmeticForm::ToSti || Form == ArithmeticForm::ToStiPop;
  if (takes_pending(c)) return;
  X87State& f = c.cpu.fpu;
  const unsigned destination = kToSti ? c.in.fpu_index : 0, source = kToSti ? 0 : c.in.fpu_index;
  if (f.is_empty(destination) || (!kMemory && f.is_empty(source))) return exec_native(c);
  Addr address = 0;
  uint64_t bits = 0;
  F80 operand;
  if constexpr (kMemory) {
    constexpr unsigned kBytes = Form == ArithmeticForm::M32 ? 4 : 8;
    address = c.effective_address(c.in.operands[0].mem);
    bits = c.load(address, kBytes);
    if (!c.ok()) return;
    uint16_t loading = 0;
    operand = x87soft::extended<kBytes>(bits, loading);
    if (loading != 0) return exec_native(c, reinterpret_cast<const uint8_t*>(&bits));
  } else {
    operand = f.st(source);
  }
  const std::optional<x87soft::Result> r = compute<Kind>(f.st(destination), operand, f.control);
  if (!r) return exec_native(c, kMemory ? reinterpret_cast<const uint8_t*>(&bits) : nullptr);
  if (stops_on(c, r->raised)) return;
  f.regs[f.physical(destination)] = r->value;
  if constexpr (Form == ArithmeticForm::ToStiPop) {
    pop(f);
  }
  set_rounding(f, r->raised, r->rounded_up);
  note_pointers(c, address);
}

template <Arithmetic Kind>
Handler arithmetic_handler(ArithmeticForm form) {
  switch (form) {
    case ArithmeticForm::M32: return exec_arithmetic<Kind, ArithmeticForm::M32>;
    case ArithmeticForm::M64: return exec_arithmetic<Kind, ArithmeticForm::M64>;
    case ArithmeticForm::ToSt0: return exec_arithmetic<Kind, ArithmeticForm::ToSt0>;
    case ArithmeticForm::ToSti: return exec_arithmetic<Kind, ArithmeticForm::ToSti>;
    case ArithmeticForm::ToStiPop: return exec_arithmetic<Kind, ArithmeticForm::ToStiPop>;
  }
  return exec_native;
}
// The operation from the ModRM reg field (0 add, 1 multiply, 4 subtract, 5 reverse
// subtract; the forms that write ST(i) have 4 and 5 the other way round), the form from
// the opcode and the operand.
Handler arithmetic_handler(const Insn& in) {
  const Operand* m = memory_operand(in);
  const uint8_t opcode = opcode_of(in);
  const ArithmeticForm form = m ? (m->size == 4 ? ArithmeticForm::M32 : ArithmeticForm::M64)
                              : opcode == 0xD8 ? ArithmeticForm::ToSt0
                              : opcode == 0xDC ? ArithmeticForm::ToSti
                                               : ArithmeticForm::ToStiPop;
  const bool to_sti = form == ArithmeticForm::ToSti || form == ArithmeticForm::ToStiPop;
  switch ((modrm_of(in) >> 3) & 7) {
    case 0: return arithmetic_handler<Arithmetic::Add>(form);
    case 1: return arithmetic_handler<Arithmetic::Multiply>(form);
    case 4:
      return to_sti ? arithmetic_handler<Arithmetic::ReverseSubtract>(form)
                    : arithmetic_handler<Arithmetic::Subtract>(form);
    default:
      return to_sti ? arithmetic_handler<Arithmetic::Subtract>(form)
                    : arithmetic_handler<Arithmetic::ReverseSubtract>(form);
  }
}

// FST and FSTP m32 and m64: computed without the host when x87_soft can.
template <unsigned Bytes, bool Pop>
void exec_fst_memory(Context& c) {
  if (takes_pending(c)) return;
  X87State& f = c.cpu.fpu;
  if (f.is_empty(0)) return exec_native(c);
  const std::optional<x87soft::Stored> s = x87soft::store(f.st(0), Bytes, f.control);
  if (!s) return exec_native(c);
  if (stops_on(c, s->raised)) return;
  const Addr address = c.effective_address(c.in.operands[0].mem);
  c.store(address, Bytes, s->bits);
  if (!c.ok()) return;
  if constexpr (Pop) {
    pop(f);
  }
  set_rounding(f, s->raised, s->rounded_up);
  note_pointers(c, address);
}
Handler fst_memory_handler(const Insn& in) {
  const bool pop = in.op == Op::Fstp;
  switch (memory_operand(in)->size) {
    case 4: return pop ? exec_fst_memory<4, true> : exec_fst_memory<4, false>;
    case 8: return pop ? exec_fst_memory<8, true> : exec_fst_memory<8, false>;
    default: return exec_native;  // m80
  }
}

// FXAM of an empty register is told by the tag alone: C3 and C0 set, C1 the sign bit of
// what the register still holds.
void exec_fxam(Context& c) {
  X87State& f = c.cpu.fpu;
  if (!f.is_empty(0)) return exec_native(c);
  if (takes_pending(c)) return;
  set_conditions(f, kConditions, C3 | C0 | (f.st(0).negative() ? C1 : 0));
  note_pointers(c);
}

// A masked stack fault of a register move: IE and SF; C1 says overflow (1) or underflow.
bool stack_fault(Context& c, bool overflow) {
  if (stops_on(c, IE | SF)) return false;
  X87State& f = c.cpu.fpu;
  f.status |= IE | SF;
  set_conditions(f, C1, overflow ? C1 : 0);
  return true;
}

void exec_fld_register(Context& c) {
  if (takes_pending(c)) return;
  X87State& f = c.cpu.fpu;
  const unsigned i = c.in.fpu_index;
  const bool underflow = f.is_empty(i);
  const bool overflow = push_overflows(f);
  const F80 v = underflow ? kRealIndefinite : f.st(i);
  if ((underflow || overflow) && !stack_fault(c, overflow && !underflow)) return;
  if (!underflow && !overflow) set_conditions(f, C1, 0);
  push(f, overflow ? kRealIndefinite : v);
  note_pointers(c);
}

// FLD m32 and m64 without the host: the push of the value x87soft::extended gives; a push
// onto a full register (stack overflow) goes to the host's.
template <unsigned Bytes>
void exec_fld_memory(Context& c) {
  X87State& f = c.cpu.fpu;
  if (push_overflows(f)) return exec_native(c);
  if (takes_pending(c)) return;
  const Addr address = c.effective_address(c.in.operands[0].mem);
  const uint64_t bits = c.load(address, Bytes);
  if (!c.ok()) return;
  uint16_t raised = 0;
  const F80 v = x87soft::extended<Bytes>(bits, raised);
  if (stops_on(c, raised)) return;
  f.status |= raised;
  set_conditions(f, C1, 0);
  push(f, v);
  note_pointers(c, address);
}
Handler fld_memory_handler(const Insn& in) {
  switch (memory_operand(in)->size) {
    case 4: return exec_fld_memory<4>;
    case 8: return exec_fld_memory<8>;
    default: return exec_native;  // m80
  }
}

void exec_fst_register(Context& c) {
  if (takes_pending(c)) return;
  X87State& f = c.cpu.fpu;
  const bool underflow = f.is_empty(0);
  if (underflow && !stack_fault(c, false)) return;
  if (!underflow) set_conditions(f, C1, 0);
  const unsigned i = c.in.fpu_index;
  f.regs[f.physical(i)] = underflow ? kRealIndefinite : f.st(0);
  set_empty(f, i, false);
  if (c.in.op == Op::Fstp) {
    pop(f);
  }
  note_pointers(c);
}

void exec_fxch(Context& c) {
  if (takes_pending(c)) return;
  X87State& f = c.cpu.fpu;
  const unsigned i = c.in.fpu_index;
  const bool underflow = f.is_empty(0) || f.is_empty(i);
  if (underflow && !stack_fault(c, false)) return;
  if (!underflow) set_conditions(f, C1, 0);
  const F80 a = f.is_empty(0) ? kRealIndefinite : f.st(0);
  const F80 b = f.is_empty(i) ? kRealIndefinite : f.st(i);
  f.regs[f.physical(0)] = b;
  f.regs[f.physical(i)] = a;
  set_empty(f, 0, false);
  set_empty(f, i, false);
  note_pointers(c);
}

void exec_ffree(Context& c) {
  if (takes_pending(c)) return;
  set_empty(c.cpu.fpu, c.in.fpu_index, true);
  set_conditions(c.cpu.fpu, C1, 0);  // as the hardware leaves it
  note_pointers(c);
}

void exec_stack_step(Context& c) {  // FINCSTP, FDECSTP
  if (takes_pending(c)) return;
  X87State& f = c.cpu.fpu;
  f.set_top(c.in.op == Op::Fincstp ? f.top() + 1 : f.top() - 1);
  set_conditions(f, C1, 0);
  note_pointers(c);
}

void exec_fnop(Context& c) {
  if (takes_pending(c)) return;
  note_pointers(c);
}

void exec_fwait(Context& c) { takes_pending(c); }
void exec_fninit(Context& c) {
  c.cpu.fpu.initialize();
  c.fx.fpu_control = c.cpu.fpu.control;
}
void exec_fnclex(Context& c) {
  X87State& f = c.cpu.fpu;
  f.status = static_cast<uint16_t>(f.status & ~(kExceptions | SF | ES | B));
}

void exec_fldcw(Context& c) {
  if (takes_pending(c)) return;
  const uint16_t v = static_cast<uint16_t>(c.load(c.effective_address(c.in.operands[0].mem), 2));
  if (c.ok()) c.cpu.fpu.control = canonical_control(v);
  c.fx.fpu_control = c.cpu.fpu.control;
}
void exec_fnstcw(Context& c) {
  c.store(c.effective_address(c.in.operands[0].mem), 2, c.cpu.fpu.control);
}
void exec_fnstsw(Context& c) {
  const Operand& o = c.in.operands[0];
  if (o.kind == OperandKind::Reg)
    c.set_reg(o.reg, c.cpu.fpu.status);
  else
    c.store(c.effective_address(o.mem), 2, c.cpu.fpu.status);
}

// The 32-bit protected-mode environment: control, status and tag words (upper halves
// reserved, stored as ones), FIP, the code selector (p5sim has none: 0) with FOP, FDP and
// the data selector (0).
constexpr unsigned kEnvBytes = 28, kSaveBytes = 108;
void put_environment(const X87State& f, uint8_t* out) {
  const uint32_t words[7] = {0xFFFF0000u | f.control,
                             0xFFFF0000u | f.status,
                             0xFFFF0000u | f.tag_word(),
                             f.last_ip,
                             static_cast<uint32_t>(f.last_opcode & 0x7FF) << 16,
                             f.last_operand,
                             0xFFFF0000u};
  std::memcpy(out, words, sizeof words);
}
void take_environment(X87State& f, const uint8_t* in) {
  uint32_t words[7];
  std::memcpy(words, in, sizeof words);
  f.control = canonical_control(static_cast<uint16_t>(words[0]));
  f.status = static_cast<uint16_t>(words[1]);
  f.empty = 0;
  for (unsigned p = 0; p < 8; ++p)
    if ((words[2] >> (2 * p) & 3) == 3) f.empty = static_cast<uint8_t>(f.empty | 1u << p);
  f.last_ip = words[3];
  f.last_opcode = static_cast<uint16_t>(words[4] >> 16 & 0x7FF);
  f.last_operand = words[5];
}

void exec_fnstenv(Context& c) {
  uint8_t env[kEnvBytes];
  put_environment(c.cpu.fpu, env);
  if (write_bytes(c, c.effective_address(c.in.operands[0].mem), kEnvBytes, env))
    c.cpu.fpu.control |= kExceptions;  // FSTENV then masks every exception
}
void exec_fldenv(Context& c) {
  if (takes_pending(c)) return;
  uint8_t env[kEnvBytes];
  if (read_bytes(c, c.effective_address(c.in.operands[0].mem), kEnvBytes, env))
    take_environment(c.cpu.fpu, env);
  c.fx.fpu_control = c.cpu.fpu.control;
}
void exec_fnsave(Context& c) {
  X87State& f = c.cpu.fpu;
  uint8_t image[kSaveBytes];
  put_environment(f, image);
  for (unsigned i = 0; i < 8; ++i) put_f80(image + kEnvBytes + 10 * i, f.st(i));
  if (write_bytes(c, c.effective_address(c.in.operands[0].mem), kSaveBytes, image)) f.initialize();
  c.fx.fpu_control = f.control;
}
void exec_frstor(Context& c) {
  if (takes_pending(c)) return;
  uint8_t image[kSaveBytes];
  if (!read_bytes(c, c.effective_address(c.in.operands[0].mem), kSaveBytes, image)) return;
  X87State& f = c.cpu.fpu;
  take_environment(f, image);
  for (unsigned i = 0; i < 8; ++i) f.regs[f.physical(i)] = f80_at(image + kEnvBytes + 10 * i);
  c.fx.fpu_control = f.control;
}

}  // namespace

Handler x87_handler(const Insn& in) {
  switch (in.op) {
    case Op::Fld: return memory_operand(in) ? fld_memory_handler(in) : exec_fld_register;
    case Op::Fst:
    case Op::Fstp: return memory_operand(in) ? fst_memory_handler(in) : exec_fst_register;
    case Op::Fadd:
    case Op::Faddp:
    case Op::Fsub:
    case Op::Fsubp:
    case Op::Fsubr:
    case Op::Fsubrp:
    case Op::Fmul:
    case Op::Fmulp: return arithmetic_handler(in);
    case Op::Fxch: return exec_fxch;
    case Op::Fxam: return exec_fxam;
    case Op::Ffree: return exec_ffree;
    case Op::Fincstp:
    case Op::Fdecstp: return exec_stack_step;
    case Op::Fnop: return exec_fnop;
    case Op::Fwait: return exec_fwait;
    case Op::Fninit: return exec_fninit;
    case Op::Fnclex: return exec_fnclex;
    case Op::Fldcw: return exec_fldcw;
    case Op::Fnstcw: return exec_fnstcw;
    case Op::Fnstsw: return exec_fnstsw;
    case Op::Fnstenv: return exec_fnstenv;
    case Op::Fldenv: return exec_fldenv;
    case Op::Fnsave: return exec_fnsave;
    case Op::Frstor: return exec_frstor;
    default: return exec_native;
  }
}

}  // namespace p5
