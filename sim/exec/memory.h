#pragma once
#include <array>
#include <bitset>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "core/types.h"

namespace p5 {

// Sparse, paged, little-endian 4 GiB address space. Pages are allocated on first write.
// In sandbox mode an unmapped read returns zeros; in strict mode it is a fault, as is
// any access to a page not mapped with map().
//
// Memory also knows which bytes hold code, so that executing anything else is a fetch
// fault in both modes: code is what was loaded (load(): the program image, --mem files)
// and what the program wrote. Loaded code is tracked to the byte, so that the zeros after
// the image's end are not code; written code to the page (a page the program writes into
// becomes code as a whole), so that the fast paths pay nothing: a page whose code bytes
// can still change is watched, and only its writes take the slow path.
class Memory {
 public:
  static constexpr uint32_t kPageBits = 12;
  static constexpr uint32_t kPageSize = 1u << kPageBits;

  enum class Mode : uint8_t { Sandbox, Strict };
  // Pages the sandbox allocates for the program's writes, at most, unless set_page_limit()
  // says otherwise: 256 MiB, four times a well-equipped Pentium PC's memory. A write that
  // needs one more faults, so that a runaway pointer ends the run instead of taking the
  // host's memory.
  static constexpr uint32_t kDefaultPageLimit = 0x10000;
  static constexpr uint32_t kPagesPerMiB = (1u << 20) / kPageSize;
  explicit Memory(Mode mode = Mode::Sandbox);
  void set_page_limit(uint32_t pages) { page_limit_ = pages; }
  uint32_t page_limit() const { return page_limit_; }

  // Makes [addr, addr+size) accessible in strict mode (contents zero unless written).
  void map(Addr addr, uint32_t size);
  bool is_mapped(Addr addr) const { return page(addr) != nullptr; }
  // Whether every byte of [addr, addr+size) may be executed (loaded or written code).
  bool holds_code(Addr addr, unsigned size) const;
  // Whether addr's page holds bytes of load().
  bool is_loaded(Addr addr) const;

  // Access of 1, 2, 4 or 8 bytes; false on a fault (nothing is written then).
  bool read(Addr addr, unsigned size, uint64_t& out) const {
    const Page* p = page(addr);
    const uint32_t off = addr & (kPageSize - 1);
    if (p && off + size <= kPageSize) [[likely]] {
      out = load_le(p->bytes.data() + off, size);
      return true;
    }
    return read_slow(addr, size, out);
  }
  bool write(Addr addr, unsigned size, uint64_t value) {
    Page* p = page(addr);
    uint32_t off = addr & (kPageSize - 1);
    if (p && off + size <= kPageSize) [[likely]] {
      store_le(p->bytes.data() + off, size, value);
      if (p->watched) [[unlikely]]
        note_write(addr, size);
      return true;
    }
    return write_slow(addr, size, value);
  }

  // Bulk access for laying out data and reading results; faults are not checked here.
  void write_block(Addr addr, std::span<const uint8_t> data);
  void read_block(Addr addr, std::span<uint8_t> out) const;
  // write_block of code: the bytes may be executed (the program image, --mem files).
  void load(Addr addr, std::span<const uint8_t> data);

  // A write into a 32-byte line holding decoded code is reported (code_writes()), so that
  // the predecode cache can drop instructions the program has overwritten and the timing
  // model snoop its code cache. By the line, not the page: the code cache holds only lines
  // from which instructions were fetched, so a write to data beside the code in its page
  // (a small program's) can hit neither. The line is the code cache's (a multiple of it
  // would do too, MachineConfig::line_bytes).
  static constexpr uint32_t kCodeLineBits = 5;
  void mark_decoded(Addr addr);
  struct CodeWrite {
    Addr addr;
    unsigned size;
  };
  std::span<const CodeWrite> code_writes() const { return code_writes_; }

  // A guard page reports the first write into it (guard_write()): the executor watches the
  // stack's growth with one. Sandbox mode only: in strict mode such a write faults anyway.
  void set_guard(Addr addr);
  void clear_guard(Addr addr);
  std::optional<Addr> guard_write() const { return guard_write_; }

  // A write faulted because the sandbox reached its page limit.
  bool out_of_pages() const { return out_of_pages_; }

  // A write reported something (a code write or a guard write) since clear_events().
  bool has_events() const { return has_events_; }
  void clear_events() {
    code_writes_.clear();
    guard_write_.reset();
    has_events_ = false;
  }

 private:
  enum class Code : uint8_t { None, Some, All };
  struct Page {
    std::array<uint8_t, kPageSize> bytes{};
    bool watched = false;     // writes call note_write (one of the three below holds)
    bool holds_code = false;  // decoded instructions: writes to their lines are code writes
    bool guard = false;
    bool loaded = false;                                // holds bytes of load()
    Code code = Code::None;                             // which bytes may be executed
    std::unique_ptr<std::bitset<kPageSize>> code_bits;  // for Code::Some
    // Bit i: line i holds decoded bytes (set with holds_code).
    std::bitset<(kPageSize >> kCodeLineBits)> decoded_lines;
    bool writes_decoded_line(Addr addr, unsigned size) const;
    void rewatch() { watched = holds_code || guard || code != Code::All; }
  };
  static constexpr uint32_t kL1Bits = 10;  // 1024 directories of 1024 pages
  using Directory = std::array<std::unique_ptr<Page>, 1u << kL1Bits>;

  // Fixed-size copies so that the compiler emits single loads and stores.
  static uint64_t load_le(const uint8_t* p, unsigned size) {
    switch (size) {
      case 1: return *p;
      case 2: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
      }
      case 4: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
      }
      default: {
        uint64_t v;
        std::memcpy(&v, p, 8);
        return v;
      }
    }
  }
  static void store_le(uint8_t* p, unsigned size, uint64_t v) {
    switch (size) {
      case 1: *p = static_cast<uint8_t>(v); break;
      case 2: {
        uint16_t w = static_cast<uint16_t>(v);
        std::memcpy(p, &w, 2);
        break;
      }
      case 4: {
        uint32_t w = static_cast<uint32_t>(v);
        std::memcpy(p, &w, 4);
        break;
      }
      default: std::memcpy(p, &v, 8); break;
    }
  }

  // A small direct-mapped cache of page pointers in front of the two-level table: a
  // texture loop touches a handful of pages. Pages are never freed, so entries stay valid.
  static constexpr uint32_t kTlbEntries = 64;
  struct TlbEntry {
    uint32_t page_number = 0xFFFFFFFF;  // no page has this number (addresses are 32-bit)
    Page* page = nullptr;
  };

  Page* page(Addr addr) const {
    const uint32_t number = addr >> kPageBits;
    TlbEntry& e = tlb_[number & (kTlbEntries - 1)];
    if (e.page_number == number) [[likely]]
      return e.page;
    return refill_tlb(addr);
  }
  // Kept out of line so that the fast paths stay small in the instruction handlers.
  [[gnu::noinline]] Page* refill_tlb(Addr addr) const;
  // A page made by map(), write_block() or set_guard() holds no code until the program
  // writes into it; one made by a write of the program is code at once.
  Page& page_for_write(Addr addr, Code fresh = Code::None);
  bool read_slow(Addr addr, unsigned size, uint64_t& out) const;
  bool write_slow(Addr addr, unsigned size, uint64_t value);
  // A write of [addr, addr+size), within one watched page.
  [[gnu::noinline]] void note_write(Addr addr, unsigned size);

  Mode mode_;
  std::array<std::unique_ptr<Directory>, 1u << (32 - kPageBits - kL1Bits)> dirs_;
  std::vector<CodeWrite> code_writes_;
  std::optional<Addr> guard_write_;
  bool has_events_ = false;
  uint32_t written_pages_ = 0;  // allocated by write_slow
  uint32_t page_limit_ = kDefaultPageLimit;
  bool out_of_pages_ = false;
  mutable std::array<TlbEntry, kTlbEntries> tlb_{};
};

}  // namespace p5
