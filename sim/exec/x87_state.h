#pragma once
#include <array>
#include <cstdint>
#include <string>

namespace p5 {

// One x87 register's 80 bits as the hardware keeps them and FSTP m80 stores them: the
// 64-bit significand (explicit integer bit 63) first, then sign and 15-bit exponent.
// Trivial, so that scratch values cost nothing; value-initialize ({}) for zero.
struct F80 {
  uint64_t significand;
  uint16_t sign_exponent;
  bool operator==(const F80&) const = default;

  bool negative() const { return (sign_exponent & 0x8000) != 0; }
  uint16_t exponent() const { return sign_exponent & 0x7FFF; }
};

// The masked response to an invalid operation: the "real indefinite" QNaN.
inline constexpr F80 kRealIndefinite{0xC000000000000000ull, 0xFFFF};

namespace x87 {
// Status word bits.
inline constexpr uint16_t IE = 1u << 0, DE = 1u << 1, ZE = 1u << 2, OE = 1u << 3, UE = 1u << 4,
                          PE = 1u << 5, SF = 1u << 6, ES = 1u << 7, C0 = 1u << 8, C1 = 1u << 9,
                          C2 = 1u << 10, C3 = 1u << 14, B = 1u << 15;
inline constexpr uint16_t kExceptions = 0x3F;  // IE..PE, also the control word's masks
inline constexpr uint16_t kConditions = C0 | C1 | C2 | C3;
inline constexpr uint16_t kTopShift = 11, kTopMask = 7u << kTopShift;
// After FNINIT: every exception masked, 64-bit precision, round to nearest.
inline constexpr uint16_t kInitialControl = 0x037F;

// The tag FSTENV stores for a non-empty register, from its contents: Valid for a finite
// normal value, Zero, Special for the rest (denormals, unnormals, infinities, NaNs).
enum class Tag : uint8_t { Valid = 0, Zero = 1, Special = 2, Empty = 3 };
inline Tag tag_of(const F80& v) {
  if (v.exponent() == 0x7FFF) return Tag::Special;
  if (v.exponent() == 0) return v.significand == 0 ? Tag::Zero : Tag::Special;
  return (v.significand >> 63) != 0 ? Tag::Valid : Tag::Special;  // no integer bit: unnormal
}
// The exponent bias of the 80-bit format.
inline constexpr int kExponentBias = 16383;
// "zero divide (ZE)", "invalid operation (IE, stack fault)", ...: status flags IE-PE and SF.
std::string exception_names(uint16_t flags);
}  // namespace x87

// The x87 state a program can see: eight physical registers, TOP (in the status word),
// which registers are empty, the control and status words, and the pointers FSTENV
// stores. Starts as after FNINIT.
struct X87State {
  std::array<F80, 8> regs{};  // physical registers 0-7; ST(i) is regs[(top + i) & 7]
  uint16_t control = x87::kInitialControl;
  uint16_t status = 0;        // TOP in bits 11-13
  uint8_t empty = 0xFF;       // bit p: physical register p is empty
  uint32_t last_ip = 0;       // FIP: the last non-control instruction
  uint32_t last_operand = 0;  // FDP: its memory operand, when it had one
  uint16_t last_opcode = 0;   // FOP: its 11 opcode bits

  unsigned top() const { return (status & x87::kTopMask) >> x87::kTopShift; }
  void set_top(unsigned t) {
    status = static_cast<uint16_t>((status & ~x87::kTopMask) | ((t & 7) << x87::kTopShift));
  }
  unsigned physical(unsigned i) const { return (top() + i) & 7; }
  bool is_empty(unsigned i) const { return (empty >> physical(i) & 1) != 0; }
  const F80& st(unsigned i) const { return regs[physical(i)]; }
  // The full tag word, two bits per physical register, as FSTENV and FSAVE store it.
  uint16_t tag_word() const;
  void initialize();  // FNINIT: the registers' contents stay
};

}  // namespace p5
