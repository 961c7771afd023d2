#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/machine_config.h"
#include "exec/effects.h"
#include "timing/cache_tags.h"
#include "timing/memory_counters.h"

namespace p5 {

// Models: the P54C's L1 data cache (8 KiB, 2-way, LRU, write-back, no write-allocate),
// its two write buffers draining to the bus in program order, the board's L2 and RAM as
// line-fill latencies, the 8 KiB code cache, misalignment and the code cache's snooping of
// writes (P5-TIMING.md 4.4, 9.1-9.4, 9.8, 10.1, 10.4, 10.5). Tags only: the data stays in
// the executor's memory. Times are absolute clocks of the pipeline.
// Does not model: the TLBs (9.10), the line fill's critical-chunk order (9.6), DRAM pages,
// MESI states beyond dirty, the prefetch buffers (10.2).
class MemoryHierarchy {
 public:
  explicit MemoryHierarchy(const MachineConfig& m);

  // Clocks one data access adds to its instruction when it starts at `now`.
  struct DataCost {
    uint16_t dcache = 0;        // waiting for a line fill (and for the write buffers before it)
    uint16_t write_buffer = 0;  // a write waiting for a free buffer, or a hit behind a miss
    uint16_t misaligned = 0;
    bool l1_hit = true;
  };
  // A write that may touch code (its step wrote a line holding decoded code) is snooped
  // by the code cache.
  DataCost data_access(const MemAccess& a, Cycle now, bool may_touch_code) {
    if (access_kind(a, may_touch_code) == AccessKind::Free) {
      count_free_accesses(a.write ? 0 : 1, a.write ? 1 : 0);
      return {};
    }
    return data_access_slow(a, now, may_touch_code);
  }
  // Clocks before the instruction at [addr, addr + length) can be fetched at `now`: fills
  // of its lines not in the code cache, and the cost of running code just written.
  struct FetchCost {
    uint16_t icache = 0;
    uint16_t smc = 0;
  };
  FetchCost fetch(Addr addr, uint32_t length, Cycle now) {
    if (free_fetch(addr, length)) return {};
    return fetch_lines(addr, length, now);
  }
  // Code lines dropped from the code cache since the last call (evicted or written):
  // their instruction-length marks go with them (3.13).
  std::vector<Addr> take_dropped_code_lines();
  bool code_lines_dropped() const { return !dropped_code_.empty(); }

  const MemoryCounters& counters() const { return counters_; }

 private:
  // The replay machinery's view (replay/memory_replay.h): which accesses and fetches are
  // free, the write queue, the code epoch.
  friend struct MemoryReplay;

  // Free: the common access, which costs nothing and changes only a counter: an aligned
  // read of a line present and the most recently used of its set, or, with
  // --perfect-dcache, any aligned access that no code cache snoop sees.
  // PlainWriteMiss: an aligned write to a line not in L1 that no snoop sees, which changes
  // nothing but the write buffers, the bus and the counters.
  enum class AccessKind : uint8_t { Free, PlainWriteMiss, Other };
  AccessKind access_kind(const MemAccess& a, bool may_touch_code) const {
    if ((a.addr & (a.size - 1)) != 0) return AccessKind::Other;
    if (m_.perfect_dcache) return a.write && may_touch_code ? AccessKind::Other : AccessKind::Free;
    if (!a.write) return l1d_.is_mru(a.addr) ? AccessKind::Free : AccessKind::Other;
    return may_touch_code || l1d_.contains(a.addr) ? AccessKind::Other : AccessKind::PlainWriteMiss;
  }
  // What data_access counts of free accesses.
  void count_free_accesses(uint32_t reads, uint32_t writes) {
    counters_.reads += reads;
    counters_.writes += writes;
  }
  // The common fetch costs nothing and changes nothing: every line of the instruction is
  // present and the most recently used of its set.
  bool free_fetch(Addr addr, uint32_t length) const {
    if (m_.perfect_icache) return true;
    const Addr first = l1i_.line_of(addr), last = l1i_.line_of(addr + length - 1);
    return l1i_.is_mru(first) && (last == first || l1i_.is_mru(last));
  }
  static uint32_t clocks_after(Cycle from, Cycle to) {
    return static_cast<uint32_t>(to > from ? to - from : 0);
  }
  DataCost data_access_slow(const MemAccess& a, Cycle now, bool may_touch_code);
  FetchCost fetch_lines(Addr addr, uint32_t length, Cycle now);
  // Clocks from t until the line holding a is in L1, the bus permitting; fills L1 and L2.
  Cycle fill_data_line(Addr a, Cycle t);
  Cycle fill_from_below(Addr a, Cycle t);  // through L2 or from RAM; returns arrival
  Cycle buffers_empty_at() const;
  Cycle* first_free_buffer();
  void snoop_code(Addr a);

  MachineConfig m_;
  CacheTags l1d_, l1i_, l2_;
  std::array<Cycle, MachineConfig::write_buffers> buffer_free_at_{};
  Cycle bus_free_at_ = 0;
  std::vector<Addr> written_code_;  // lines written while in the code cache (10.5)
  std::vector<Addr> dropped_code_;
  MemoryCounters counters_;
  // Changes whenever the code cache does (a fill, a line dropped, a hit that changes the
  // LRU order): a fetch found free stays free while this stays the same.
  uint64_t code_epoch_ = 1;
};

}  // namespace p5
