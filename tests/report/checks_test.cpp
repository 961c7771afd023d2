// The `; RUN:` / `; CHECK:` lines of `p5sim check`: parsing, operators, tolerances and
// the values --update writes.
#include "report/checks.h"

#include <gtest/gtest.h>

namespace p5 {
namespace {

std::vector<RunBlock> parsed(const std::string& text) {
  auto r = parse_checks("x.asm", text);
  if (auto* d = std::get_if<Diag>(&r)) ADD_FAILURE() << d->format();
  return std::get<std::vector<RunBlock>>(r);
}

// The error for a malformed source, as "line: message".
std::string error_of(const std::string& text) {
  auto r = parse_checks("x.asm", text);
  if (!std::holds_alternative<Diag>(r)) return "no error";
  const Diag& d = std::get<Diag>(r);
  return std::to_string(d.line) + ": " + d.message;
}

Check check(CheckOp op, double expected, double tol = 0) {
  Check c;
  c.op = op;
  c.expected_number = expected;
  c.expected_text = format_number(expected, 0, 0);
  c.tolerance = tol;
  return c;
}

TEST(CheckLines, ChecksBelongToTheRunLineAboveThem) {
  const auto blocks = parsed(
      "; header\n"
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
  EXPECT_EQ(error_of(run + "; CHECK: a < 1\n"), "2: unknown operator '<'");
  EXPECT_EQ(error_of(run + "; CHECK: a == 4x\n"), "2: '4x' is not a number");
  EXPECT_EQ(error_of(run + "; CHECK: a <= loop\n"),
            "2: 'loop' is not a number: <= and >= compare numbers");
  EXPECT_EQ(error_of(run + "; CHECK: a == 1 +- -1\n"), "2: tolerance '-1' is not a number >= 0");
  EXPECT_EQ(error_of(run + "; CHECK: a == loop +- 1\n"), "2: a tolerance needs a number to compare");
  EXPECT_EQ(error_of("; RUN: run\n"), "1: a RUN line starts with 'analyze' or 'render'");
  EXPECT_EQ(error_of("; RUN: analyze \"open\n"), "1: unterminated quote in the RUN line");
  EXPECT_EQ(error_of(run + "; CHECK: a == 1\n"), "no error");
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

TEST(CheckOperators, WordsCompareWithStringsAndBooleans) {
  Check c;
  c.expected_text = "loop";
  EXPECT_TRUE(evaluate(c, "loop").passed);
  EXPECT_FALSE(evaluate(c, "block").passed);
  EXPECT_FALSE(evaluate(check(CheckOp::Equal, 1), "1").passed);  // a number is not a string
  c.expected_text = "true";
  EXPECT_TRUE(evaluate(c, true).passed);
  EXPECT_FALSE(evaluate(c, false).passed);
}

TEST(CheckReport, PathsWalkObjectsAndArrays) {
  const nlohmann::json doc = {{"summary", {{"stalls", {{"agi", 1.5}}}}}, {"workloads", {{{"pixels", 7}}}}};
  ASSERT_NE(json_at(doc, "summary.stalls.agi"), nullptr);
  EXPECT_EQ(*json_at(doc, "summary.stalls.agi"), 1.5);
  EXPECT_EQ(*json_at(doc, "workloads.0.pixels"), 7);
  EXPECT_EQ(json_at(doc, "workloads.1.pixels"), nullptr);
  EXPECT_EQ(json_at(doc, "summary.stalls.bank"), nullptr);
  EXPECT_EQ(json_at(doc, "summary.stalls.agi.x"), nullptr);
}

TEST(CheckUpdate, EqualTakesTheValueAtTheWrittenPrecision) {
  Check c = check(CheckOp::Equal, 4, 0.01);
  c.expected_text = "4.00";
  EXPECT_EQ(updated_value(c, 5.6666), "5.67");
  EXPECT_EQ(updated_value(c, 6.0), "6");
  // Without a tolerance the digits must reproduce the value.
  c.tolerance = 0;
  EXPECT_EQ(updated_value(c, 0.125), "0.125");
}

TEST(CheckUpdate, APassingBoundStaysAndAFailingOneMoves) {
  const Check at_most = check(CheckOp::AtMost, 10);
  EXPECT_EQ(updated_value(at_most, 7.0), "10");
  EXPECT_EQ(updated_value(at_most, 12.0), "12");
  EXPECT_EQ(updated_value(at_most, 12.001), "12.01");  // rounded up: the value passes
  const Check at_least = check(CheckOp::AtLeast, 10);
  EXPECT_EQ(updated_value(at_least, 12.0), "10");
  EXPECT_EQ(updated_value(at_least, 8.0), "8");
  EXPECT_EQ(updated_value(at_least, 8.339), "8.33");  // rounded down
}

TEST(CheckUpdate, ExpectationsQuoteTheirToleranceAndBound) {
  EXPECT_EQ(describe_expectation(check(CheckOp::Equal, 4)), "4 +- 0");
  EXPECT_EQ(describe_expectation(check(CheckOp::Equal, 4, 0.25)), "4 +- 0.25");
  EXPECT_EQ(describe_expectation(check(CheckOp::AtMost, 4)), "<= 4");
  EXPECT_EQ(describe_expectation(check(CheckOp::AtLeast, 4)), ">= 4");
}

}  // namespace
}  // namespace p5
