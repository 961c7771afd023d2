// REP string instructions in the pipeline and the memory hierarchy (P5-TIMING.md 4.5, 9,
// 11): each iteration is a slot of its own, whose accesses meet the caches, the write
// buffers, the banks and the alignment rules when they happen; the slots' clocks add up
// to section 11's REP rule, the memory stalls on top.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "support/timing_harness.h"

namespace p5 {
namespace {

using test::data_machine;
using test::issue;
using test::stall;

constexpr int kTwice = 2;
constexpr int kRepeat = 1;

// The records of the instruction at `label` in run k, and the first record after them.
struct RepRecords {
  std::vector<IssueRecord> iterations;
  IssueRecord after;
};
RepRecords rep_records(const test::IssueTrace& t, int k, const std::string& label = "string") {
  const Addr a = t.addr(label);
  RepRecords out;
  for (const IssueRecord& r : t.run(k)) {
    if (r.insn->addr == a) {
      out.iterations.push_back(r);
    } else if (!out.iterations.empty()) {
      out.after = r;
      break;
    }
  }
  return out;
}

// A REP string instruction between NOPs: one-clock neighbours that shadow no prefix
// (7.2) and write no address register (6), with the strings at esi/edi.
std::string rep_snippet(const std::string& insn, unsigned count, Addr esi = 0x1000,
                        Addr edi = 0x2010, bool down = false) {
  return fmt::format(R"(
    start: {}
           mov ecx, {}
           mov esi, {}
           mov edi, {}
           xor eax, eax
           nop
           nop
    string: {}
           nop
           nop)",
                     down ? "std" : "cld", count, esi, edi, insn);
}

struct RepRule {
  const char* insn;
  unsigned base, per_iteration;
};
void PrintTo(const RepRule& r, std::ostream* os) { *os << r.insn; }

class RepClocks : public testing::TestWithParam<std::tuple<RepRule, unsigned>> {};

// P5-TIMING 11: REP STOS 10+n, REP MOVS 12+n, REP LODS 7+3n, REP(N)E SCAS 9+4n,
// REP(N)E CMPS 8+4n clocks. Each iteration is a slot: the first pays the base clocks and
// its own, each further one only its own, with no prefix decode, AGI or fetch (microcode).
// The strings are zeros and EAX is 0, so REPE SCAS and CMPS run all n iterations.
TEST_P(RepClocks, IterationsAddUpToTheRepRule) {
  const auto& [rule, n] = GetParam();
  const auto t = issue(rep_snippet(rule.insn, n), test::l1_machine(), kTwice);
  const RepRecords r = rep_records(t, kRepeat);
  ASSERT_EQ(r.iterations.size(), n);
  EXPECT_EQ(r.after.start - r.iterations.front().start, rule.base + rule.per_iteration * n);
  EXPECT_EQ(r.iterations.front().rep, RepPart::First);
  EXPECT_EQ(r.iterations.front().ex_clocks, rule.base + rule.per_iteration);
  // "+1 for REP decode unless shadowed" (and one for a 66h, 7.1)
  EXPECT_EQ(stall(r.iterations.front(), StallReason::Prefix),
            r.iterations.front().insn->decode_prefixes);
  for (size_t i = 1; i < r.iterations.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(r.iterations[i].rep, RepPart::Further);
    EXPECT_EQ(r.iterations[i].ex_clocks, rule.per_iteration);
    EXPECT_EQ(r.iterations[i].start, r.iterations[i - 1].start + r.iterations[i - 1].ex_clocks);
    EXPECT_EQ(r.iterations[i].stall_count, rule.per_iteration > 1 ? 1 : 0);  // multi_cycle only
  }
}

INSTANTIATE_TEST_SUITE_P(
    Rules, RepClocks,
    testing::Combine(testing::Values(RepRule{"rep stosd", 10, 1}, RepRule{"rep movsd", 12, 1},
                                     RepRule{"rep lodsd", 7, 3}, RepRule{"repe scasd", 9, 4},
                                     RepRule{"repe cmpsd", 8, 4}, RepRule{"rep stosb", 10, 1},
                                     RepRule{"rep movsw", 12, 1}),
                     testing::Values(1u, 5u, 40u)));

// P5-TIMING 11 with n = 0: a REP with ECX = 0 takes its base clocks, in one slot without
// accesses.
TEST(RepClocks, ZeroCountRepTakesTheBaseClocks) {
  for (const RepRule rule :
       {RepRule{"rep stosd", 10, 1}, RepRule{"rep movsd", 12, 1}, RepRule{"repe cmpsd", 8, 4}}) {
    SCOPED_TRACE(rule.insn);
    const auto t = issue(rep_snippet(rule.insn, 0), test::l1_machine(), kTwice);
    const RepRecords r = rep_records(t, kRepeat);
    ASSERT_EQ(r.iterations.size(), 1u);
    EXPECT_EQ(r.iterations[0].rep, RepPart::Empty);
    EXPECT_EQ(r.after.start - r.iterations[0].start, rule.base);
    EXPECT_EQ(t.pipeline->memory().counters().reads + t.pipeline->memory().counters().writes, 0u);
  }
}

// P5-TIMING 9.3, 9.4: a write miss goes to one of the two write buffers, which drain to the
// bus one write at a time in order (bus_write_clocks each). A REP STOSD to memory not in
// L1 misses on every iteration, so once both buffers are full each iteration waits for
// one: the fill is bus bound, an iteration every bus_write_clocks instead of every clock.
TEST(RepMemory, RepStosdToMemoryNotInL1IsBoundByTheWriteBuffers) {
  constexpr unsigned n = 64;
  const MachineConfig m = data_machine();
  const auto t = issue(rep_snippet("rep stosd", n, 0x100000, 0x100000), m);
  const RepRecords r = rep_records(t, 0);
  ASSERT_EQ(r.iterations.size(), n);
  const auto& c = t.pipeline->memory().counters();
  EXPECT_EQ(c.writes, n);
  EXPECT_EQ(c.write_misses, n);
  EXPECT_EQ(stall(r.iterations[0], StallReason::WriteBuffer), 0u);
  EXPECT_EQ(stall(r.iterations[1], StallReason::WriteBuffer), 0u);
  // The buffers fill in the first iterations (during the first one's base clocks the bus
  // drains a write); past them the bus sets the pace.
  for (size_t i = 8; i < n; ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(r.iterations[i].start - r.iterations[i - 1].start, m.bus_write_clocks);
    EXPECT_EQ(stall(r.iterations[i], StallReason::WriteBuffer), m.bus_write_clocks - 1u);
  }
  const Cycle clocks = r.after.start - r.iterations.front().start;
  EXPECT_GE(clocks, Cycle{m.bus_write_clocks} * (n - 2));

  // With every access an L1 hit the same REP takes 10+n (11).
  MachineConfig perfect = m;
  perfect.perfect_dcache = true;
  const auto p = issue(rep_snippet("rep stosd", n, 0x100000, 0x100000), perfect);
  const RepRecords rp = rep_records(p, 0);
  EXPECT_EQ(rp.after.start - rp.iterations.front().start, 10 + n);
  EXPECT_GT(clocks, 10 + n);
}

// P5-TIMING 9.1, 9.3, 9.7: a REP MOVSD copy from memory not in L1 fills a 32-byte line on
// the first read of each line, so its reads miss once per eight dwords; the writes, to
// lines not in L1 either, all miss (no write-allocate).
TEST(RepMemory, RepMovsdReadsMissL1OncePerLine) {
  constexpr unsigned n = 256;
  const auto t = issue(rep_snippet("rep movsd", n, 0x100000, 0x200000), data_machine());
  const RepRecords r = rep_records(t, 0);
  ASSERT_EQ(r.iterations.size(), n);
  const auto& c = t.pipeline->memory().counters();
  EXPECT_EQ(c.reads, n);
  EXPECT_EQ(c.read_misses, n * 4 / 32);
  EXPECT_EQ(c.writes, n);
  EXPECT_EQ(c.write_misses, n);
  for (size_t i = 0; i < n; ++i)
    EXPECT_EQ(stall(r.iterations[i], StallReason::Dcache) > 0, i % 8 == 0) << i;
}

// P5-TIMING 4.5: REP MOVS reads the next element while it writes the current one; when
// ESI + size - EDI is a multiple of 32 the two meet in one bank and each iteration pays a
// clock. With DF set the next element is at ESI - size.
TEST(RepBanks, RepMovsPaysABankClockWhenTheNextReadMeetsTheWrite) {
  constexpr unsigned n = 16;
  struct Case {
    Addr esi, edi;
    bool down, conflict;
  };
  for (const Case k : {Case{0x1ffc, 0x2000, false, true}, Case{0x201c, 0x2000, false, true},
                       Case{0x2004, 0x2000, false, false}, Case{0x1000, 0x2000, false, false},
                       Case{0x2004, 0x2000, true, true}, Case{0x1ffc, 0x2000, true, false}}) {
    SCOPED_TRACE(fmt::format("esi {:#x} edi {:#x} {}", k.esi, k.edi, k.down ? "down" : "up"));
    const auto t =
        issue(rep_snippet("rep movsd", n, k.esi, k.edi, k.down), test::l1_machine(), kTwice);
    const RepRecords r = rep_records(t, kRepeat);
    ASSERT_EQ(r.iterations.size(), n);
    for (const IssueRecord& it : r.iterations)
      EXPECT_EQ(stall(it, StallReason::Bank), k.conflict ? 1u : 0u);
    EXPECT_EQ(r.after.start - r.iterations.front().start, 12 + n + (k.conflict ? n : 0));
  }
}

// P5-TIMING 4.5: REP CMPS reads both strings together and pays a bank clock per iteration
// when ESI and EDI have equal bits 2-4.
TEST(RepBanks, RepCmpsPaysABankClockWhenEsiAndEdiShareABank) {
  constexpr unsigned n = 8;
  for (const auto& [esi, conflict] :
       {std::pair{Addr{0x1000}, true}, std::pair{Addr{0x1004}, false}}) {
    SCOPED_TRACE(esi);
    const auto t = issue(rep_snippet("repe cmpsd", n, esi, 0x2000), test::l1_machine(), kTwice);
    const RepRecords r = rep_records(t, kRepeat);
    ASSERT_EQ(r.iterations.size(), n);
    EXPECT_EQ(r.after.start - r.iterations.front().start, 8 + 4 * n + (conflict ? n : 0));
  }
}

// P5-TIMING 9.8: a dword off its 4-byte alignment costs 3 clocks; a misaligned REP MOVSD
// pays it for the read and the write of every iteration.
TEST(RepMemory, MisalignedRepMovsdPaysForEveryAccess) {
  constexpr unsigned n = 10;
  const MachineConfig m = test::l1_machine();
  const auto t = issue(rep_snippet("rep movsd", n, 0x1001, 0x2001), m, kTwice);
  const RepRecords r = rep_records(t, kRepeat);
  ASSERT_EQ(r.iterations.size(), n);
  for (const IssueRecord& it : r.iterations)
    EXPECT_EQ(stall(it, StallReason::Misaligned), 2u * m.misaligned_clocks);
  EXPECT_EQ(r.after.start - r.iterations.front().start, 12 + n + 2 * m.misaligned_clocks * n);

  const auto aligned = issue(rep_snippet("rep movsd", n, 0x1000, 0x2008), m, kTwice);
  const RepRecords a = rep_records(aligned, kRepeat);
  EXPECT_EQ(a.after.start - a.iterations.front().start, 12 + n);
}

// P5-TIMING 6, 8: the further iterations compute no address in D2 and look nothing up in
// the BTB, so an instruction right after the REP sees the state its first iteration left:
// EDI written by the REP is an AGI for the next address that uses it (6.1).
TEST(RepClocks, TheInstructionAfterARepSeesItsWritesAsTheLastSlots) {
  const auto t = issue(R"(
    start: mov ecx, 4
           mov edi, 0x2000
           nop
           nop
    string: rep stosd
           mov eax, [edi])",
                       test::l1_machine(), kTwice);
  const RepRecords r = rep_records(t, kRepeat);
  ASSERT_EQ(r.iterations.size(), 4u);
  for (size_t i = 1; i < r.iterations.size(); ++i) EXPECT_EQ(r.iterations[i].stall_count, 0) << i;
  EXPECT_EQ(stall(r.after, StallReason::Agi), 1u);
}

}  // namespace
}  // namespace p5
