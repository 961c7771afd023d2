#pragma once
#include <array>
#include <deque>
#include <memory>
#include <span>
#include <unordered_map>
#include <vector>

#include "decode/decoder.h"
#include "exec/handler.h"
#include "exec/memory.h"

namespace p5 {

// Decoded instructions by address, decoded on first execution from the bytes in memory.
// A write into a page holding code drops every entry the written bytes overlap, so
// self-modifying code executes the new bytes. Dropped Insns stay alive: a step already
// handed out keeps pointing at the instruction that ran, and the timing model's memos are
// keyed by Insn address. So that code rewritten back to bytes it held before costs no new
// Insn, a decode reuses a dropped version with the same bytes; past kMaxInsns the cache
// decodes no more (a runaway self-modifying loop would otherwise grow without bound).
// Instructions decoded elsewhere (the static code of `p5sim analyze`) can be shared in:
// a decode then copies the one at its address when memory still holds its bytes, so that
// each static instruction is decoded once. A copy, not a pointer: the run loop reads the
// instruction inside its entry, and one more indirection there costs about 15% of the
// executor's speed (bench/p5_bench_exec).
class PredecodeCache {
 public:
  static constexpr size_t kMaxInsns = size_t{1} << 20;  // about 300 MB of Insns

  explicit PredecodeCache(Memory& mem) : mem_(mem) {}

  struct Entry {
    Insn insn;
    Handler handler;  // null when the instruction is not executable
  };
  // Instructions in address order, decoded from the bytes the program was loaded with.
  // They must stay where they are while the cache decodes.
  void share(std::span<const Insn> decoded) { shared_ = decoded; }
  // The decoded instruction at addr, or null when it has not been decoded (or was dropped).
  const Entry* cached(Addr addr) {
    // Loops run within one page: remember the last page's slots.
    if ((addr >> kPageBits) == hot_page_ && hot_slots_) [[likely]]
      return (*hot_slots_)[addr & ((1u << kPageBits) - 1)];
    const Entry* const* slot = lookup(addr);
    if (!slot) return nullptr;
    hot_page_ = addr >> kPageBits;
    hot_slots_ = page_slots(addr);
    return *slot;
  }
  // Decodes the bytes now in memory at addr and caches the result; null when they are not
  // all code (Memory::holds_code): nothing is cached for such an address, so the cache
  // grows only with the program's code. Null too when full().
  const Entry* decode(Addr addr);
  const Insn* at(Addr addr) {
    const Entry* e = cached(addr);
    if (!e) e = decode(addr);
    return e ? &e->insn : nullptr;
  }
  // Drops the instructions that overlap [addr, addr+size).
  void invalidate(Addr addr, unsigned size);
  // How many times instructions were decoded (first sight or after a code write).
  uint64_t decode_count() const { return decode_count_; }
  // The Insns kept (each version of each address); at the limit (kMaxInsns unless set
  // lower) a decode that needs a new one fails and full() holds.
  size_t insn_count() const { return decodes_.size(); }
  void set_insn_limit(size_t limit) { insn_limit_ = limit; }
  bool full() const { return full_; }

 private:
  static constexpr uint32_t kPageBits = Memory::kPageBits;
  using PageSlots = std::array<const Entry*, 1u << kPageBits>;

  const Entry* const* lookup(Addr addr) const {
    const auto& dir = (*dirs_)[addr >> 22];
    if (!dir) return nullptr;
    const auto& page = (*dir)[(addr >> kPageBits) & 1023];
    return page ? &(*page)[addr & ((1u << kPageBits) - 1)] : nullptr;
  }
  const PageSlots* page_slots(Addr addr) const {
    const auto& dir = (*dirs_)[addr >> 22];
    return dir ? (*dir)[(addr >> kPageBits) & 1023].get() : nullptr;
  }
  const Entry*& slot_for(Addr addr);
  const Entry* dropped_version(Addr addr, std::span<const uint8_t> bytes) const;
  const Insn* shared_version(Addr addr, std::span<const uint8_t> bytes) const;
  static constexpr size_t kVersionsKept = 8;  // dropped versions compared, per address

  Memory& mem_;
  Decoder decoder_;
  std::deque<Entry> decodes_;
  std::unordered_map<Addr, std::vector<const Entry*>> dropped_;  // oldest first
  uint64_t decode_count_ = 0;
  size_t insn_limit_ = kMaxInsns;
  bool full_ = false;
  uint32_t hot_page_ = 0;
  const PageSlots* hot_slots_ = nullptr;
  std::span<const Insn> shared_;
  // On the heap, so that the members the run loop reads here stay close to the
  // executor's: with the 8 KB table between them, the executor's speed moved by up to 25%
  // with the size of the members around it.
  using Directory = std::array<std::unique_ptr<std::array<std::unique_ptr<PageSlots>, 1024>>, 1024>;
  std::unique_ptr<Directory> dirs_ = std::make_unique<Directory>();
};

}  // namespace p5
