#include "exec/predecode_cache.h"

#include <algorithm>

namespace p5 {

const PredecodeCache::Entry*& PredecodeCache::slot_for(Addr addr) {
  auto& dir = (*dirs_)[addr >> 22];
  if (!dir) dir = std::make_unique<std::array<std::unique_ptr<PageSlots>, 1024>>();
  auto& page = (*dir)[(addr >> kPageBits) & 1023];
  if (!page) page = std::make_unique<PageSlots>();
  return (*page)[addr & ((1u << kPageBits) - 1)];
}

namespace {

bool holds(const Insn& in, std::span<const uint8_t> bytes) {
  return std::equal(in.bytes.begin(), in.bytes.begin() + in.length, bytes.begin());
}

}  // namespace

const PredecodeCache::Entry* PredecodeCache::dropped_version(Addr addr,
                                                             std::span<const uint8_t> bytes) const {
  const auto it = dropped_.find(addr);
  if (it == dropped_.end()) return nullptr;
  for (const Entry* e : it->second)
    if (holds(e->insn, bytes)) return e;
  return nullptr;
}

const Insn* PredecodeCache::shared_version(Addr addr, std::span<const uint8_t> bytes) const {
  const auto it = std::lower_bound(shared_.begin(), shared_.end(), addr,
                                   [](const Insn& in, Addr a) { return in.addr < a; });
  // An Invalid one may be a decode cut short at the end of the image, which memory can extend.
  const bool usable = it != shared_.end() && it->addr == addr && it->op != Op::Invalid;
  return usable && holds(*it, bytes) ? &*it : nullptr;
}

const PredecodeCache::Entry* PredecodeCache::decode(Addr addr) {
  if (!mem_.holds_code(addr, 1)) return nullptr;
  std::array<uint8_t, 15> bytes{};
  mem_.read_block(addr, bytes);
  const Entry* e = dropped_version(addr, bytes);
  if (!e) {
    if (decodes_.size() >= insn_limit_) {
      full_ = true;
      return nullptr;
    }
    const Insn* shared = shared_version(addr, bytes);
    Insn in = shared ? *shared : decoder_.decode(addr, bytes);
    if (!mem_.holds_code(addr, in.length)) return nullptr;
    const Handler handler = in.executable() ? handler_for(in) : nullptr;
    e = &decodes_.emplace_back(Entry{std::move(in), handler});
  } else if (!mem_.holds_code(addr, e->insn.length)) {
    return nullptr;
  }
  ++decode_count_;
  for (unsigned i = 0; i < e->insn.length; ++i) mem_.mark_decoded(addr + i);
  slot_for(addr) = e;
  return e;
}

void PredecodeCache::invalidate(Addr addr, unsigned size) {
  // An instruction is at most 15 bytes, so only starts up to 14 bytes before can overlap.
  for (Addr start = addr - 14; start != addr + size; ++start) {
    const Entry* const* slot = lookup(start);
    if (!slot || !*slot) continue;
    const Insn& in = (*slot)->insn;
    if (start + in.length <= addr) continue;
    std::vector<const Entry*>& versions = dropped_[start];
    if (versions.size() == kVersionsKept) versions.erase(versions.begin());
    versions.push_back(*slot);
    slot_for(start) = nullptr;
  }
}

}  // namespace p5
