#pragma once
#include <cstddef>
#include <cstdint>
#include <span>

#include "decode/insn.h"

namespace p5 {

// Turns bytes into an Insn. Capstone supplies the explicit operands and the text;
// op_table.def supplies implicit registers and flags; reg_fixups.h corrects what
// Capstone 4.0.2 gets wrong. Thread-compatible: one Decoder per thread.
class Decoder {
 public:
  Decoder();
  ~Decoder();
  Decoder(const Decoder&) = delete;
  Decoder& operator=(const Decoder&) = delete;

  // Decodes the instruction at addr from up to 15 bytes. Never fails: bytes that do not
  // decode give Op::Invalid, instructions p5sim does not run give Op::Unsupported, both
  // with Insn::problem set.
  Insn decode(Addr addr, std::span<const uint8_t> bytes) const;

 private:
  size_t handle_ = 0;  // Capstone's csh, kept opaque so that only decoder.cpp sees capstone.h
  void* scratch_ = nullptr;
};

}  // namespace p5
