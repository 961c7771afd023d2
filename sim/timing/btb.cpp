#include "timing/btb.h"

#include <utility>

namespace p5 {

Btb::Btb(const MachineConfig& m)
    : set_bits_(static_cast<uint32_t>(__builtin_ctz(m.btb_sets))), set_mask_(m.btb_sets - 1u),
      ways_(m.btb_ways), entries_(static_cast<size_t>(m.btb_sets) * m.btb_ways), live_(m.btb_sets),
      set_versions_(m.btb_sets) {}

Btb::Entry* Btb::find(Addr key) { return const_cast<Entry*>(std::as_const(*this).find(key)); }

void Btb::update(Addr key, bool taken, Addr target) {
  Entry* e = find(key);
  if (!e) {
    if (!taken) return;  // an entry is made only when a branch is taken (8.3, 8.9)
    Entry* set = &entries_[set_start(key)];
    e = nullptr;
    for (uint32_t w = 0; w < ways_ && !e; ++w)
      if (set[w].state == 0) e = &set[w];
    if (e) {
      ++live_[key & set_mask_];
    } else {
      lfsr_ = static_cast<uint16_t>((lfsr_ >> 1) ^ (-(lfsr_ & 1u) & 0xB400u));
      e = &set[lfsr_ % ways_];
    }
    *e = {key >> set_bits_, target, 3};
    changed(key);
    return;
  }
  if (taken) {
    if (e->state == 3 && e->target == target) return;  // saturated: nothing changes
    if (e->state < 3) ++e->state;
    e->target = target;
    changed(key);
  } else {
    decrement(key, *e);
  }
}

void Btb::weaken(Addr key) {
  if (Entry* e = find(key)) decrement(key, *e);
}

// Reaching 0 drops the entry: state 0 doubles as "no entry" (8.3).
void Btb::decrement(Addr key, Entry& e) {
  if (--e.state == 0) --live_[key & set_mask_];
  changed(key);
}

void Btb::changed(Addr key) {
  ++version_;
  const uint32_t set = key & set_mask_;
  std::string contents(reinterpret_cast<const char*>(&set), sizeof set);
  for (uint32_t w = 0; w < ways_; ++w) {
    const Entry& e = entries_[set_start(key) + w];
    // A free way's tag and target are left from before and count for nothing.
    const uint32_t fields[3] = {e.state, e.state ? e.tag : 0, e.state ? e.target : 0};
    contents.append(reinterpret_cast<const char*>(fields), sizeof fields);
  }
  if (content_versions_.size() == kVersionsKept) content_versions_.clear();
  const auto [it, added] = content_versions_.try_emplace(std::move(contents), next_set_version_);
  if (added) ++next_set_version_;
  set_versions_[set] = it->second;
}

}  // namespace p5
