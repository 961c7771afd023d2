#pragma once
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/machine_config.h"
#include "core/types.h"

namespace p5 {

// Models: the P54C branch target buffer (P5-TIMING.md 8.1-8.3, 8.5, 8.9, 8.10): 256
// entries, 4-way, indexed by the address of the U instruction of the pair before the
// branch's pair; a 2-bit counter per entry, allocated in state 3 when a branch is first
// taken, dropped when it falls to state 0; the target is the last one seen (which is how
// RET and indirect jumps are predicted). Replacement is pseudo-random (a fixed LFSR, so
// runs are reproducible). Does not model: the tight-loop forwarding of 8.4.
class Btb {
 public:
  explicit Btb(const MachineConfig& m);

  struct Prediction {
    bool hit = false;
    bool taken = false;  // state 2 or 3
    Addr target = 0;
  };
  // Inline, with an empty-set test first: the pipeline looks up every slot, and most keys
  // fall in a set that holds no entry at all.
  Prediction lookup(Addr key) const {
    if (live_[key & set_mask_] == 0) return {};
    const Entry* e = find(key);
    if (!e) return {};
    return {true, e->state >= 2, e->target};
  }
  // A branch resolved at the pair keyed by key.
  void update(Addr key, bool taken, Addr target);
  // An entry that predicted a jump where there was none is weakened (8.7).
  void weaken(Addr key);
  // Changes whenever an entry does: equal versions mean equal predictions for every key.
  uint64_t version() const { return version_; }
  // The same for the keys of key's set: equal ones mean an equal prediction for key. A
  // set that comes back to contents it had gets their version again (a loop branch that
  // leaves state 3 at the loop's exit and goes back to it when the loop runs again), so
  // that what was remembered with it holds again.
  uint64_t set_version(Addr key) const { return set_versions_[key & set_mask_]; }

 private:
  // State 0 is "no entry" (8.3), so an entry is valid exactly when its state is not 0.
  struct Entry {
    Addr tag = 0;
    Addr target = 0;
    uint8_t state = 0;
  };
  // Set index: the low bits of the key address; tag: the rest (8.5).
  size_t set_start(Addr key) const { return (key & set_mask_) * ways_; }
  Entry* find(Addr key);
  const Entry* find(Addr key) const {
    const Entry* set = &entries_[set_start(key)];
    for (uint32_t w = 0; w < ways_; ++w)
      if (set[w].state != 0 && set[w].tag == key >> set_bits_) return &set[w];
    return nullptr;
  }
  void decrement(Addr key, Entry& e);
  void changed(Addr key);

  uint32_t set_bits_;  // sets are a power of two: index = low bits, tag = the rest
  uint32_t set_mask_;
  uint32_t ways_;
  std::vector<Entry> entries_;
  std::vector<uint8_t> live_;  // valid entries per set
  uint16_t lfsr_ = 0xACE1;
  uint64_t version_ = 0;
  std::vector<uint64_t> set_versions_;
  // The version of each set's contents seen (the set's index, then each way's state, tag
  // and target), at most kVersionsKept: then forgotten, and contents get new versions.
  static constexpr size_t kVersionsKept = 1u << 16;
  std::unordered_map<std::string, uint64_t> content_versions_;
  uint64_t next_set_version_ = 1;  // 0: every set's first version, empty
};

}  // namespace p5
