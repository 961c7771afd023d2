// The `; RUN:` / `; CHECK:` lines of `p5sim check`: parsing, operators, tolerances and
// the values --update writes.
#include "report/checks.h"

#include <gtest/gtest.h>

#include "report/json_report.h"

namespace p5 {
namespace {

std::vector<RunBlock> parsed(const std::string& text) {
  const ParsedChecks r = parse_checks("x.asm", text);
  for (const Diag& d : r.errors) ADD_FAILURE() << d.format();
  return r.blocks;
}

// The first error for a malformed source, as "line: message".
std::string error_of(const std::string& text) {
  const ParsedChecks r = parse_checks("x.asm", text);
  if (r.errors.empty()) return "no error";
  return std::to_string(r.errors[0].line) + ": " + r.errors[0].message;
}

// The warnings, as "line: message" each.
std::vector<std::string> warnings_of(const std::string& text) {
  std::vector<std::string> out;
  for (const Diag& d : parse_checks("x.asm", text).warnings)
    out.push_back(std::to_string(d.line) + ": " + d.message);
  return out;
}

// The check of a one-CHECK source under "; RUN: analyze".
Check check_of(const std::string& check_line) {
  const auto blocks = parsed("; RUN: analyze\n" + check_line + "\n");
  if (blocks.size() != 1 || blocks[0].checks.size() != 1) {
    ADD_FAILURE() << "no check in " << check_line;
    return {};
  }
  return blocks[0].checks[0];
}

Check check(CheckOp op, double expected, double tol = 0) {
  Check c;
  c.op = op;
  c.expected_number = expected;
  c.expected_text = format_number(expected, 0, 0);
  c.tolerance = tol;
  if (tol != 0) c.tolerance_text = format_number(tol, 0, 0);
  return c;
}

TEST(CheckLines, ChecksBelongToTheRunLineAboveThem) {
  const auto blocks = parsed("; header\n"
                             "; RUN: analyze --iterations 20\n"
                             "; CHECK: summary.ticks_per_iteration == 4 +- 0.5\n"
                             "mov eax, 1\n"
                             "  ; RUN: render --scene \"my scene.obj\"\n"
                             "; CHECK: workload.mismatched_pixels <= 0\n"
                             "; CHECK: parameters.mode == loop\n");
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].line, 2);
  EXPECT_EQ(blocks[0].args, (std::vector<std::string>{"analyze", "--iterations", "20"}));
  ASSERT_EQ(blocks[0].checks.size(), 1u);
  const Check& c = blocks[0].checks[0];
  EXPECT_EQ(c.line, 3);
  EXPECT_EQ(c.path, "summary.ticks_per_iteration");
  EXPECT_EQ(c.op, CheckOp::Equal);
  EXPECT_EQ(c.expected_number, 4.0);
  EXPECT_EQ(c.tolerance, 0.5);
  EXPECT_EQ(c.value_column, std::string("; CHECK: summary.ticks_per_iteration == ").size());
  EXPECT_EQ(blocks[1].args, (std::vector<std::string>{"render", "--scene", "my scene.obj"}));
  ASSERT_EQ(blocks[1].checks.size(), 2u);
  EXPECT_EQ(blocks[1].checks[0].op, CheckOp::AtMost);
  EXPECT_FALSE(blocks[1].checks[1].expected_number.has_value());
  EXPECT_EQ(blocks[1].checks[1].expected_text, "loop");
}

TEST(CheckLines, MalformedLinesAreErrorsWithTheirLine) {
  const std::string run = "; RUN: analyze\n";
  EXPECT_EQ(error_of("; CHECK: a == 1\n"), "1: CHECK before any RUN line");
  EXPECT_EQ(error_of(run + "; CHECK: a ==\n"), "2: malformed CHECK line");
  EXPECT_EQ(error_of(run + "; CHECK: a == 1 +-\n"), "2: malformed CHECK line");
  EXPECT_EQ(error_of(run + "; CHECK: a == 1 plus 2\n"), "2: malformed CHECK line");
  EXPECT_EQ(error_of(run + "; CHECK: a =~ 1\n"), "2: unknown operator '=~'");
  EXPECT_EQ(error_of(run + "; CHECK: a = 1\n"), "2: unknown operator '='");
  EXPECT_EQ(error_of(run + "; CHECK: a == 4x\n"), "2: '4x' is not a number");
  EXPECT_EQ(error_of(run + "; CHECK: a <= loop\n"),
            "2: 'loop' is not a number: <, <=, > and >= compare numbers");
  EXPECT_EQ(error_of(run + "; CHECK: a > \"4\"\n"),
            "2: '\"4\"' is not a number: <, <=, > and >= compare numbers");
  EXPECT_EQ(error_of(run + "; CHECK: a == \"dec ecx\n"), "2: unterminated quote in the CHECK line");
  EXPECT_EQ(error_of(run + "; CHECK: a == \"dec\"ecx\n"),
            "2: a blank must follow the closing quote of \"dec\"");
  EXPECT_EQ(error_of(run + "; CHECK: a == \"4\" +- 1\n"),
            "2: a tolerance needs a number to compare");
  EXPECT_EQ(error_of(run + "; CHECK: a == 1 +- -1\n"), "2: tolerance '-1' is not a number >= 0");
  EXPECT_EQ(error_of(run + "; CHECK: a == loop +- 1\n"),
            "2: a tolerance needs a number to compare");
  EXPECT_EQ(error_of("; RUN: run\n"), "1: a RUN line starts with 'analyze' or 'render'");
  EXPECT_EQ(error_of("; RUN: analyze \"open\n"), "1: unterminated quote in the RUN line");
  EXPECT_EQ(error_of(run + "; CHECK: a == 1\n"), "no error");
}

TEST(CheckLines, EveryMalformedLineIsReported) {
  const ParsedChecks r =
      parse_checks("x.asm", "; RUN: analyze\n; CHECK: a =~ 1\n; CHECK: b == 1\n; CHECK: c ==\n");
  ASSERT_EQ(r.errors.size(), 2u);
  EXPECT_EQ(r.errors[0].line, 2);
  EXPECT_EQ(r.errors[1].line, 4);
}

TEST(CheckLines, CrlfLineEndsAndAUtf8BomAreAccepted) {
  const auto crlf = parsed(
      "; RUN: analyze --perfect-dcache\r\n; CHECK: a == 4 +- 0.01\r\n; CHECK: b == loop\r\n");
  ASSERT_EQ(crlf.size(), 1u);
  EXPECT_EQ(crlf[0].args, (std::vector<std::string>{"analyze", "--perfect-dcache"}));
  ASSERT_EQ(crlf[0].checks.size(), 2u);
  EXPECT_EQ(crlf[0].checks[0].tolerance, 0.01);
  EXPECT_EQ(crlf[0].checks[1].expected_string, "loop");
  const auto bom = parsed("\xEF\xBB\xBF; RUN: analyze\n; CHECK: a == 3\n");
  ASSERT_EQ(bom.size(), 1u);
  EXPECT_EQ(bom[0].checks.size(), 1u);
}

TEST(CheckLines, AUtf16FileIsAnError) {
  EXPECT_EQ(error_of(std::string("\xFF\xFE;\0 \0R\0", 8)),
            "1: the file is UTF-16: p5sim and NASM read ASCII or UTF-8");
}

TEST(CheckLines, MessagesEscapeControlCharacters) {
  EXPECT_EQ(error_of("; RUN: analyze\n; CHECK: a == 1 +- 0.01\x1b\n"),
            "2: tolerance '0.01\\x1b' is not a number >= 0");
  EXPECT_EQ(error_of("; RUN: analyze\n; CHECK: a == 4\x0c\n"), "2: '4\\x0c' is not a number");
  EXPECT_EQ(printable("a\rb\tc\x7f"), "a\\rb\\tc\\x7f");
}

TEST(CheckLines, TicksOnlyInARunLineIsAnError) {
  EXPECT_EQ(error_of("; RUN: analyze --ticks-only\n; CHECK: a == 1\n"),
            "1: --ticks-only in a RUN line: the run would print a bare number, not the JSON report "
            "that the "
            "CHECK lines read");
}

TEST(CheckLines, ASemicolonWithoutABlankStillMakesACheckLine) {
  const auto blocks = parsed(";RUN: analyze\n;CHECK: a == 1\n;\t CHECK: b == 2\n");
  ASSERT_EQ(blocks.size(), 1u);
  ASSERT_EQ(blocks[0].checks.size(), 2u);
  EXPECT_EQ(blocks[0].checks[1].path, "b");
  EXPECT_EQ(blocks[0].checks[1].value_column, std::string(";\t CHECK: b == ").size());
}

TEST(CheckLines, MisspeltMarkersAreWarnedAboutWithTheirLine) {
  EXPECT_EQ(
      warnings_of("; RUN: analyze\n"
                  "; CHEKC: a == 1\n"
                  "; check: a == 1\n"
                  "; CHECK a == 1\n"
                  "; CHECK-NOT: a == 1\n"
                  "; run: analyze\n"
                  "; RUNS: analyze\n"
                  "; RUN analyze\n"
                  "mov eax, 1 ; CHECK: a == 1\n"),
      (std::vector<std::string>{
          "2: '; CHEKC:' is not read as a CHECK line", "3: '; check:' is not read as a CHECK line",
          "4: '; CHECK' is not read as a CHECK line",
          "5: '; CHECK-NOT:' is not read as a CHECK line", "6: '; run:' is not read as a RUN line",
          "7: '; RUNS:' is not read as a RUN line", "8: '; RUN' is not read as a RUN line",
          "9: a RUN or CHECK comment after an instruction is not read"}));
}

TEST(CheckLines, ProseAndDisabledLinesAreNotWarnedAbout) {
  EXPECT_TRUE(warnings_of("; run it twice: once cold\n"
                          "; Check that the loop pairs\n"
                          "; fun: a comment\n"
                          ";; CHECK: a == 1\n"
                          "; RUN: analyze\n"
                          "; CHECK: a == 1\n")
                  .empty());
}

TEST(CheckLines, QuotedValuesAreStrings) {
  const Check c = check_of("; CHECK: instructions.3.asm == \"dec ecx\"");
  EXPECT_EQ(c.path, "instructions.3.asm");
  EXPECT_TRUE(c.quoted);
  EXPECT_EQ(c.expected_text, "\"dec ecx\"");
  EXPECT_EQ(c.expected_string, "dec ecx");
  EXPECT_EQ(c.value_column, std::string("; CHECK: instructions.3.asm == ").size());
  EXPECT_FALSE(c.expected_number.has_value());
  const Check escaped = check_of(R"(; CHECK: a != "say \"hi\" \\ 4")");
  EXPECT_EQ(escaped.op, CheckOp::NotEqual);
  EXPECT_EQ(escaped.expected_string, R"(say "hi" \ 4)");
  // A quoted path reaches keys with blanks.
  EXPECT_EQ(check_of("; CHECK: \"bottlenecks.branch prediction\" <= 1").path,
            "bottlenecks.branch prediction");
}

TEST(CheckOperators, EqualPassesWithinTheTolerance) {
  EXPECT_TRUE(evaluate(check(CheckOp::Equal, 4), 4).passed);
  EXPECT_FALSE(evaluate(check(CheckOp::Equal, 4), 4.01).passed);
  EXPECT_TRUE(evaluate(check(CheckOp::Equal, 4, 0.5), 4.5).passed);
  EXPECT_TRUE(evaluate(check(CheckOp::Equal, 4, 0.5), 3.5).passed);
  EXPECT_FALSE(evaluate(check(CheckOp::Equal, 4, 0.5), 4.51).passed);
}

TEST(CheckOperators, BoundsIncludeTheirValueAndTheTolerance) {
  EXPECT_TRUE(evaluate(check(CheckOp::AtMost, 4), 4).passed);
  EXPECT_FALSE(evaluate(check(CheckOp::AtMost, 4), 4.001).passed);
  EXPECT_TRUE(evaluate(check(CheckOp::AtMost, 4, 0.1), 4.1).passed);
  EXPECT_TRUE(evaluate(check(CheckOp::AtLeast, 4), 4).passed);
  EXPECT_FALSE(evaluate(check(CheckOp::AtLeast, 4), 3.999).passed);
  EXPECT_TRUE(evaluate(check(CheckOp::AtLeast, 4, 0.1), 3.9).passed);
}

TEST(CheckOperators, NotEqualLessAndGreater) {
  EXPECT_EQ(check_of("; CHECK: a != 4").op, CheckOp::NotEqual);
  EXPECT_EQ(check_of("; CHECK: a < 4").op, CheckOp::Less);
  EXPECT_EQ(check_of("; CHECK: a > 4").op, CheckOp::Greater);
  EXPECT_FALSE(evaluate(check(CheckOp::NotEqual, 4), 4).passed);
  EXPECT_TRUE(evaluate(check(CheckOp::NotEqual, 4), 4.01).passed);
  EXPECT_FALSE(evaluate(check(CheckOp::NotEqual, 4, 0.5), 4.5).passed);
  EXPECT_TRUE(evaluate(check(CheckOp::Less, 4), 3.99).passed);
  EXPECT_FALSE(evaluate(check(CheckOp::Less, 4), 4).passed);
  EXPECT_TRUE(evaluate(check(CheckOp::Less, 4, 0.1), 4.05).passed);
  EXPECT_TRUE(evaluate(check(CheckOp::Greater, 4), 4.01).passed);
  EXPECT_FALSE(evaluate(check(CheckOp::Greater, 4), 4).passed);
  EXPECT_FALSE(evaluate(check(CheckOp::NotEqual, 4), "4").passed);  // a string is no number
}

TEST(CheckOperators, QuotedStringsCompareOnlyWithStrings) {
  const Check c = check_of("; CHECK: a == \"dec ecx\"");
  EXPECT_TRUE(evaluate(c, "dec ecx").passed);
  EXPECT_FALSE(evaluate(c, "dec  ecx").passed);
  EXPECT_EQ(evaluate(c, "add ecx, 1").got, "\"add ecx, 1\"");
  const Check ne = check_of("; CHECK: a != \"dec ecx\"");
  EXPECT_FALSE(evaluate(ne, "dec ecx").passed);
  EXPECT_TRUE(evaluate(ne, "inc ecx").passed);
  EXPECT_FALSE(evaluate(ne, 4).passed);  // another type: the path is not what was meant
  EXPECT_FALSE(evaluate(check_of("; CHECK: a == \"true\""), true).passed);
  EXPECT_TRUE(evaluate(check_of("; CHECK: a == \"4\""), "4").passed);
  EXPECT_FALSE(evaluate(check_of("; CHECK: a == \"4\""), 4).passed);
}

TEST(CheckOperators, WordsCompareWithStringsAndBooleans) {
  Check c;
  c.expected_text = c.expected_string = "loop";
  EXPECT_TRUE(evaluate(c, "loop").passed);
  EXPECT_FALSE(evaluate(c, "block").passed);
  EXPECT_FALSE(evaluate(check(CheckOp::Equal, 1), "1").passed);  // a number is not a string
  c.expected_text = c.expected_string = "true";
  EXPECT_TRUE(evaluate(c, true).passed);
  EXPECT_FALSE(evaluate(c, false).passed);
}

TEST(CheckReport, PathsWalkObjectsAndArrays) {
  const nlohmann::json doc = {{"summary", {{"stalls", {{"agi", 1.5}}}}},
                              {"workloads", {{{"pixels", 7}}}}};
  ASSERT_NE(json_at(doc, "summary.stalls.agi"), nullptr);
  EXPECT_EQ(*json_at(doc, "summary.stalls.agi"), 1.5);
  EXPECT_EQ(*json_at(doc, "workloads.0.pixels"), 7);
  EXPECT_EQ(json_at(doc, "workloads.1.pixels"), nullptr);
  EXPECT_EQ(json_at(doc, "summary.stalls.bank"), nullptr);
  EXPECT_EQ(json_at(doc, "summary.stalls.agi.x"), nullptr);
  // Array indexes are decimal digits only.
  EXPECT_EQ(json_at(doc, "workloads.-0.pixels"), nullptr);
  EXPECT_EQ(json_at(doc, "workloads.0x0.pixels"), nullptr);
  EXPECT_EQ(json_at(doc, "workloads.0e0.pixels"), nullptr);
  EXPECT_EQ(json_at(doc, "workloads.99999999999999999999.pixels"), nullptr);
}

// The value --update writes for a one-CHECK line, "none" when it writes none.
std::string update_of(const std::string& check_line, const nlohmann::json& actual) {
  return updated_value(check_of(check_line), actual).value_or("none");
}

// Each value --update writes for these lines passes when checked again.
void expect_every_rewrite_passes(const std::vector<std::string>& lines) {
  for (const std::string& line : lines)
    for (double v :
         {0.29, 0.8333, 3.0, 3.14159, 25.0 / 6, 12.001, 1e-7, 1e-20, -2.5, 0.0, 123456.789}) {
      Check c = check_of(line);
      c.expected_text = update_of(line, v);
      c.expected_number = std::stod(c.expected_text);
      EXPECT_TRUE(evaluate(c, v).passed) << line << " with " << v << " wrote " << c.expected_text;
    }
}

TEST(CheckUpdate, EqualKeepsTheDecimalsWritten) {
  EXPECT_EQ(update_of("; CHECK: a == 7.5 +- 0.001", 3), "3.0");
  EXPECT_EQ(update_of("; CHECK: a == 4.00 +- 0.01", 5.6666), "5.67");
  EXPECT_EQ(update_of("; CHECK: a == 4.00 +- 0.01", 6.0), "6.00");
  EXPECT_EQ(update_of("; CHECK: a == 4 +- 0.01", 6.0), "6");
  EXPECT_EQ(update_of("; CHECK: a == 7.5 +- 0.1", 3.14159), "3.1");
  EXPECT_EQ(update_of("; CHECK: a == 7.500 +- 0.1", 3.14159), "3.142");
  // Not within the tolerance at the written decimals: the tolerance's, then more.
  EXPECT_EQ(update_of("; CHECK: a == 4 +- 0.01", 4.16666), "4.17");
  EXPECT_EQ(update_of("; CHECK: a == 7.5 +- 0.001", 3.14159), "3.142");
  EXPECT_EQ(update_of("; CHECK: a == 7.5 +- 0.01", 3.14159), "3.14");
  // Tolerance 0: the digits must reproduce the value.
  EXPECT_EQ(update_of("; CHECK: a == 5", 25.0 / 6), "4.166666666666667");
  EXPECT_EQ(update_of("; CHECK: a == 1", -0.0001 + 0.0001), "0");
  expect_every_rewrite_passes(
      {"; CHECK: a == 7.5 +- 0.001", "; CHECK: a == 4 +- 0.01", "; CHECK: a == 5"});
}

TEST(CheckUpdate, APassingBoundStaysAndAFailingOneMoves) {
  EXPECT_EQ(update_of("; CHECK: a <= 10", 7.0), "10");
  EXPECT_EQ(update_of("; CHECK: a <= 10", 12.0), "12");
  EXPECT_EQ(update_of("; CHECK: a <= 10", 12.001), "13");  // rounded up: the value passes
  EXPECT_EQ(update_of("; CHECK: a <= 10.00", 12.001), "12.01");
  EXPECT_EQ(update_of("; CHECK: a >= 10", 12.0), "10");
  EXPECT_EQ(update_of("; CHECK: a >= 10", 8.0), "8");
  EXPECT_EQ(update_of("; CHECK: a >= 10", 8.339), "8.3");   // rounded down, two digits kept
  EXPECT_EQ(update_of("; CHECK: a >= 1", 0.8333), "0.83");  // not the vacuous >= 0
  EXPECT_EQ(update_of("; CHECK: a <= 1", 0.0), "1");
  EXPECT_EQ(update_of("; CHECK: a >= 1", 0.0), "0");
}

TEST(CheckUpdate, StrictBoundsMovePastTheValue) {
  EXPECT_EQ(update_of("; CHECK: a < 10", 12.0), "13");
  EXPECT_EQ(update_of("; CHECK: a > 10", 8.0), "7");
  EXPECT_EQ(update_of("; CHECK: a < 10", 12.5), "13");
  EXPECT_EQ(update_of("; CHECK: a > 1", 0.83), "0.82");
  expect_every_rewrite_passes({"; CHECK: a <= 10", "; CHECK: a >= 10", "; CHECK: a < 10",
                               "; CHECK: a > 10.5", "; CHECK: a < 1 +- 0.5"});
}

TEST(CheckUpdate, StringsAreWrittenAsCheckLiterals) {
  EXPECT_EQ(update_of("; CHECK: a == \"dec ecx\"", "inc ecx"), "\"inc ecx\"");
  EXPECT_EQ(update_of("; CHECK: a == loop", "block"), "block");
  EXPECT_EQ(update_of("; CHECK: a == loop", "say \"hi\""), R"("say \"hi\"")");
  EXPECT_EQ(update_of("; CHECK: a == loop", "4"), "\"4\"");
  EXPECT_EQ(update_of("; CHECK: a == true", false), "false");
}

TEST(CheckUpdate, NoValueIsWrittenWhereNoneCanPass) {
  EXPECT_EQ(update_of("; CHECK: a != 4", 4), "none");
  EXPECT_EQ(update_of("; CHECK: a <= 4", "x"), "none");
  EXPECT_EQ(update_of("; CHECK: a == 4", nlohmann::json::object()), "none");
  EXPECT_EQ(update_of("; CHECK: a == 4", nlohmann::json()), "none");
  EXPECT_EQ(update_of("; CHECK: a == loop", "two\nlines"), "none");
}

TEST(CheckReport, ARunsErrorObjectGivesItsMessageFileAndLine) {
  Diag fault{"loop.asm",
             7,
             "memory fault: access to unmapped address 0x12345678",
             {"at 0x00400000: mov eax, [x]"}};
  fault.kind = DiagKind::MemoryFault;
  const Diag d = report_error(error_json(fault));
  EXPECT_EQ(d.file, "loop.asm");
  EXPECT_EQ(d.line, 7);
  EXPECT_EQ(d.message, fault.message);
  EXPECT_EQ(d.notes, fault.notes);
  // No file (a usage error): no line either; the caller puts it at the RUN line.
  const Diag usage = report_error(error_json(Diag{"", 0, "no scene 'x'", {}}));
  EXPECT_EQ(usage.file, "");
  EXPECT_EQ(usage.line, 0);
  EXPECT_EQ(usage.message, "no scene 'x'");
  // Whatever else the object holds, the message says something.
  EXPECT_EQ(report_error("disk full").message, "\"disk full\"");
  EXPECT_EQ(report_error({{"message", 4}, {"file", 1}, {"line", "x"}, {"notes", {"a", 2}}}).notes,
            (std::vector<std::string>{"a", "2"}));
}

TEST(CheckUpdate, ExpectationsQuoteTheirToleranceAndBound) {
  EXPECT_EQ(describe_expectation(check(CheckOp::Equal, 4)), "4 +- 0");
  EXPECT_EQ(describe_expectation(check(CheckOp::Equal, 4, 0.25)), "4 +- 0.25");
  EXPECT_EQ(describe_expectation(check(CheckOp::AtMost, 4)), "<= 4");
  EXPECT_EQ(describe_expectation(check(CheckOp::AtLeast, 4)), ">= 4");
  // The tolerance as written, not rounded to two decimals.
  EXPECT_EQ(describe_expectation(check_of("; CHECK: a == 1 +- 0.001")), "1 +- 0.001");
  EXPECT_EQ(describe_expectation(check_of("; CHECK: a <= 4 +- 0.5")), "<= 4 +- 0.5");
  EXPECT_EQ(describe_expectation(check_of("; CHECK: a != 4")), "!= 4");
  EXPECT_EQ(describe_expectation(check_of("; CHECK: a < 4")), "< 4");
  EXPECT_EQ(describe_expectation(check_of("; CHECK: a == \"dec ecx\"")), "\"dec ecx\"");
}

}  // namespace
}  // namespace p5
