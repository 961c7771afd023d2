#pragma once
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/diag.h"

namespace p5 {

// Cycle expectations written in an asm file, for `p5sim check`:
//   ; RUN: analyze --iterations 200
//   ; CHECK: summary.ticks_per_iteration == 4 +- 0
// A CHECK belongs to the RUN line above it; a file may have several RUN blocks.
enum class CheckOp { Equal, AtMost, AtLeast };

struct Check {
  int line = 0;      // 1-based line of the CHECK comment
  std::string path;  // dot-separated keys into the JSON report; array elements by index
  CheckOp op = CheckOp::Equal;
  std::string expected_text;  // as written: a number, true/false, or a word
  std::optional<double> expected_number;
  double tolerance = 0;
  size_t value_column = 0;  // where expected_text starts in the line, for --update
};

struct RunBlock {
  int line = 0;
  std::vector<std::string> args;  // p5sim arguments, split on blanks ("..." keeps blanks)
  std::vector<Check> checks;
};

// The RUN and CHECK lines of a source text; a Diag for the first malformed one.
std::variant<std::vector<RunBlock>, Diag> parse_checks(const std::string& file, const std::string& text);

// The value at a dot path ("summary.stalls.agi", "workloads.0.pixels"), null if absent.
const nlohmann::json* json_at(const nlohmann::json& doc, const std::string& path);

struct CheckResult {
  bool passed = false;
  std::string got;  // the actual value as p5sim prints it
};
// Evaluates a check against the value found at its path.
CheckResult evaluate(const Check& c, const nlohmann::json& actual);

// "4 +- 0", "<= 4.5": the expectation as a failure message quotes it.
std::string describe_expectation(const Check& c);

// The text --update writes for a check given its actual value: an == check takes the value
// (to the precision written, at least 2 decimals, unless that falls outside the
// tolerance); a passing bound stays as it is; a failing bound moves to the value, rounded
// outwards.
std::string updated_value(const Check& c, const nlohmann::json& actual);

// A number as checks print it: integers without a fraction, others to 2 decimals unless
// more are needed to stay within tol of the value.
std::string format_number(double v, int decimals, double tol);

}  // namespace p5
