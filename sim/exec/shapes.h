#pragma once
#include "decode/insn.h"
#include "exec/handler.h"
#include "exec/operand_access.h"

namespace p5 {

// What a body was compiled for: Shape<form, size> fixes the operand form and size, so that
// its operand accessors and flag masks are resolved at compile time and a step runs no
// dispatch. The decoder fixed both (Insn::form, op_size).
template <Form F, unsigned Size>
struct Shape {
  static constexpr Form form = F;
  static constexpr unsigned size = Size;
};

// Calls body with the accessors of the shape's form: (dst, src) for two operands, (target)
// for one; the register and memory accessors know the shape's size.
template <Form F>
inline constexpr bool kListedForm = F == Form::RR || F == Form::RM || F == Form::RI ||
                                    F == Form::MR || F == Form::MI || F == Form::R || F == Form::M;
template <typename S, typename Body>
void with_operand_kinds(Body&& body) {
  using Reg = RegOperand<S::size>;
  using Mem = MemOperand<S::size>;
  constexpr Form F = S::form;
  if constexpr (F == Form::RR)
    return body(Reg{}, Reg{});
  else if constexpr (F == Form::RM)
    return body(Reg{}, Mem{});
  else if constexpr (F == Form::RI)
    return body(Reg{}, ImmOperand{});
  else if constexpr (F == Form::MR)
    return body(Mem{}, Reg{});
  else if constexpr (F == Form::MI)
    return body(Mem{}, ImmOperand{});
  else if constexpr (F == Form::R)
    return body(Reg{});
  else if constexpr (F == Form::M)
    return body(Mem{});
  else
    static_assert(kListedForm<F>, "a form with_operand_kinds lists");
}

// The forms a shaped body has an instantiation for, each in the three sizes.
template <Form... F>
struct Forms {};
using BinaryForms = Forms<Form::RR, Form::RM, Form::RI, Form::MR, Form::MI>;
using UnaryForms = Forms<Form::R, Form::M>;

template <typename Body, Form F>
Handler sized_handler(unsigned size) {
  switch (size) {
    case 1: return &Body::template run<Shape<F, 1>>;
    case 2: return &Body::template run<Shape<F, 2>>;
    default: return &Body::template run<Shape<F, 4>>;
  }
}
// Body::run's instantiation for in's form and size, or null when the form is not one of
// the list or an operand is of another size: then p5sim cannot run the instruction. The
// decoder gives every instruction of a shaped op a listed form and operands of its size.
template <typename Body, Form... F>
Handler shaped_handler(const Insn& in, Forms<F...>) {
  for (int i = 0; i < in.operand_count; ++i) {
    const Operand& o = in.operand(i);
    if (o.kind != OperandKind::Imm && o.size != in.op_size) return nullptr;
  }
  Handler h = nullptr;
  ((in.form == F ? (void)(h = sized_handler<Body, F>(in.op_size)) : void()), ...);
  return h;
}

}  // namespace p5
