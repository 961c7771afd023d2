#include "timing/btb.h"

#include <utility>

namespace p5 {

Btb::Btb(const MachineConfig& m)
    : set_bits_(static_cast<uint32_t>(__builtin_ctz(m.btb_sets))),
      ways_(m.btb_ways),
      entries_(static_cast<size_t>(m.btb_sets) * m.btb_ways) {}

// Set index: the low bits of the key address; tag: the rest (8.5).
size_t Btb::set_start(Addr key) const { return (key & ((1u << set_bits_) - 1)) * ways_; }

const Btb::Entry* Btb::find(Addr key) const {
  const Entry* set = &entries_[set_start(key)];
  for (uint32_t w = 0; w < ways_; ++w)
    if (set[w].state != 0 && set[w].tag == key >> set_bits_) return &set[w];
  return nullptr;
}
Btb::Entry* Btb::find(Addr key) { return const_cast<Entry*>(std::as_const(*this).find(key)); }

Btb::Prediction Btb::lookup(Addr key) const {
  const Entry* e = find(key);
  if (!e) return {};
  return {true, e->state >= 2, e->target};
}

void Btb::update(Addr key, bool taken, Addr target) {
  Entry* e = find(key);
  if (!e) {
    if (!taken) return;  // an entry is made only when a branch is taken (8.3, 8.9)
    Entry* set = &entries_[set_start(key)];
    e = nullptr;
    for (uint32_t w = 0; w < ways_ && !e; ++w)
      if (set[w].state == 0) e = &set[w];
    if (!e) {
      lfsr_ = static_cast<uint16_t>((lfsr_ >> 1) ^ (-(lfsr_ & 1u) & 0xB400u));
      e = &set[lfsr_ % ways_];
    }
    *e = {key >> set_bits_, target, 3};
    return;
  }
  if (taken) {
    if (e->state < 3) ++e->state;
    e->target = target;
  } else {
    --e->state;  // reaching 0 drops the entry: state 0 doubles as "no entry" (8.3)
  }
}

void Btb::weaken(Addr key) {
  if (Entry* e = find(key)) --e->state;
}

}  // namespace p5
