#pragma once
#include <cstdint>
#include <memory>
#include <unordered_map>

#include "core/types.h"

namespace p5 {

// Where instructions have started executing: the instruction-length marks the code cache
// holds, for the first-execution pairing rule (P5-TIMING.md 3.13). D1 finds the start of a
// V candidate only if that instruction has executed before. Marks go when the code cache
// drops their line (evicted, or written by the program).
class ExecutedCode {
 public:
  bool known(Addr a) {
    const Chunk* c = chunk(a, false);
    return c && (c->bits[(a % kChunkBytes) / 64] >> (a % 64) & 1);
  }
  void mark(Addr a) { chunk(a, true)->bits[(a % kChunkBytes) / 64] |= 1ull << (a % 64); }
  // Drops the marks of [a, a + bytes): the code cache lost the line that held them.
  void forget(Addr a, uint32_t bytes) {
    for (Addr b = a; b < a + bytes; ++b)
      if (Chunk* c = chunk(b, false)) c->bits[(b % kChunkBytes) / 64] &= ~(1ull << (b % 64));
  }

 private:
  static constexpr uint32_t kChunkBytes = 4096;  // one bitmap per 4 KiB of code
  struct Chunk {
    uint64_t bits[kChunkBytes / 64] = {};
  };

  Chunk* chunk(Addr a, bool create) {
    const uint32_t key = a / kChunkBytes;
    if (hot_key_ == key) return hot_;
    auto it = chunks_.find(key);
    if (it == chunks_.end()) {
      if (!create) return nullptr;
      it = chunks_.emplace(key, std::make_unique<Chunk>()).first;
    }
    hot_key_ = key;
    hot_ = it->second.get();
    return hot_;
  }

  std::unordered_map<uint32_t, std::unique_ptr<Chunk>> chunks_;
  // No address maps to this key, so the first lookup misses without a null test on hot_.
  uint32_t hot_key_ = UINT32_MAX;
  Chunk* hot_ = nullptr;
};

}  // namespace p5
