#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "core/types.h"

namespace p5 {

// The tags of a set-associative cache with LRU replacement and dirty bits: which lines it
// holds, never their data (the executor's memory holds that). The set index is the line
// address modulo the number of sets (P5-TIMING.md 9.1, 9.2: bits 5-11 for the P5 L1).
class CacheTags {
 public:
  CacheTags(uint32_t size_bytes, uint32_t ways, uint32_t line_bytes);

  // Sizes are powers of two: shifts and masks, not divisions, on every access.
  Addr line_of(Addr a) const { return a & ~(line_bytes_ - 1); }
  uint32_t set_of(Addr a) const { return (a >> line_shift_) & (sets_ - 1); }
  bool contains(Addr a) const { return find(a) >= 0; }
  // The line holding a is present and its set's most recently used: an access to it
  // changes nothing but its dirty bit.
  bool is_mru(Addr a) const {
    const Way& mru = ways_[mru_way(a)];
    return mru.valid && mru.line == line_of(a);
  }
  // A hit makes the line the most recently used; a write hit also makes it dirty. Inline
  // for the common repeat: the line is already its set's most recently used.
  bool access(Addr a, bool write) {
    Way& mru = ways_[mru_way(a)];
    if (mru.valid && mru.line == line_of(a)) {
      mru.dirty = mru.dirty || write;
      return true;
    }
    return access_other_way(a, write);
  }
  // Brings in the line holding a (after a miss), evicting the least recently used way.
  struct Evicted {
    Addr line;
    bool dirty;
  };
  std::optional<Evicted> fill(Addr a);
  // Drops the line holding a, if present; true if it was.
  bool invalidate(Addr a);

 private:
  struct Way {
    Addr line = 0;
    bool valid = false;
    bool dirty = false;
    uint64_t used = 0;  // last use, for LRU
  };
  int find(Addr a) const {  // index into ways_, -1 when absent
    const Addr line = line_of(a);
    const size_t first = static_cast<size_t>(set_of(a)) * ways_per_set_;
    for (size_t w = first; w < first + ways_per_set_; ++w)
      if (ways_[w].valid && ways_[w].line == line) return static_cast<int>(w);
    return -1;
  }
  size_t mru_way(Addr a) const {  // index into ways_ of the set's most recently used
    const uint32_t set = set_of(a);
    return static_cast<size_t>(set) * ways_per_set_ + mru_[set];
  }
  bool access_other_way(Addr a, bool write);
  void make_mru(size_t way);

  uint32_t line_bytes_, line_shift_, sets_, ways_per_set_;
  std::vector<Way> ways_;
  std::vector<uint32_t> mru_;  // per set: the way used last
  uint64_t clock_ = 0;         // counts uses: the LRU order
};

}  // namespace p5
