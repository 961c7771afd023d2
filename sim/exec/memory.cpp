#include "exec/memory.h"

#include <algorithm>

namespace p5 {

Memory::Memory(Mode mode) : mode_(mode) {}

Memory::Page& Memory::page_for_write(Addr addr, Code fresh) {
  auto& dir = dirs_[addr >> (kPageBits + kL1Bits)];
  if (!dir) dir = std::make_unique<Directory>();
  auto& pg = (*dir)[(addr >> kPageBits) & ((1u << kL1Bits) - 1)];
  if (!pg) {
    pg = std::make_unique<Page>();
    pg->code = fresh;
    pg->rewatch();
  }
  return *pg;
}

Memory::Page* Memory::refill_tlb(Addr addr) const {
  const uint32_t number = addr >> kPageBits;
  Directory* d = dirs_[addr >> (kPageBits + kL1Bits)].get();
  Page* p = d ? (*d)[number & ((1u << kL1Bits) - 1)].get() : nullptr;
  if (p) tlb_[number & (kTlbEntries - 1)] = {number, p};
  return p;
}

void Memory::note_write(Addr addr, unsigned size) {
  Page& p = *page(addr);
  if (p.holds_code && p.writes_decoded_line(addr, size)) {
    code_writes_.push_back({addr, size});
    has_events_ = true;
  }
  if (p.guard && !guard_write_) {
    guard_write_ = addr;
    has_events_ = true;
  }
  if (p.code == Code::None) {
    p.code = Code::All;
  } else if (p.code == Code::Some) {
    for (unsigned i = 0; i < size; ++i) p.code_bits->set((addr + i) & (kPageSize - 1));
  }
  p.rewatch();
}

void Memory::map(Addr addr, uint32_t size) {
  if (size == 0) return;
  uint64_t first = addr >> kPageBits;
  uint64_t last = (static_cast<uint64_t>(addr) + size - 1) >> kPageBits;
  for (uint64_t p = first; p <= last; ++p) page_for_write(static_cast<Addr>(p << kPageBits));
}

bool Memory::read_slow(Addr addr, unsigned size, uint64_t& out) const {
  out = 0;
  for (unsigned i = 0; i < size; ++i) {
    Addr a = addr + i;
    const Page* p = page(a);
    if (!p) {
      if (mode_ == Mode::Strict) return false;
      continue;
    }
    out |= static_cast<uint64_t>(p->bytes[a & (kPageSize - 1)]) << (8 * i);
  }
  return true;
}

bool Memory::write_slow(Addr addr, unsigned size, uint64_t value) {
  unsigned fresh = 0;
  for (unsigned i = 0; i < size; ++i) {
    if (page(addr + i)) continue;
    if (mode_ == Mode::Strict) return false;
    if (i == 0 || ((addr + i) & (kPageSize - 1)) == 0) ++fresh;
  }
  if (fresh && written_pages_ + fresh > page_limit_) {
    out_of_pages_ = true;
    return false;
  }
  written_pages_ += fresh;
  for (unsigned i = 0; i < size; ++i) {
    Addr a = addr + i;
    Page& p = page_for_write(a, Code::All);
    p.bytes[a & (kPageSize - 1)] = static_cast<uint8_t>(value >> (8 * i));
    if (p.watched) note_write(a, 1);
  }
  return true;
}

void Memory::write_block(Addr addr, std::span<const uint8_t> data) {
  for (size_t i = 0; i < data.size(); ++i) {
    Page& p = page_for_write(addr + static_cast<Addr>(i));
    p.bytes[(addr + i) & (kPageSize - 1)] = data[i];
  }
}

void Memory::load(Addr addr, std::span<const uint8_t> data) {
  write_block(addr, data);
  for (size_t i = 0; i < data.size();) {
    const Addr a = addr + static_cast<Addr>(i);
    const uint32_t off = a & (kPageSize - 1);
    const size_t n = std::min<size_t>(kPageSize - off, data.size() - i);
    Page& p = page_for_write(a);
    p.loaded = true;
    if (n == kPageSize) {
      p.code = Code::All;
    } else if (p.code != Code::All) {
      if (!p.code_bits) p.code_bits = std::make_unique<std::bitset<kPageSize>>();
      for (size_t b = 0; b < n; ++b) p.code_bits->set(off + b);
      p.code = Code::Some;
    }
    p.rewatch();
    i += n;
  }
}

void Memory::read_block(Addr addr, std::span<uint8_t> out) const {
  for (size_t i = 0; i < out.size(); ++i) {
    const Page* p = page(addr + static_cast<Addr>(i));
    out[i] = p ? p->bytes[(addr + i) & (kPageSize - 1)] : 0;
  }
}

bool Memory::holds_code(Addr addr, unsigned size) const {
  for (unsigned i = 0; i < size; ++i) {
    const Addr a = addr + i;
    const Page* p = page(a);
    if (!p || p->code == Code::None) return false;
    if (p->code == Code::Some && !p->code_bits->test(a & (kPageSize - 1))) return false;
  }
  return true;
}

bool Memory::is_loaded(Addr addr) const {
  const Page* p = page(addr);
  return p && p->loaded;
}

// A write of note_write lies in one page.
bool Memory::Page::writes_decoded_line(Addr addr, unsigned size) const {
  const uint32_t first = (addr & (kPageSize - 1)) >> kCodeLineBits;
  const uint32_t last = ((addr + size - 1) & (kPageSize - 1)) >> kCodeLineBits;
  return decoded_lines.test(first) || decoded_lines.test(last);
}

void Memory::mark_decoded(Addr addr) {
  Page& p = page_for_write(addr);
  p.holds_code = true;
  p.decoded_lines.set((addr & (kPageSize - 1)) >> kCodeLineBits);
  p.rewatch();
}

void Memory::set_guard(Addr addr) {
  if (mode_ == Mode::Strict) return;
  Page& p = page_for_write(addr);
  p.guard = true;
  p.rewatch();
}

void Memory::clear_guard(Addr addr) {
  if (Page* p = page(addr)) {
    p->guard = false;
    p->rewatch();
  }
}

}  // namespace p5
