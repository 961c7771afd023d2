#include "report/checks.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

namespace p5 {
namespace {

constexpr std::string_view kRun = "; RUN:";
constexpr std::string_view kCheck = "; CHECK:";
constexpr const char* kCheckForm = "a CHECK line reads '; CHECK: <json.path> <op> <value> [+- <tolerance>]'";

std::optional<double> parse_number(const std::string& s) {
  if (s.empty()) return std::nullopt;
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// Words separated by blanks, each with the column it starts at.
struct Word {
  std::string text;
  size_t column;
};
std::vector<Word> words(const std::string& s, size_t from) {
  std::vector<Word> out;
  size_t i = from;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    if (i >= s.size()) break;
    const size_t start = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
    out.push_back({s.substr(start, i - start), start});
  }
  return out;
}

// RUN arguments: blanks separate, double quotes group.
std::variant<std::vector<std::string>, std::string> split_args(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false, have = false;
  for (char ch : s) {
    if (ch == '"') {
      quoted = !quoted;
      have = true;
    } else if ((ch == ' ' || ch == '\t') && !quoted) {
      if (have) out.push_back(cur);
      cur.clear();
      have = false;
    } else {
      cur += ch;
      have = true;
    }
  }
  if (quoted) return std::string("unterminated quote in the RUN line");
  if (have) out.push_back(cur);
  return out;
}

int decimals_of(const std::string& text) {
  const size_t dot = text.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
}

std::string value_text(const nlohmann::json& v) {
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number()) return format_number(v.get<double>(), 2, 0.005);
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::optional<CheckOp> parse_op(const std::string& s) {
  if (s == "==") return CheckOp::Equal;
  if (s == "<=") return CheckOp::AtMost;
  if (s == ">=") return CheckOp::AtLeast;
  return std::nullopt;
}

}  // namespace

std::variant<std::vector<RunBlock>, Diag> parse_checks(const std::string& file, const std::string& text) {
  std::vector<RunBlock> blocks;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos) continue;
    const std::string_view rest = std::string_view(line).substr(start);
    if (rest.starts_with(kRun)) {
      auto args = split_args(std::string(rest.substr(kRun.size())));
      if (auto* e = std::get_if<std::string>(&args)) return Diag{file, number, *e, {}};
      auto& a = std::get<std::vector<std::string>>(args);
      if (a.empty() || (a[0] != "analyze" && a[0] != "render"))
        return Diag{file, number, "a RUN line starts with 'analyze' or 'render'",
                    {"the file itself is the file to analyze or the loop to render"}};
      blocks.push_back({number, std::move(a), {}});
      continue;
    }
    if (!rest.starts_with(kCheck)) continue;
    if (blocks.empty()) return Diag{file, number, "CHECK before any RUN line", {}};
    const std::vector<Word> w = words(line, start + kCheck.size());
    if (w.size() != 3 && w.size() != 5) return Diag{file, number, "malformed CHECK line", {kCheckForm}};
    Check c;
    c.line = number;
    c.path = w[0].text;
    const auto op = parse_op(w[1].text);
    if (!op)
      return Diag{file, number, fmt::format("unknown operator '{}'", w[1].text), {"use ==, <= or >="}};
    c.op = *op;
    c.expected_text = w[2].text;
    c.value_column = w[2].column;
    c.expected_number = parse_number(c.expected_text);
    const bool word = c.expected_text == "true" || c.expected_text == "false" ||
                      c.expected_text.find_first_of("0123456789.+-") != 0;
    if (!c.expected_number && !word)
      return Diag{file, number, fmt::format("'{}' is not a number", c.expected_text), {}};
    if (!c.expected_number && c.op != CheckOp::Equal)
      return Diag{file, number, fmt::format("'{}' is not a number: <= and >= compare numbers", c.expected_text), {}};
    if (w.size() == 5) {
      if (w[3].text != "+-") return Diag{file, number, "malformed CHECK line", {kCheckForm}};
      const auto tol = parse_number(w[4].text);
      if (!tol || *tol < 0)
        return Diag{file, number, fmt::format("tolerance '{}' is not a number >= 0", w[4].text), {}};
      if (!c.expected_number)
        return Diag{file, number, "a tolerance needs a number to compare", {}};
      c.tolerance = *tol;
    }
    blocks.back().checks.push_back(std::move(c));
  }
  return blocks;
}

const nlohmann::json* json_at(const nlohmann::json& doc, const std::string& path) {
  const nlohmann::json* cur = &doc;
  size_t pos = 0;
  while (pos <= path.size()) {
    const size_t dot = std::min(path.find('.', pos), path.size());
    const std::string key = path.substr(pos, dot - pos);
    if (cur->is_object()) {
      auto it = cur->find(key);
      if (it == cur->end()) return nullptr;
      cur = &*it;
    } else if (cur->is_array()) {
      const auto index = parse_number(key);
      if (!index || *index < 0 || *index != std::floor(*index) || *index >= static_cast<double>(cur->size()))
        return nullptr;
      cur = &(*cur)[static_cast<size_t>(*index)];
    } else {
      return nullptr;
    }
    pos = dot + 1;
  }
  return cur;
}

CheckResult evaluate(const Check& c, const nlohmann::json& actual) {
  CheckResult r{false, value_text(actual)};
  if (c.expected_number) {
    if (!actual.is_number()) return r;
    const double got = actual.get<double>(), want = *c.expected_number;
    switch (c.op) {
      case CheckOp::Equal: r.passed = std::fabs(got - want) <= c.tolerance; break;
      case CheckOp::AtMost: r.passed = got <= want + c.tolerance; break;
      case CheckOp::AtLeast: r.passed = got >= want - c.tolerance; break;
    }
    return r;
  }
  if (actual.is_boolean()) r.passed = (actual.get<bool>() ? "true" : "false") == c.expected_text;
  else if (actual.is_string()) r.passed = actual.get<std::string>() == c.expected_text;
  return r;
}

std::string describe_expectation(const Check& c) {
  const std::string tol = c.expected_number && c.op == CheckOp::Equal
                              ? fmt::format(" +- {}", value_text(nlohmann::json(c.tolerance)))
                              : "";
  switch (c.op) {
    case CheckOp::Equal: return c.expected_text + tol;
    case CheckOp::AtMost: return "<= " + c.expected_text;
    case CheckOp::AtLeast: return ">= " + c.expected_text;
  }
  return c.expected_text;
}

std::string format_number(double v, int decimals, double tol) {
  if (v == std::floor(v) && std::fabs(v) < 1e15) return fmt::format("{}", static_cast<long long>(v));
  for (int d = std::max(decimals, 2); d <= 17; ++d) {
    const std::string s = fmt::format("{:.{}f}", v, d);
    if (std::fabs(std::stod(s) - v) <= tol) return s;
  }
  return fmt::format("{}", v);
}

std::string updated_value(const Check& c, const nlohmann::json& actual) {
  if (c.op != CheckOp::Equal && evaluate(c, actual).passed) return c.expected_text;
  if (!c.expected_number || !actual.is_number()) return value_text(actual);
  const double v = actual.get<double>();
  const int decimals = std::max(decimals_of(c.expected_text), 2);
  if (c.op == CheckOp::Equal) return format_number(v, decimals, c.tolerance);
  // A bound moves to the value, rounded outwards so that the value passes it.
  const double scale = std::pow(10.0, decimals);
  const double bound = c.op == CheckOp::AtMost ? std::ceil(v * scale) / scale : std::floor(v * scale) / scale;
  return format_number(bound, decimals, 0.5 / scale);
}

}  // namespace p5
