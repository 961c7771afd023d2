#pragma once
#include <array>
#include <cstdint>
#include <utility>

#include "timing/memory_hierarchy.h"

namespace p5 {

// What the replay machinery asks of the memory hierarchy beyond its model API: whether an
// access or a fetch is free, the counting of accesses whose cost a memo already holds, the
// write queue that a plain write miss's cost depends on, and the code epoch. Apart, so
// that memory_hierarchy.h shows the model alone; a friend, since it reads the model's
// state without changing what the model decides.
struct MemoryReplay {
  using AccessKind = MemoryHierarchy::AccessKind;
  static AccessKind access_kind(const MemoryHierarchy& h, const MemAccess& a, bool may_touch_code) {
    return h.access_kind(a, may_touch_code);
  }
  static bool free_fetch(const MemoryHierarchy& h, Addr addr, uint32_t length) {
    return h.free_fetch(addr, length);
  }
  static uint64_t code_epoch(const MemoryHierarchy& h) { return h.code_epoch_; }

  // What data_access would count of free accesses and of plain write misses.
  static void count_free_accesses(MemoryHierarchy& h, uint32_t reads, uint32_t writes) {
    h.count_free_accesses(reads, writes);
  }
  static void count_plain_write_misses(MemoryHierarchy& h, uint32_t n) {
    h.counters_.writes += n;
    h.counters_.write_misses += n;
  }

  // The write buffers and the bus as seen from clock `from`: the clocks until each is
  // free, none for a past time (every later access comes at `from` or after, so past
  // times are all alike), the buffers in order (they are interchangeable). Plain write
  // misses from equal queues cost the same and leave equal queues.
  struct WriteQueue {
    std::array<uint32_t, MachineConfig::write_buffers> buffers{};
    uint32_t bus = 0;
    // Field by field, bitwise: a memcmp or && would be compiled to 8-byte loads across
    // the 4-byte stores that just wrote a queue, which cannot be forwarded and stall.
    bool operator==(const WriteQueue& o) const {
      return ((buffers[0] ^ o.buffers[0]) | (buffers[1] ^ o.buffers[1]) | (bus ^ o.bus)) == 0;
    }
  };
  static WriteQueue write_queue(const MemoryHierarchy& h, Cycle from) {
    static_assert(MachineConfig::write_buffers == 2, "the queue's order is one comparison");
    using H = MemoryHierarchy;
    WriteQueue q{
        {H::clocks_after(from, h.buffer_free_at_[0]), H::clocks_after(from, h.buffer_free_at_[1])},
        H::clocks_after(from, h.bus_free_at_)};
    if (q.buffers[0] > q.buffers[1]) std::swap(q.buffers[0], q.buffers[1]);
    return q;
  }
  static void set_write_queue(MemoryHierarchy& h, Cycle from, const WriteQueue& q) {
    for (size_t i = 0; i < q.buffers.size(); ++i) h.buffer_free_at_[i] = from + q.buffers[i];
    h.bus_free_at_ = from + q.bus;
  }
};

}  // namespace p5
