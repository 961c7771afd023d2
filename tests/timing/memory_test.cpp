// The memory hierarchy (P5-TIMING.md 4.3-4.5, 9, 10) with the p54c-120 profile's figures.
// Cache rules are pinned on CacheTags and MemoryHierarchy directly, where each access's
// clocks are visible; issue-timing rules (banks, misalignment, code cache, self-modifying
// code) through snippets in the pipeline. Every rule is checked both ways.
#include <gtest/gtest.h>

#include "support/timing_harness.h"
#include "timing/cache_tags.h"
#include "timing/memory_hierarchy.h"

namespace p5 {
namespace {

using test::code_machine;
using test::data_machine;
using test::issue;
using test::stall;

constexpr int kTwice = 2;
constexpr int kRepeat = 1;
constexpr Addr kData = 0x100000;
constexpr Addr kWay = 4096;  // L1 lines this far apart share a set (9.2)

MemAccess rd(Addr a, uint8_t size = 1) { return {a, size, false}; }
MemAccess wr(Addr a, uint8_t size = 1) { return {a, size, true}; }

// Accesses issued one after another: each starts the clock after the previous one ended.
struct Accesses {
  explicit Accesses(const MachineConfig& m = data_machine()) : mem(m), cfg(m) {}
  MemoryHierarchy::DataCost at(const MemAccess& a, Cycle t) {
    const auto c = mem.data_access(a, t, false);
    now = t + 1 + c.dcache + c.write_buffer + c.misaligned;
    return c;
  }
  MemoryHierarchy::DataCost next(const MemAccess& a) { return at(a, now); }
  MemoryHierarchy mem;
  MachineConfig cfg;
  Cycle now = 0;
};

// --- Set mapping and LRU (9.1, 9.2) -------------------------------------------------------

// P5-TIMING 9.2: lines 4096 apart share one of the 128 sets; the 2 ways hold two of them
// and a third evicts the least recently used. Lines 32 bytes apart are in different sets.
TEST(L1Sets, ThirdLineOfASetEvictsTheLeastRecentlyUsed) {
  CacheTags c(8192, 2, 32);
  EXPECT_EQ(c.set_of(kData), c.set_of(kData + kWay));
  EXPECT_NE(c.set_of(kData), c.set_of(kData + 32));
  EXPECT_EQ(c.set_of(kData + 31), c.set_of(kData));
  EXPECT_FALSE(c.fill(kData).has_value());
  EXPECT_FALSE(c.fill(kData + kWay).has_value());
  EXPECT_FALSE(c.fill(kData + 32).has_value());  // another set: nothing leaves
  const auto evicted = c.fill(kData + 2 * kWay);
  ASSERT_TRUE(evicted.has_value());
  EXPECT_EQ(evicted->line, kData);
  EXPECT_FALSE(c.contains(kData));
  EXPECT_TRUE(c.contains(kData + kWay));
  EXPECT_TRUE(c.contains(kData + 32));
}

// P5-TIMING 9.1 (LRU): touching the older line makes the other one the victim.
TEST(L1Sets, TouchingALineProtectsItFromEviction) {
  CacheTags c(8192, 2, 32);
  c.fill(kData);
  c.fill(kData + kWay);
  EXPECT_TRUE(c.access(kData + 5, false));
  const auto evicted = c.fill(kData + 2 * kWay);
  ASSERT_TRUE(evicted.has_value());
  EXPECT_EQ(evicted->line, kData + kWay);
  EXPECT_TRUE(c.contains(kData));
}

// P5-TIMING 9.1, 9.2 through the hierarchy: after A, B, C of one set, A has left L1 (a
// read of it misses, and fills from L2) and B is still in; if A was read between B and C,
// B is the one that left.
TEST(L1Sets, ReadsFollowLruThroughTheHierarchy) {
  for (bool touch : {false, true}) {
    Accesses m;
    m.next(rd(kData));
    m.next(rd(kData + kWay));
    if (touch) {
      EXPECT_EQ(m.next(rd(kData)).dcache, 0);
    }
    m.next(rd(kData + 2 * kWay));
    const Addr kept = touch ? kData : kData + kWay;
    const Addr left = touch ? kData + kWay : kData;
    const auto hit = m.next(rd(kept));
    EXPECT_TRUE(hit.l1_hit) << "touched " << touch;
    EXPECT_EQ(hit.dcache, 0) << "touched " << touch;
    const auto miss = m.next(rd(left));
    EXPECT_FALSE(miss.l1_hit) << "touched " << touch;
    EXPECT_EQ(miss.dcache, m.cfg.l2_fill_clocks) << "touched " << touch;
  }
}

// --- Write-back (9.1) ----------------------------------------------------------------------

// P5-TIMING 9.1 (write-back): evicting a dirty line writes it back, which holds the bus:
// the next read miss waits for it. A clean line leaves for nothing.
TEST(L1WriteBack, DirtyEvictionCostsBusTimeCleanDoesNot) {
  for (bool dirty : {false, true}) {
    Accesses m;
    m.next(rd(kData));
    if (dirty) {
      EXPECT_EQ(m.next(wr(kData)).write_buffer, 0);  // a hit: no buffer used
    }
    m.next(rd(kData + kWay));
    const auto evicting = m.next(rd(kData + 2 * kWay));
    EXPECT_EQ(evicting.dcache, m.cfg.ram_fill_clocks);  // the write-back follows the fill
    EXPECT_EQ(m.mem.counters().writebacks, dirty ? 1u : 0u);
    // Another set, the clock after the fill: the bus is busy with the write-back, if any.
    const auto after = m.next(rd(kData + 64));
    EXPECT_EQ(after.dcache, m.cfg.ram_fill_clocks + (dirty ? m.cfg.writeback_clocks - 1 : 0))
        << "dirty " << dirty;
  }
}

// --- No write-allocate (9.3) ---------------------------------------------------------------

// P5-TIMING 9.3: a write miss goes to the bus and leaves the line out of L1: a read of it
// then misses. A write hit keeps the line, and the read hits.
TEST(L1NoWriteAllocate, WriteMissLeavesTheLineOut) {
  Accesses m;
  const auto w = m.next(wr(kData + 4, 4));
  EXPECT_FALSE(w.l1_hit);
  EXPECT_EQ(m.mem.counters().write_misses, 1u);
  m.now += m.cfg.bus_write_clocks;  // the buffer has drained
  const auto r = m.next(rd(kData + 4, 4));
  EXPECT_FALSE(r.l1_hit);
  EXPECT_EQ(r.dcache, m.cfg.ram_fill_clocks);
  // Now the line is in: a write hits and stays in L1, and a read after it hits.
  const auto w2 = m.next(wr(kData + 8, 4));
  EXPECT_TRUE(w2.l1_hit);
  EXPECT_EQ(m.mem.counters().write_misses, 1u);
  EXPECT_TRUE(m.next(rd(kData + 8, 4)).l1_hit);
}

// --- Write buffers (9.4) -------------------------------------------------------------------

// P5-TIMING 9.4: two write buffers: two write misses back to back go to the buffers
// without a stall; a third waits for the first buffer to drain (bus_write_clocks after
// it filled). Once the first has drained, the third does not wait.
TEST(WriteBuffers, ThirdBackToBackWriteMissWaitsForABuffer) {
  for (Cycle third : {Cycle{2}, Cycle{8}}) {
    Accesses m;
    EXPECT_EQ(m.at(wr(kData), 0).write_buffer, 0);
    EXPECT_EQ(m.at(wr(kData + 64), 1).write_buffer, 0);
    const auto c = m.at(wr(kData + 128), third);
    EXPECT_FALSE(c.l1_hit);
    EXPECT_EQ(c.write_buffer, third < m.cfg.bus_write_clocks ? m.cfg.bus_write_clocks - third : 0)
        << "third at " << third;
    EXPECT_EQ(c.dcache, 0);
  }
}

// The same through the pipeline: the third of three write misses carries the stall, with
// reason write_buffer; two alone do not stall. (First run: nothing pairs after a
// multi-byte instruction, 3.13, so the writes issue one a clock.)
TEST(WriteBuffers, ThirdWriteMissStallsInThePipeline) {
  const auto three = issue(R"(
    start: mov [0x100000], eax
           mov [0x100040], eax
           mov [0x100080], eax)",
                           data_machine());
  const auto r = three.run(0);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(stall(r[0], StallReason::WriteBuffer), 0u);
  EXPECT_EQ(stall(r[1], StallReason::WriteBuffer), 0u);
  EXPECT_EQ(r[2].start, 2u);
  // Buffer 1 took the first write at clock 0 and drains bus_write_clocks later.
  const uint32_t wait = data_machine().bus_write_clocks - 2u;
  EXPECT_EQ(stall(r[2], StallReason::WriteBuffer), wait);
  EXPECT_EQ(r[2].ex_clocks, 1 + wait);
  EXPECT_EQ(r[2].stall_clocks(), wait);

  const auto two = issue(R"(
    start: mov [0x100000], eax
           mov [0x100040], eax
           mov ebx, 1)",
                         data_machine());
  EXPECT_EQ(two.stall_cycles(), 0u);
  EXPECT_EQ(two.pipeline->now(), 3u);
}

// P5-TIMING 9.4: no write to a line in L1 while a write buffer is occupied: a write hit
// right after a write miss waits until the buffer has drained; later, it does not.
TEST(WriteBuffers, WriteHitBehindAMissWaits) {
  for (Cycle hit : {Cycle{1}, Cycle{8}}) {
    Accesses m;
    m.next(rd(kData + 256));  // the line to hit
    const Cycle miss_at = m.now;
    EXPECT_EQ(m.at(wr(kData), miss_at).write_buffer, 0);
    const auto c = m.at(wr(kData + 256), miss_at + hit);
    EXPECT_TRUE(c.l1_hit);
    EXPECT_EQ(c.write_buffer, hit < m.cfg.bus_write_clocks ? m.cfg.bus_write_clocks - hit : 0)
        << "hit " << hit << " clocks after the miss";
  }
  Accesses m;  // nothing buffered: a write hit is free
  m.next(rd(kData + 256));
  EXPECT_EQ(m.next(wr(kData + 256)).write_buffer, 0);
}

// P5-TIMING 9.4: a read miss does not pass the buffered writes: its fill starts when the
// buffers are empty. A read hit does not wait for them.
TEST(WriteBuffers, ReadMissWaitsForTheBuffersToDrain) {
  Accesses alone;
  EXPECT_EQ(alone.at(rd(kData + 256), 1).dcache, alone.cfg.ram_fill_clocks);

  Accesses m;
  m.at(wr(kData), 0);  // drains at clock 8
  const auto miss = m.at(rd(kData + 256), 1);
  EXPECT_EQ(miss.dcache, m.cfg.bus_write_clocks - 1 + m.cfg.ram_fill_clocks);
  EXPECT_EQ(miss.write_buffer, 0);

  const Cycle t = m.now;
  m.at(wr(kData + 64), t);
  EXPECT_EQ(m.at(rd(kData + 260), t + 1).dcache, 0);  // a hit
}

// --- Fill latency (9.7, seed section 20) ---------------------------------------------------

// A line read for the first time comes from RAM (ram_fill_clocks); once it has left L1
// it still sits in L2 and the next fill costs l2_fill_clocks.
TEST(LineFill, SecondPassFillsFromL2FirstFromRam) {
  Accesses m;
  const Addr lines[] = {kData, kData + kWay, kData + 2 * kWay};
  for (Addr a : lines) EXPECT_EQ(m.next(rd(a)).dcache, m.cfg.ram_fill_clocks);
  EXPECT_EQ(m.mem.counters().l2_misses, 3u);
  // kData left L1 (third line of its set) but not L2 (256 KiB): second pass.
  const auto again = m.next(rd(kData));
  EXPECT_FALSE(again.l1_hit);
  EXPECT_EQ(again.dcache, m.cfg.l2_fill_clocks);
  EXPECT_EQ(m.mem.counters().l2_hits, 1u);
  // A line 256 KiB away shares kData's L2 line (direct mapped) and pushes it to RAM.
  m.next(rd(kData + m.cfg.l2_bytes));
  m.next(rd(kData + kWay));
  m.next(rd(kData + 2 * kWay));
  EXPECT_EQ(m.next(rd(kData)).dcache, m.cfg.ram_fill_clocks);
}

// --- Bank conflicts (4.3, 4.4) -------------------------------------------------------------

constexpr const char* kBankPair = R"(
    start: mov esi, 0x100000
           mov eax, 1
           mov ebx, 2
           mov ecx, 3
           mov [esi], eax
           mov [esi+%d], ebx)";

test::IssueTrace bank_pair(int displacement, const MachineConfig& m) {
  char text[512];
  std::snprintf(text, sizeof text, kBankPair, displacement);
  return issue(text, m, kTwice);
}

const StallEntry* find_stall(const IssueRecord& r, StallReason reason) {
  for (int i = 0; i < r.stall_count; ++i)
    if (r.stalls[static_cast<size_t>(i)].reason == reason) return &r.stalls[static_cast<size_t>(i)];
  return nullptr;
}

// P5-TIMING 4.4: U and V accessing the same bank (equal address bits 2-4) cost V a
// clock, writes included: +32000 conflicts, +32004 does not. With all data in L1
// (--perfect-dcache) as with the real cache (where both writes miss: 9.3) the banks apply.
TEST(BankConflict, EqualBits2To4CostOneClock) {
  for (const MachineConfig& m : {test::l1_machine(), data_machine()}) {
    const auto conflict = bank_pair(32000, m).run(kRepeat);
    ASSERT_EQ(conflict.size(), 6u);
    ASSERT_EQ(conflict[5].pipe, Pipe::V);
    EXPECT_EQ(stall(conflict[4], StallReason::Bank), 1u);
    const StallEntry* bank = find_stall(conflict[4], StallReason::Bank);
    ASSERT_NE(bank, nullptr);
    EXPECT_EQ(bank->culprit, conflict[5].insn);  // V waits
    const auto clear = bank_pair(32004, m).run(kRepeat);
    ASSERT_EQ(clear[5].pipe, Pipe::V);
    EXPECT_EQ(stall(clear[4], StallReason::Bank), 0u);
    EXPECT_EQ(conflict[4].ex_clocks, clear[4].ex_clocks + 1);
  }
  // All in L1: 2 clocks against 1.
  EXPECT_EQ(bank_pair(32000, test::l1_machine()).run(kRepeat)[4].ex_clocks, 2);
  EXPECT_EQ(bank_pair(32004, test::l1_machine()).run(kRepeat)[4].ex_clocks, 1);
}

// P5-TIMING 4.4: bits 2-4 alone decide. 32 bytes apart is the same bank of another line
// (only bit 5 differs) and conflicts; one dword more or less does not.
TEST(BankConflict, OnlyBits2To4Decide) {
  for (int apart : {32, 64, 96, 0x7D00}) {
    const auto r = bank_pair(apart, test::l1_machine()).run(kRepeat);
    ASSERT_EQ(r[5].pipe, Pipe::V) << apart;
    EXPECT_EQ(stall(r[4], StallReason::Bank), 1u) << apart << " bytes apart";
  }
  for (int apart : {4, 28, 36, 0x7D04}) {
    const auto r = bank_pair(apart, test::l1_machine()).run(kRepeat);
    ASSERT_EQ(r[5].pipe, Pipe::V) << apart;
    EXPECT_EQ(stall(r[4], StallReason::Bank), 0u) << apart << " bytes apart";
  }
}

// P5-TIMING 4.3 (b): two accesses to the same dword are a bank conflict too.
TEST(BankConflict, SameDwordConflicts) {
  for (int d : {1, 4}) {
    char text[256];
    std::snprintf(text, sizeof text, R"(
      start: mov esi, 0x100000
             mov eax, 1
             mov ebx, 2
             mov ecx, 3
             mov al, [esi]
             mov bl, [esi+%d])",
                  d);
    const auto r = issue(text, test::l1_machine(), kTwice).run(kRepeat);
    ASSERT_EQ(r[5].pipe, Pipe::V);
    EXPECT_EQ(stall(r[4], StallReason::Bank), d == 1 ? 1u : 0u) << "+" << d;
  }
}

// --- Misalignment (9.8) --------------------------------------------------------------------

// P5-TIMING 9.8: a dword off 4, a word crossing a dword (addr % 4 == 3) and a qword off
// 8 cost 3 clocks; the aligned ones, a word at addr % 4 == 1 or 2, and bytes do not.
// Also with --perfect-dcache.
TEST(Misalignment, ThreeClocksOutsideTheNaturalAlignment) {
  struct Case {
    Addr addr;
    uint8_t size;
    bool misaligned;
  };
  const Case cases[] = {{3, 4, true},  {4, 4, false}, {3, 2, true},  {2, 2, false},
                        {1, 2, false}, {4, 8, true},  {8, 8, false}, {3, 1, false}};
  for (bool perfect : {false, true}) {
    MachineConfig cfg = data_machine();
    cfg.perfect_dcache = perfect;
    for (const Case& k : cases) {
      Accesses m(cfg);
      m.next(rd(kData, 4));  // the line is in L1
      const auto c = m.next(rd(kData + k.addr, k.size));
      EXPECT_EQ(c.misaligned, k.misaligned ? 3 : 0) << k.size << " bytes at " << k.addr;
      EXPECT_EQ(c.dcache, 0);
    }
  }
}

// The same in the pipeline: mov eax,[esi+3] carries a 3-clock misaligned stall, [esi+4]
// none.
TEST(Misalignment, StallsTheInstructionInThePipeline) {
  for (int d : {3, 4}) {
    char text[256];
    std::snprintf(text, sizeof text, R"(
      start: mov esi, 0x100000
             nop
             mov eax, [esi+%d])",
                  d);
    const auto r = issue(text, test::l1_machine(), kTwice).run(kRepeat);
    ASSERT_EQ(r.size(), 3u);
    EXPECT_EQ(stall(r[2], StallReason::Misaligned), d == 3 ? 3u : 0u);
    EXPECT_EQ(r[2].ex_clocks, d == 3 ? 4 : 1);
  }
}

// --- --perfect-dcache ----------------------------------------------------------------------

// Every access hits and writes drain at once: no fill, no buffer stall, no write-back.
TEST(PerfectDcache, NoMissesAndFreeWrites) {
  Accesses m(test::l1_machine());
  for (Addr a : {kData, kData + kWay, kData + 2 * kWay, kData}) {
    const auto c = m.next(rd(a));
    EXPECT_TRUE(c.l1_hit);
    EXPECT_EQ(c.dcache, 0);
  }
  for (int i = 0; i < 4; ++i) EXPECT_EQ(m.at(wr(kData + 0x10000 + 64 * i), i).write_buffer, 0);
  EXPECT_EQ(m.mem.counters().read_misses, 0u);
  EXPECT_EQ(m.mem.counters().write_misses, 0u);
}

// --- Code cache (10.1, 10.6, 3.13) ---------------------------------------------------------

// P5-TIMING 10.6: the first execution of a code line waits for its fill (stall reason
// icache, from RAM the first time); the second run finds it in the code cache. With
// --perfect-icache there is no fill.
TEST(CodeCache, FirstExecutionOfALineCostsAFill) {
  const char* text = R"(
    start: mov eax, 1
           mov ebx, 2)";
  const auto t = issue(text, code_machine(), kTwice);
  const auto first = t.run(0);
  EXPECT_EQ(stall(first[0], StallReason::Icache), p54c().ram_fill_clocks);
  EXPECT_EQ(first[0].stalls[0].culprit, first[0].insn);
  EXPECT_EQ(stall(first[1], StallReason::Icache), 0u);  // same line
  for (const IssueRecord& r : t.run(kRepeat)) EXPECT_EQ(stall(r, StallReason::Icache), 0u);
  EXPECT_EQ(issue(text, test::l1_machine()).stall_cycles(), 0u);
}

// Three code lines of one set (4096 apart), A, B and C: running C evicts A, which loses
// its instruction-length marks with its line, so on the second run A's instructions pair
// as on a first execution (3.13: nothing after a multi-byte instruction) and A is
// fetched again, from L2. Without C, A stays and its pair forms.
std::string three_lines(bool with_c) {
  std::string s = R"(
    start: jmp a
           times 0x1020-($-$$) int3
    a:     mov eax, 1
           mov ebx, 2
           jmp b
           times 0x2020-($-$$) int3
    b:     mov ecx, 3)";
  s += with_c ? R"(
           jmp c
           times 0x3020-($-$$) int3
    c:     mov edx, 4)"
              : "";
  return s;
}

TEST(CodeCache, EvictedLineLosesItsPairingMarks) {
  for (bool with_c : {false, true}) {
    const auto t = issue(three_lines(with_c), code_machine(), kTwice);
    const auto a = t.at("a");
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(a[0].verdict.rule, PairRule::FirstExecution);
    EXPECT_EQ(a[1].verdict.rule, with_c ? PairRule::FirstExecution : PairRule::Paired)
        << "with c " << with_c;
    EXPECT_EQ(stall(a[1], StallReason::Icache), with_c ? p54c().l2_fill_clocks : 0u);
  }
}

// --- Self-modifying code (10.4, 10.5) ------------------------------------------------------

// P5-TIMING 10.4, 10.5: a write into a line held by the code cache invalidates it; the
// next execution of that line pays smc_clocks and the fill (from L2). A write elsewhere,
// or into code never fetched, leaves the code cache alone.
std::string patch(const char* target) {
  return std::string(R"(
    start: jmp p
           times 0x40-($-$$) int3
    p:     mov eax, 1
           jmp w
           times 0x80-($-$$) int3
    w:     mov byte [)") +
         target + R"(], 2
           jmp done
           times 0xc0-($-$$) int3
    cold:  mov eax, 5
    done:)";
}

TEST(SelfModifyingCode, WriteIntoCachedCodeCostsSmcAndAFill) {
  const MachineConfig m = code_machine();
  const auto written = issue(patch("p+1"), m, kTwice);
  const auto p = written.at("p");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(stall(p[1], StallReason::Smc), m.smc_clocks);
  EXPECT_EQ(stall(p[1], StallReason::Icache), m.l2_fill_clocks);
  EXPECT_EQ(written.pipeline->memory().counters().code_writes, 2u);  // once a run
  uint64_t imm = 0;
  ASSERT_TRUE(written.executor().memory().read(written.addr("p") + 1, 1, imm));
  EXPECT_EQ(imm, 2u);

  for (const char* elsewhere : {"0x100000", "cold+1"}) {
    const auto t = issue(patch(elsewhere), m, kTwice);
    const auto q = t.at("p");
    EXPECT_EQ(stall(q[1], StallReason::Smc), 0u) << elsewhere;
    EXPECT_EQ(stall(q[1], StallReason::Icache), 0u) << elsewhere;
    EXPECT_EQ(t.pipeline->memory().counters().code_writes, 0u) << elsewhere;
  }
}

// A loop that patches code it has executed, as a self-modifying mapper does once per
// triangle, four bytes at a time: only the first write into each line invalidates it, so
// the slot after that write is a replay of the loop's steady state. Every slot must still
// start where the previous one ended plus its front stalls.
TEST(SelfModifyingCode, PatchingLoopKeepsTheClockConsistent) {
  const auto t = issue(R"(
    start: mov ecx, 64
           mov edi, body
           align 32
    body:  times 256 nop
    top:   mov byte [edi], 0x90
           add edi, 4
           dec ecx
           jnz top)",
                       code_machine(), kTwice);
  Cycle end = 0;
  for (const IssueRecord& r : t.records) {
    ASSERT_NE(r.insn, nullptr);
    if (r.pipe == Pipe::V) continue;
    uint32_t front = 0;
    for (StallReason s : {StallReason::Mispredict, StallReason::Misapplied, StallReason::Agi,
                          StallReason::Prefix, StallReason::Icache, StallReason::Smc})
      front += stall(r, s);
    EXPECT_EQ(r.start, end + front) << r.insn->text;
    end = r.start + r.ex_clocks;
  }
  EXPECT_EQ(end, t.pipeline->now());
  EXPECT_EQ(t.pipeline->memory().counters().code_writes, 16u);  // 8 lines, twice
}

}  // namespace
}  // namespace p5
