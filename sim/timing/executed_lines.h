#pragma once
#include <cstdint>
#include <memory>
#include <unordered_map>

#include "core/types.h"

namespace p5 {

// Which code-cache lines have executed (their instruction-length marks are known), for
// the first-execution pairing rule (P5-TIMING.md 3.13). Lines are never evicted here: the
// code cache model adds that.
class ExecutedLines {
 public:
  explicit ExecutedLines(unsigned line_bytes) : line_bits_(__builtin_ctz(line_bytes)) {}

  bool known(Addr a) {
    const uint32_t line = a >> line_bits_;
    Bits* b = page(line, false);
    return b && ((*b)[(line & kLineMask) / 64] >> (line % 64) & 1);
  }
  // Marks every line that [addr, addr+length) touches.
  void mark(Addr addr, unsigned length) {
    for (uint32_t line = addr >> line_bits_; line <= (addr + length - 1) >> line_bits_; ++line)
      (*page(line, true))[(line & kLineMask) / 64] |= 1ull << (line % 64);
  }

 private:
  static constexpr uint32_t kLinesPerPage = 256;  // bitmap granule, not a memory page
  static constexpr uint32_t kLineMask = kLinesPerPage - 1;
  struct Bits {
    uint64_t words[kLinesPerPage / 64] = {};
    uint64_t& operator[](uint32_t i) { return words[i]; }
  };

  Bits* page(uint32_t line, bool create) {
    const uint32_t key = line / kLinesPerPage;
    if (hot_ && hot_key_ == key) return hot_;
    auto it = pages_.find(key);
    if (it == pages_.end()) {
      if (!create) return nullptr;
      it = pages_.emplace(key, std::make_unique<Bits>()).first;
    }
    hot_key_ = key;
    hot_ = it->second.get();
    return hot_;
  }

  unsigned line_bits_;
  std::unordered_map<uint32_t, std::unique_ptr<Bits>> pages_;
  uint32_t hot_key_ = 0;
  Bits* hot_ = nullptr;
};

}  // namespace p5
