#include "exec/memory.h"

namespace p5 {

Memory::Memory(Mode mode) : mode_(mode) {}

Memory::Page& Memory::page_for_write(Addr addr) {
  auto& dir = dirs_[addr >> (kPageBits + kL1Bits)];
  if (!dir) dir = std::make_unique<Directory>();
  auto& pg = (*dir)[(addr >> kPageBits) & ((1u << kL1Bits) - 1)];
  if (!pg) pg = std::make_unique<Page>();
  return *pg;
}

Memory::Page* Memory::refill_tlb(Addr addr) const {
  const uint32_t number = addr >> kPageBits;
  Directory* d = dirs_[addr >> (kPageBits + kL1Bits)].get();
  Page* p = d ? (*d)[number & ((1u << kL1Bits) - 1)].get() : nullptr;
  if (p) tlb_[number & (kTlbEntries - 1)] = {number, p};
  return p;
}

void Memory::note_code_write(Addr addr, unsigned size) { code_writes_.push_back({addr, size}); }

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
  if (mode_ == Mode::Strict) {
    for (unsigned i = 0; i < size; ++i)
      if (!page(addr + i)) return false;
  }
  for (unsigned i = 0; i < size; ++i) {
    Addr a = addr + i;
    Page& p = page_for_write(a);
    p.bytes[a & (kPageSize - 1)] = static_cast<uint8_t>(value >> (8 * i));
    if (p.holds_code) note_code_write(a, 1);
  }
  return true;
}

void Memory::write_block(Addr addr, std::span<const uint8_t> data) {
  for (size_t i = 0; i < data.size(); ++i) {
    Page& p = page_for_write(addr + static_cast<Addr>(i));
    p.bytes[(addr + i) & (kPageSize - 1)] = data[i];
  }
}

void Memory::read_block(Addr addr, std::span<uint8_t> out) const {
  for (size_t i = 0; i < out.size(); ++i) {
    const Page* p = page(addr + static_cast<Addr>(i));
    out[i] = p ? p->bytes[(addr + i) & (kPageSize - 1)] : 0;
  }
}

void Memory::mark_code(Addr addr) { page_for_write(addr).holds_code = true; }

}  // namespace p5
