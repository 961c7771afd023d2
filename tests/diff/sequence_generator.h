#pragma once
// Random, valid instruction sequences for the differential test against Unicorn.
//
// A run is one NASM source holding every sequence: sequence N starts at `seqN` and ends at
// `seqN_end`, with its subroutines (call targets) placed after the end label. Everything
// comes from one seeded std::mt19937_64, so a seed names a run exactly.
//
// The sequences are valid by construction, so that p5sim and Unicorn can run them without
// faults and from the same state:
// - memory operands point into the data region: each instruction's address registers are
//   loaded with MOV (which leaves the flags alone) right before it, or an index register is
//   bounded with MOVZX from its low byte, or the address is absolute, or ESP-relative;
// - ESP only moves through stack instructions whose net effect the generator tracks, and it
//   stays well inside the mapped stack even when branches skip some of them;
// - branches go forward only, so every sequence reaches its end label; calls return;
// - divisors and dividends are set up before each DIV/IDIV so that the quotient fits;
// - POPF(D) pops only values the generator chose (no TF, IF kept);
// - nothing writes the code.
#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "core/types.h"
#include "exec/cpu_state.h"

namespace p5::test {

// Memory a sequence may touch besides its code. Both ranges sit below the code
// (kLoadAddress), which grows with the number of sequences.
inline constexpr Addr kDiffDataBase = 0x00100000;
inline constexpr uint32_t kDiffDataSize = 0x2000;
inline constexpr Addr kDiffStackBase = 0x00200000;  // the mapped stack pages
inline constexpr uint32_t kDiffStackSize = 0x10000;
// ESP at the start of a sequence, give or take a few bytes.
inline constexpr Addr kDiffStackStart = kDiffStackBase + 0x8000;
// The part of the stack a sequence can reach: randomised before and compared after.
inline constexpr Addr kDiffStackWindow = kDiffStackStart - 0x1000;
inline constexpr uint32_t kDiffStackWindowSize = 0x2000;

struct GeneratedSequence {
  int index = 0;
  std::string start_label;
  std::string end_label;
  CpuState initial;          // eip is left 0: the runner points it at start_label
  uint64_t memory_seed = 0;  // contents of the data region and stack window
  int length = 0;            // generated instructions, not counting their set-up
  int first_line = 0;        // lines of GeneratedRun::source holding the sequence and its
  int last_line = 0;         // subroutines (1-based, inclusive)
};

struct GeneratedRun {
  uint64_t seed = 0;
  std::string source;  // NASM, for p5::assemble (bits 32 and org are supplied there)
  std::vector<GeneratedSequence> sequences;
};

// Deterministic filler for a sequence's memory: the same seed gives the same bytes.
void fill_random_bytes(uint64_t seed, std::span<uint8_t> out);

// Bytes an instruction may reach around a memory operand (BT with a register offset).
struct Margin {
  uint32_t below = 0;
  uint32_t above = 0;
};

class SequenceGenerator {
 public:
  explicit SequenceGenerator(uint64_t seed) : seed_(seed), rng_(seed) {}

  // count sequences of 1 to max_length generated instructions each.
  GeneratedRun generate(int count, int max_length);

 private:
  struct MemOperand;
  struct PendingLabel {
    std::string name;
    int countdown;  // generated instructions still to come before the label
  };

  // Random numbers: own helpers rather than <random> distributions, whose results differ
  // between standard libraries.
  uint64_t next() { return rng_(); }
  uint32_t below(uint32_t n) { return static_cast<uint32_t>(next() % n); }
  int32_t between(int32_t lo, int32_t hi) {
    return lo + static_cast<int32_t>(below(static_cast<uint32_t>(hi - lo + 1)));
  }
  bool chance(unsigned percent) { return below(100) < percent; }
  uint32_t value(unsigned size);             // random, biased towards edge cases
  unsigned operand_size();                   // 1, 2 or 4
  unsigned wide_size();                      // 2 or 4
  uint8_t writable_gpr(uint32_t avoid = 0);  // not ESP, not in avoid (bit per Gpr)
  // A register of the size to write (never ESP) or to read (now and then ESP).
  std::string dst_reg(unsigned size, uint32_t avoid = 0);
  std::string src_reg(unsigned size, uint32_t avoid = 0);
  std::string imm(uint32_t v) const;
  std::string new_label(const char* what);

  MemOperand mem(unsigned size, uint32_t avoid = 0, Margin margin = {}, bool written = true);
  // A random address expression for LEA (registers hold whatever they hold).
  std::string lea_address();

  void line(const std::string& text);
  void sequence(GeneratedRun& run, int index, int length);
  // One generated instruction with its set-up. In a subroutine body only the families
  // without stack, branch or ESP-relative operands, so that the return address stays where
  // RET expects it.
  void instruction();

  void gen_mov();
  void gen_movx();
  void gen_alu();
  void gen_test();
  void gen_unary();
  void gen_shift();
  void gen_double_shift();
  void gen_multiply();
  void gen_divide();
  void gen_imul();
  void gen_lea();
  void gen_exchange();
  void gen_cmpxchg();
  void gen_cmpxchg8b();
  void gen_bswap();
  void gen_extend();
  void gen_setcc();
  void gen_bit_test();
  void gen_bit_scan();
  void gen_push_pop();
  void gen_push_pop_all();
  void gen_flags_stack();
  void gen_call();
  void gen_leave();
  void gen_branch();
  void gen_indirect_jump();
  void gen_string();
  void gen_flag_op();
  void gen_xlat();
  void gen_nop();
  void gen_esp_arith();

  bool can_push(int bytes) const { return depth_ + bytes <= kMaxDepth; }
  bool can_pop(int bytes) const { return depth_ - bytes >= kMinDepth; }

  // Bytes pushed since the sequence started. The bounds leave room for the drift of
  // branches that skip stack instructions (at most 20 instructions of 32 bytes each).
  static constexpr int kMaxDepth = 0x600;
  static constexpr int kMinDepth = -0x200;

  uint64_t seed_;
  std::mt19937_64 rng_;
  std::string* out_ = nullptr;  // where lines go: the sequence, or a subroutine body
  std::string body_;
  std::string subroutines_;
  std::string prefix_;  // label prefix of the current sequence
  int label_count_ = 0;
  int line_count_ = 0;  // lines of the run's source so far
  int depth_ = 0;
  bool in_subroutine_ = false;
  std::vector<PendingLabel> pending_;
};

}  // namespace p5::test
