#pragma once
#include <type_traits>

#include "decode/insn.h"
#include "exec/context.h"
#include "exec/handler.h"
#include "exec/operand_access.h"

namespace p5 {

// What a body was compiled for: Shape<form, size> fixes the operand form and size, so that
// its with_operand_* calls are resolved at compile time and a step runs no dispatch;
// AnyShape reads them from the instruction. The decoder fixed both (Insn::form, op_size).
struct AnyShape {};
template <Form F, unsigned Size>
struct Shape {
  static constexpr Form form = F;
  static constexpr unsigned size = Size;
};

// Calls body with the accessors of form F: (dst, src) for two operands, (target) for one;
// the register and memory accessors know their size when Size does (0: not known).
template <Form F>
inline constexpr bool kListedForm = F == Form::RR || F == Form::RM || F == Form::RI ||
                                    F == Form::MR || F == Form::MI || F == Form::R || F == Form::M;
template <Form F, unsigned Size, typename Body>
void with_kinds(Body&& body) {
  using Reg = RegOperand<Size>;
  using Mem = MemOperand<Size>;
  if constexpr (F == Form::RR) return body(Reg{}, Reg{});
  else if constexpr (F == Form::RM) return body(Reg{}, Mem{});
  else if constexpr (F == Form::RI) return body(Reg{}, ImmOperand{});
  else if constexpr (F == Form::MR) return body(Mem{}, Reg{});
  else if constexpr (F == Form::MI) return body(Mem{}, ImmOperand{});
  else if constexpr (F == Form::R) return body(Reg{});
  else if constexpr (F == Form::M) return body(Mem{});
  else static_assert(kListedForm<F>, "a form with_operand_kind(s) lists");
}

// The same with the form of the shape, or, for AnyShape, of the instruction.
template <typename S, typename Body>
void with_operand_kinds(Context& c, Body&& body) {
  if constexpr (!std::is_same_v<S, AnyShape>) {
    return with_kinds<S::form, S::size>(body);
  } else {
    switch (c.in.form) {
      case Form::RR: return with_kinds<Form::RR, 0>(body);
      case Form::RM: return with_kinds<Form::RM, 0>(body);
      case Form::RI: return with_kinds<Form::RI, 0>(body);
      case Form::MR: return with_kinds<Form::MR, 0>(body);
      case Form::MI: return with_kinds<Form::MI, 0>(body);
      default: return body(AnyOperand{}, AnyOperand{});
    }
  }
}
// The same for a one-operand form.
template <typename S, typename Body>
void with_operand_kind(Context& c, Body&& body) {
  if constexpr (!std::is_same_v<S, AnyShape>) {
    return with_kinds<S::form, S::size>(body);
  } else {
    switch (c.in.form) {
      case Form::R: return with_kinds<Form::R, 0>(body);
      case Form::M: return with_kinds<Form::M, 0>(body);
      default: return body(AnyOperand{});
    }
  }
}

// Calls body with the operand-size attribute as a constant, so that the masks and sign
// bits of the flag computation fold away. ALU operands are 1, 2 or 4 bytes.
template <typename S, typename Body>
void with_operand_size(const Context& c, Body&& body) {
  if constexpr (!std::is_same_v<S, AnyShape>) {
    return body(std::integral_constant<unsigned, S::size>{});
  } else {
    switch (c.in.op_size) {
      case 1: return body(std::integral_constant<unsigned, 1>{});
      case 2: return body(std::integral_constant<unsigned, 2>{});
      default: return body(std::integral_constant<unsigned, 4>{});
    }
  }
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
// the list or an operand is of another size (the op's exec_ function, which dispatches at
// run time, serves it then).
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
