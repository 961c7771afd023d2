#include "report/checks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <variant>

namespace p5 {
namespace {

constexpr std::string_view kRun = "RUN:";
constexpr std::string_view kCheck = "CHECK:";
constexpr std::string_view kBom = "\xEF\xBB\xBF";
constexpr const char* kCheckForm =
    "a CHECK line reads '; CHECK: <json.path> <op> <value> [+- <tolerance>]'";
constexpr const char* kOperators = "the operators are ==, !=, <, <=, > and >=";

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

bool is_blank(char ch) { return ch == ' ' || ch == '\t'; }

// A token of a CHECK line: a run of non-blanks, or a double-quoted string in which \" and
// \\ stand for " and \.
struct Token {
  std::string text;   // as written
  std::string value;  // without the quotes and escapes
  bool quoted = false;
  size_t column = 0;
};

std::variant<std::vector<Token>, std::string> tokens(const std::string& s, size_t from) {
  std::vector<Token> out;
  size_t i = from;
  while (true) {
    while (i < s.size() && is_blank(s[i])) ++i;
    if (i >= s.size()) return out;
    Token t;
    t.column = i;
    if (s[i] == '"') {
      t.quoted = true;
      size_t j = i + 1;
      for (; j < s.size() && s[j] != '"'; ++j) {
        if (s[j] == '\\' && j + 1 < s.size() && (s[j + 1] == '"' || s[j + 1] == '\\')) ++j;
        t.value += s[j];
      }
      if (j >= s.size()) return std::string("unterminated quote in the CHECK line");
      i = j + 1;
      if (i < s.size() && !is_blank(s[i]))
        return fmt::format("a blank must follow the closing quote of {}",
                           printable(s.substr(t.column, i - t.column)));
    } else {
      while (i < s.size() && !is_blank(s[i])) ++i;
      t.value = s.substr(t.column, i - t.column);
    }
    t.text = s.substr(t.column, i - t.column);
    out.push_back(std::move(t));
  }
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
    } else if (is_blank(ch) && !quoted) {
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

// Digits after the decimal point of a number as written ("7.50" 2, "1.5e3" 1, "4" 0).
int decimals_of(const std::string& text) {
  const size_t dot = text.find('.');
  if (dot == std::string::npos) return 0;
  size_t end = dot + 1;
  while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
  return static_cast<int>(end - dot - 1);
}

std::string value_text(const nlohmann::json& v) {
  if (v.is_number_integer() || v.is_number_unsigned()) return v.dump();
  if (v.is_number()) return format_number(v.get<double>(), 2, 0.005);
  if (v.is_string()) return check_literal(v.get<std::string>());
  return v.dump();
}

std::optional<CheckOp> parse_op(const std::string& s) {
  if (s == "==") return CheckOp::Equal;
  if (s == "!=") return CheckOp::NotEqual;
  if (s == "<") return CheckOp::Less;
  if (s == "<=") return CheckOp::AtMost;
  if (s == ">") return CheckOp::Greater;
  if (s == ">=") return CheckOp::AtLeast;
  return std::nullopt;
}

const char* op_text(CheckOp op) {
  switch (op) {
    case CheckOp::Equal: return "==";
    case CheckOp::NotEqual: return "!=";
    case CheckOp::Less: return "<";
    case CheckOp::AtMost: return "<=";
    case CheckOp::Greater: return ">";
    case CheckOp::AtLeast: return ">=";
  }
  return "?";
}

bool is_bound(CheckOp op) { return op != CheckOp::Equal && op != CheckOp::NotEqual; }

// Edits (insert, delete, replace, swap two neighbours) from a to b.
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= b.size(); ++j) {
      d[i][j] =
          std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// A comment word that misspells a marker ("RUN", "CHECK"): a different case or a typo
// before a colon (`; check:`, `; CHEKC:`, `; CHECK-NOT:`), or the upper-case marker
// without its colon (`; CHECK x == 1`). Lower-case prose ("; run it twice") is not one.
struct Lookalike {
  std::string_view marker;
  size_t end;  // just past the word and its colon
};
std::optional<Lookalike> lookalike(const std::string& line, size_t at) {
  size_t end = at;
  while (end < line.size() &&
         (std::isalpha(static_cast<unsigned char>(line[end])) || line[end] == '-'))
    ++end;
  const std::string word = line.substr(at, end - at);
  if (word.empty()) return std::nullopt;
  std::string upper = word;
  for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  const bool colon = end < line.size() && line[end] == ':';
  for (std::string_view marker : {std::string_view("CHECK"), std::string_view("RUN")}) {
    const std::string m(marker);
    if (word == m) {
      if (colon) return std::nullopt;
      return Lookalike{marker, end};
    }
    if (!colon) continue;
    // A short marker misspelt in lower case is mostly an English word ("fun:").
    const bool typo = edit_distance(upper, m) == 1 && (m == "CHECK" || word == upper);
    if (upper == m || typo || upper.starts_with(m + "-")) return Lookalike{marker, end + 1};
  }
  return std::nullopt;
}

// One CHECK line's text after the marker, or the message of what is wrong with it.
std::variant<Check, Diag> parse_check(const std::string& file, int number, const std::string& line,
                                      size_t from) {
  auto error = [&](std::string message, std::vector<std::string> notes = {}) {
    return Diag{file, number, std::move(message), std::move(notes)};
  };
  auto split = tokens(line, from);
  if (auto* e = std::get_if<std::string>(&split)) return error(*e, {kCheckForm});
  const auto& w = std::get<std::vector<Token>>(split);
  if (w.size() != 3 && w.size() != 5) return error("malformed CHECK line", {kCheckForm});
  Check c;
  c.line = number;
  c.path = w[0].value;
  const auto op = w[1].quoted ? std::nullopt : parse_op(w[1].text);
  if (!op) return error(fmt::format("unknown operator '{}'", printable(w[1].text)), {kOperators});
  c.op = *op;
  c.expected_text = w[2].text;
  c.value_column = w[2].column;
  c.quoted = w[2].quoted;
  if (!c.quoted) c.expected_number = parse_number(c.expected_text);
  if (!c.expected_number) {
    c.expected_string = w[2].value;
    const bool word = c.quoted || w[2].text.find_first_of("0123456789.+-") != 0;
    if (!word) return error(fmt::format("'{}' is not a number", printable(c.expected_text)));
    if (is_bound(c.op))
      return error(fmt::format("'{}' is not a number: <, <=, > and >= compare numbers",
                               printable(c.expected_text)));
  }
  if (w.size() == 5) {
    if (w[3].text != "+-" || w[3].quoted) return error("malformed CHECK line", {kCheckForm});
    const auto tol = w[4].quoted ? std::nullopt : parse_number(w[4].text);
    if (!tol || *tol < 0)
      return error(fmt::format("tolerance '{}' is not a number >= 0", printable(w[4].text)));
    if (!c.expected_number) return error("a tolerance needs a number to compare");
    c.tolerance = *tol;
    c.tolerance_text = w[4].text;
  }
  return c;
}

}  // namespace

ParsedChecks parse_checks(const std::string& file, const std::string& text, size_t max_lines,
                          std::string_view comment) {
  ParsedChecks p;
  auto diag = [&](int number, std::string message, std::vector<std::string> notes = {}) {
    return Diag{file, number, std::move(message), std::move(notes)};
  };
  if (text.starts_with("\xFF\xFE") || text.starts_with("\xFE\xFF")) {
    p.errors.push_back(diag(1, "the file is UTF-16: p5sim and NASM read ASCII or UTF-8"));
    return p;
  }
  std::istringstream in(text);
  std::string line;
  size_t check_count = 0;
  for (int number = 1; std::getline(in, line); ++number) {
    if (p.blocks.size() + check_count + p.errors.size() + p.warnings.size() > max_lines) {
      p.errors.push_back(
          diag(number - 1, fmt::format("more than {} RUN and CHECK lines in one file (a "
                                       "limit: raise it with --max-checks)",
                                       max_lines)));
      return p;
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t skip = number == 1 && line.starts_with(kBom) ? kBom.size() : 0;
    const size_t start = line.find_first_not_of(" \t", skip);
    if (start == std::string::npos) continue;
    if (line.compare(start, comment.size(), comment) != 0) {
      // A directive in a comment after an instruction is not read: say so.
      const size_t semi = line.find(comment, start);
      const size_t at =
          semi == std::string::npos ? semi : line.find_first_not_of(" \t", semi + comment.size());
      if (at != std::string::npos && (line.compare(at, kRun.size(), kRun) == 0 ||
                                      line.compare(at, kCheck.size(), kCheck) == 0))
        p.warnings.push_back(diag(number, "a RUN or CHECK comment after an instruction is not read",
                                  {"put it on a line of its own"}));
      continue;
    }
    const size_t at = line.find_first_not_of(" \t", start + comment.size());
    // The comment twice (`;;`, `##`) disables a line.
    if (at == std::string::npos || line.compare(at, comment.size(), comment) == 0) continue;
    if (line.compare(at, kRun.size(), kRun) == 0) {
      auto args = split_args(line.substr(at + kRun.size()));
      if (auto* e = std::get_if<std::string>(&args)) {
        p.errors.push_back(diag(number, *e));
        continue;
      }
      auto& a = std::get<std::vector<std::string>>(args);
      if (a.empty() || (a[0] != "analyze" && a[0] != "render")) {
        p.errors.push_back(diag(number, "a RUN line starts with 'analyze' or 'render'",
                                {"the file itself is the file to analyze or the loop to render"}));
        continue;
      }
      // The CHECK lines read the JSON report, which --ticks-only replaces by a bare number
      // (any other such flag is caught when the run prints no JSON).
      if (std::find(a.begin(), a.end(), "--ticks-only") != a.end())
        p.errors.push_back(
            diag(number,
                 "--ticks-only in a RUN line: the run would print a bare number, not the JSON "
                 "report that the CHECK lines read",
                 {"remove it; summary.ticks_per_iteration is the same figure"}));
      p.blocks.push_back({number, std::move(a), {}});
      continue;
    }
    if (line.compare(at, kCheck.size(), kCheck) == 0) {
      if (p.blocks.empty()) {
        p.errors.push_back(diag(number, "CHECK before any RUN line"));
        continue;
      }
      auto c = parse_check(file, number, line, at + kCheck.size());
      if (auto* d = std::get_if<Diag>(&c))
        p.errors.push_back(std::move(*d));
      else
        p.blocks.back().checks.push_back(std::move(std::get<Check>(c)));
      ++check_count;
      continue;
    }
    if (const auto l = lookalike(line, at))
      p.warnings.push_back(
          diag(number,
               fmt::format("'{}' is not read as a {} line",
                           printable(line.substr(start, l->end - start)), l->marker),
               {fmt::format("a {} line starts with '{} {}:'", l->marker, comment, l->marker)}));
  }
  return p;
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
      if (key.empty() || key.size() > 9 || key.find_first_not_of("0123456789") != std::string::npos)
        return nullptr;
      const size_t index = std::stoul(key);
      if (index >= cur->size()) return nullptr;
      cur = &(*cur)[index];
    } else {
      return nullptr;
    }
    pos = dot + 1;
  }
  return cur;
}

Diag report_error(const nlohmann::json& error) {
  Diag d{"", 0, error.dump(), {}};
  if (!error.is_object()) return d;
  auto text = [&](const char* key) {
    auto it = error.find(key);
    return it != error.end() && it->is_string() ? std::optional(it->get<std::string>())
                                                : std::nullopt;
  };
  if (auto m = text("message")) d.message = *m;
  d.file = text("file").value_or("");
  if (auto l = error.find("line"); !d.file.empty() && l != error.end() && l->is_number_integer())
    d.line = std::max(0, l->get<int>());
  if (auto n = error.find("notes"); n != error.end() && n->is_array())
    for (const auto& note : *n)
      d.notes.push_back(note.is_string() ? note.get<std::string>() : note.dump());
  return d;
}

CheckResult evaluate(const Check& c, const nlohmann::json& actual) {
  CheckResult r{false, value_text(actual)};
  if (c.expected_number) {
    if (!actual.is_number()) return r;
    const double got = actual.get<double>(), want = *c.expected_number, tol = c.tolerance;
    switch (c.op) {
      case CheckOp::Equal: r.passed = std::fabs(got - want) <= tol; break;
      case CheckOp::NotEqual: r.passed = std::fabs(got - want) > tol; break;
      case CheckOp::Less: r.passed = got < want + tol; break;
      case CheckOp::AtMost: r.passed = got <= want + tol; break;
      case CheckOp::Greater: r.passed = got > want - tol; break;
      case CheckOp::AtLeast: r.passed = got >= want - tol; break;
    }
    return r;
  }
  // A string or a word: compared with a string, and (unquoted) with a boolean; a value of
  // another type fails == and != alike, since the path is then not what the check meant.
  std::optional<bool> equal;
  if (actual.is_string())
    equal = actual.get<std::string>() == c.expected_string;
  else if (actual.is_boolean() && !c.quoted)
    equal = (actual.get<bool>() ? "true" : "false") == c.expected_string;
  if (equal) r.passed = c.op == CheckOp::NotEqual ? !*equal : *equal;
  return r;
}

std::string describe_expectation(const Check& c) {
  const std::string tol = c.tolerance_text.empty() ? "" : " +- " + c.tolerance_text;
  if (c.op == CheckOp::Equal)
    return c.expected_text + (c.expected_number && tol.empty() ? " +- 0" : tol);
  return fmt::format("{} {}{}", op_text(c.op), c.expected_text, tol);
}

std::string format_number(double v, int decimals, double tol) {
  if (v == std::floor(v) && std::fabs(v) < 1e15)
    return fmt::format("{}", static_cast<long long>(v));
  for (int d = std::max(decimals, 2); d <= 17; ++d) {
    const std::string s = fmt::format("{:.{}f}", v, d);
    if (std::fabs(std::stod(s) - v) <= tol) return s;
  }
  return fmt::format("{}", v);
}

std::string check_literal(const std::string& s) {
  const bool word = !s.empty() && s.find_first_of("0123456789.+-\"") != 0 &&
                    std::none_of(s.begin(), s.end(), [](char ch) {
                      return is_blank(ch) || static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f;
                    });
  if (word) return s;
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

std::string printable(std::string_view s) {
  std::string out;
  for (char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '\r')
      out += "\\r";
    else if (ch == '\t')
      out += "\\t";
    else if (ch == '\n')
      out += "\\n";
    else if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\x{:02x}", u);
    else
      out += ch;
  }
  return out;
}

std::optional<std::string> updated_value(const Check& c, const nlohmann::json& actual) {
  if (evaluate(c, actual).passed) return c.expected_text;
  if (c.op == CheckOp::NotEqual) return std::nullopt;  // no value makes a failing != pass
  if (actual.is_string() || actual.is_boolean()) {
    if (is_bound(c.op)) return std::nullopt;
    if (actual.is_boolean()) return actual.dump();
    // A CHECK line cannot hold a line break or another control character, even quoted.
    const std::string& text = actual.get_ref<const std::string&>();
    if (printable(text) != text) return std::nullopt;
    return check_literal(text);
  }
  if (!actual.is_number()) return std::nullopt;
  const double v = actual.get<double>();
  const int written = c.expected_number ? decimals_of(c.expected_text) : 0;
  const int tol_decimals = decimals_of(c.tolerance_text);
  auto fixed = [](double x, int d) {  // without the sign of a negative zero ("-0.00")
    const std::string s = fmt::format("{:.{}f}", x, d);
    return s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos ? s.substr(1) : s;
  };
  if (c.op == CheckOp::Equal) {
    if (written == 0 && v == std::floor(v) && std::fabs(v) < 1e15) return fixed(v, 0);
    std::vector<int> tries{written, tol_decimals};
    for (int d = std::max(written, tol_decimals) + 1; d <= 17; ++d) tries.push_back(d);
    for (int d : tries)
      if (std::fabs(std::stod(fixed(v, d)) - v) <= c.tolerance) return fixed(v, d);
    return fmt::format("{}", v);  // the shortest text that reads back as v
  }
  // A bound moves to the value, rounded outwards, with the decimals written but, for a
  // fraction, at least two significant digits (`>= 1` on 0.83 becomes `>= 0.83`, not `>= 0`).
  const bool integer = v == std::floor(v);
  const int significant = integer ? 0 : 1 - static_cast<int>(std::floor(std::log10(std::fabs(v))));
  const int d = std::min(std::max({written, tol_decimals, significant}), 15);
  const double scale = std::pow(10.0, d);
  const bool up = c.op == CheckOp::Less || c.op == CheckOp::AtMost;
  const double scaled = v * scale, nearest = std::round(scaled);
  double bound = std::fabs(scaled - nearest) < 1e-6 ? nearest
                 : up                               ? std::ceil(scaled)
                                                    : std::floor(scaled);
  Check moved = c;
  moved.expected_number = bound / scale;
  moved.tolerance = 0;
  if (!evaluate(moved, actual).passed) bound += up ? 1 : -1;  // < and > exclude the value
  return fixed(bound / scale, d);
}

}  // namespace p5
