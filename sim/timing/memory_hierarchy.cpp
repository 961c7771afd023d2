#include "timing/memory_hierarchy.h"

#include <algorithm>

namespace p5 {
namespace {

// An access is misaligned when it does not sit inside its natural alignment: a word
// crossing a dword, a dword off 4, a qword off 8 (9.8).
bool misaligned(const MemAccess& a) {
  switch (a.size) {
    case 2: return (a.addr & 3) == 3;
    case 4: return (a.addr & 3) != 0;
    case 8: return (a.addr & 7) != 0;
    default: return false;
  }
}

}  // namespace

MemoryHierarchy::MemoryHierarchy(const MachineConfig& m)
    : m_(m), l1d_(m.l1d_bytes, m.l1d_ways, m.line_bytes),
      l1i_(m.l1i_bytes, m.l1i_ways, m.line_bytes), l2_(m.l2_bytes, m.l2_ways, m.line_bytes) {}

Cycle MemoryHierarchy::buffers_empty_at() const {
  return *std::max_element(buffer_free_at_.begin(), buffer_free_at_.end());
}

Cycle* MemoryHierarchy::first_free_buffer() {
  return std::min_element(buffer_free_at_.begin(), buffer_free_at_.end());
}

Cycle MemoryHierarchy::fill_from_below(Addr a, Cycle t) {
  const Cycle start = std::max(t, bus_free_at_);
  const bool in_l2 = l2_.access(a, false);
  if (in_l2) {
    ++counters_.l2_hits;
  } else {
    ++counters_.l2_misses;
    l2_.fill(a);
  }
  bus_free_at_ = start + (in_l2 ? m_.l2_fill_clocks : m_.ram_fill_clocks);
  return bus_free_at_;
}

Cycle MemoryHierarchy::fill_data_line(Addr a, Cycle t) {
  if (m_.free_data_fills) [[unlikely]] {
    if (auto evicted = l1d_.fill(a); evicted && evicted->dirty) ++counters_.writebacks;
    return t;
  }
  // No read miss goes to the bus ahead of the buffered writes (9.4).
  const Cycle arrived = fill_from_below(a, std::max(t, buffers_empty_at()));
  if (auto evicted = l1d_.fill(a); evicted && evicted->dirty) {
    ++counters_.writebacks;
    bus_free_at_ += m_.writeback_clocks;
  }
  return arrived;
}

MemoryHierarchy::DataCost MemoryHierarchy::data_access_slow(const MemAccess& a, Cycle now,
                                                            bool may_touch_code) {
  DataCost c;
  if (misaligned(a)) {
    ++counters_.misaligned;
    c.misaligned = m_.misaligned_clocks;
  }
  if (a.write) {
    ++counters_.writes;
    if (may_touch_code) [[unlikely]] {
      snoop_code(a.addr);
      if (a.size > 1) snoop_code(a.addr + a.size - 1);
    }
  } else {
    ++counters_.reads;
  }
  if (m_.perfect_dcache) return c;
  // An access crossing a line touches both.
  const Addr last = a.addr + a.size - 1;
  Cycle t = now;
  for (Addr line = l1d_.line_of(a.addr);; line += m_.line_bytes) {
    const bool hit = l1d_.access(line, a.write);
    c.l1_hit = c.l1_hit && hit;
    if (!a.write) {
      if (!hit) {
        ++counters_.read_misses;
        const Cycle arrived = fill_data_line(line, t);
        c.dcache = static_cast<uint16_t>(c.dcache + clocks_after(t, arrived));
        t = std::max(t, arrived);
      }
    } else if (hit) {
      // No write to an E/M line while a write buffer is occupied (9.4).
      const Cycle empty = m_.free_write_buffers ? t : buffers_empty_at();
      c.write_buffer = static_cast<uint16_t>(c.write_buffer + clocks_after(t, empty));
      t = std::max(t, empty);
    } else if (++counters_.write_misses; !m_.free_write_buffers) {
      // No write-allocate: the write waits for a free buffer, then the buffer drains.
      Cycle* buffer = first_free_buffer();
      c.write_buffer = static_cast<uint16_t>(c.write_buffer + clocks_after(t, *buffer));
      t = std::max(t, *buffer);
      *buffer = std::max(t, bus_free_at_) + m_.bus_write_clocks;
      bus_free_at_ = *buffer;
    }
    if (line == l1d_.line_of(last)) break;
  }
  return c;
}

void MemoryHierarchy::snoop_code(Addr a) {
  if (!l1i_.invalidate(a)) return;
  ++code_epoch_;
  ++counters_.code_writes;
  written_code_.push_back(l1i_.line_of(a));
  dropped_code_.push_back(l1i_.line_of(a));
}

MemoryHierarchy::FetchCost MemoryHierarchy::fetch_lines(Addr addr, uint32_t length, Cycle now) {
  FetchCost c;
  const Addr last = addr + length - 1;
  Cycle t = now;
  for (Addr line = l1i_.line_of(addr);; line += m_.line_bytes) {
    if (!l1i_.is_mru(line)) ++code_epoch_;  // a fill, or a hit that changes the LRU order
    if (!l1i_.access(line, false)) {
      if (auto w = std::find(written_code_.begin(), written_code_.end(), line);
          w != written_code_.end()) {
        written_code_.erase(w);
        c.smc = static_cast<uint16_t>(c.smc + m_.smc_clocks);
      }
      // Code fills cost even with --perfect-dcache: it is about data.
      ++counters_.code_fills;
      const Cycle arrived = fill_from_below(line, t);
      c.icache = static_cast<uint16_t>(c.icache + clocks_after(t, arrived));
      t = std::max(t, arrived);
      if (auto evicted = l1i_.fill(line)) dropped_code_.push_back(evicted->line);
    }
    if (line == l1i_.line_of(last)) break;
  }
  return c;
}

std::vector<Addr> MemoryHierarchy::take_dropped_code_lines() {
  std::vector<Addr> out;
  out.swap(dropped_code_);
  return out;
}

}  // namespace p5
