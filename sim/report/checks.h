#pragma once
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/diag.h"

namespace p5 {

// Cycle expectations written in an asm file, for `p5sim check`:
//   ; RUN: analyze --iterations 200
//   ; CHECK: summary.ticks_per_iteration == 4 +- 0
// A CHECK belongs to the RUN line above it; a file may have several RUN blocks.
enum class CheckOp { Equal, NotEqual, Less, AtMost, Greater, AtLeast };

struct Check {
  int line = 0;      // 1-based line of the CHECK comment
  std::string path;  // dot-separated keys into the JSON report; array elements by index
  CheckOp op = CheckOp::Equal;
  std::string expected_text;  // as written (quotes included): what --update replaces
  std::optional<double> expected_number;
  std::string expected_string;  // a word (true/false for booleans) or a quoted string's text
  bool quoted = false;          // a quoted value is a string, never a number or a boolean
  double tolerance = 0;
  std::string tolerance_text;  // as written; empty without `+-`
  size_t value_column = 0;     // where expected_text starts in the line, for --update
};

struct RunBlock {
  int line = 0;
  std::vector<std::string> args;  // p5sim arguments, split on blanks ("..." keeps blanks)
  std::vector<Check> checks;
};

struct ParsedChecks {
  std::vector<RunBlock> blocks;
  std::vector<Diag> errors;    // malformed RUN or CHECK lines: the file is not run
  std::vector<Diag> warnings;  // comments that look like a misspelt RUN or CHECK line
};

// The RUN and CHECK lines of a source text (LF or CRLF, with or without a UTF-8 BOM), in
// line comments that start with `comment` (";" in NASM, "#" in GNU as, "//" in C).
// `;CHECK:` and `;  CHECK:` are read like `; CHECK:`; `;; CHECK:` is a disabled line.
// Past max_lines RUN and CHECK lines (misspelt ones included) the file is an error, so
// that a hostile file cannot start runs or print messages without end.
inline constexpr size_t kDefaultMaxCheckLines = 10'000;
ParsedChecks parse_checks(const std::string& file, const std::string& text,
                          size_t max_lines = kDefaultMaxCheckLines, std::string_view comment = ";");

// The value at a dot path ("summary.stalls.agi", "workloads.0.pixels"), null if absent.
const nlohmann::json* json_at(const nlohmann::json& doc, const std::string& path);

// The Diag that a report's `error` object ({kind, message, file, line, address, notes}, as
// p5::error_json writes it) describes; any member may be missing or of another type.
Diag report_error(const nlohmann::json& error);

struct CheckResult {
  bool passed = false;
  std::string got;  // the actual value as p5sim prints it
};
// Evaluates a check against the value found at its path.
CheckResult evaluate(const Check& c, const nlohmann::json& actual);

// "4 +- 0", "<= 4.5", "!= \"dec ecx\"": the expectation as a failure message quotes it.
std::string describe_expectation(const Check& c);

// The text --update writes for a failing check given its actual value (a passing check
// keeps its text). An == value keeps the decimals written: an integer stays one when the
// value is one, otherwise the old value's decimals or the tolerance's, or more, whichever
// first passes within the tolerance. A bound moves to the value rounded outwards, to the
// decimals written but at least two significant digits. nullopt when no value can be
// written: a failing !=, an object or array, a string against a bound.
std::optional<std::string> updated_value(const Check& c, const nlohmann::json& actual);

// A number as checks print it: integers without a fraction, others to 2 decimals unless
// more are needed to stay within tol of the value.
std::string format_number(double v, int decimals, double tol);

// A string as a CHECK value: a bare word when it reads back as that word, else quoted.
std::string check_literal(const std::string& s);

// s with its control characters escaped (\r, \t, \x1b), for messages.
std::string printable(std::string_view s);

}  // namespace p5
