#include "tools/check_command.h"

#include <fmt/format.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "decode/front_end.h"
#include "report/checks.h"
#include "report/json_report.h"
#include "tools/render_command.h"

extern char** environ;

namespace p5::cli {
namespace {

namespace fs = std::filesystem;

struct Child {
  bool started = false;
  int exit_code = kExitAborted;
  int signal = 0;  // the signal that ended it, 0 when it exited
  bool timed_out = false;
  std::string out, err;
};

// Runs this executable with args and collects what it prints; stops it after timeout
// seconds (0: never).
Child run_self(const std::vector<std::string>& args, double timeout) {
  Child c;
  std::error_code ec;
  const std::string self = fs::read_symlink("/proc/self/exe", ec).string();
  if (ec) {
    c.err = fmt::format("cannot find the p5sim executable: {}", ec.message());
    return c;
  }
  std::array<int, 2> out_pipe{}, err_pipe{};
  if (pipe(out_pipe.data()) != 0 || pipe(err_pipe.data()) != 0) {
    c.err = "cannot create a pipe";
    return c;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]})
    posix_spawn_file_actions_addclose(&actions, fd);
  std::vector<char*> argv{const_cast<char*>(self.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out_pipe[1]);
  close(err_pipe[1]);
  // Both pipes at once, so that neither fills up while the other is read.
  std::array<pollfd, 2> fds{{{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}}};
  std::array<std::string*, 2> sinks{&c.out, &c.err};
  int open_fds = 2;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  while (spawned == 0 && open_fds > 0) {
    int wait_ms = -1;
    if (timeout > 0) {
      const double left_ms =
          std::chrono::duration<double, std::milli>(deadline - std::chrono::steady_clock::now())
              .count();
      if (left_ms <= 0) {
        kill(pid, SIGKILL);
        c.timed_out = true;
        break;
      }
      wait_ms = static_cast<int>(std::min(left_ms + 1, 60'000.0));
    }
    const int ready = poll(fds.data(), fds.size(), wait_ms);
    if (ready < 0 && errno != EINTR) break;
    if (ready <= 0) continue;
    for (size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP))) continue;
      char buf[65536];
      const ssize_t n = read(fds[i].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[i]->append(buf, static_cast<size_t>(n));
      } else {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      }
    }
  }
  for (const auto& p : fds)
    if (p.fd >= 0) close(p.fd);
  if (spawned != 0) {
    c.err = fmt::format("cannot run {}", self);
    return c;
  }
  c.started = true;
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status))
    c.exit_code = WEXITSTATUS(status);
  else if (WIFSIGNALED(status))
    c.signal = WTERMSIG(status);
  return c;
}

// The p5sim arguments of a RUN line: `%s` stands for the file; without it the file is what
// analyze times or the loop render draws.
std::vector<std::string> run_arguments(const RunBlock& b, const std::string& file) {
  std::vector<std::string> args;
  bool named = false;
  for (const auto& a : b.args) {
    std::string s = a;
    // Searched on after each replacement: the file's own name may hold a `%s`.
    for (size_t at = 0; (at = s.find("%s", at)) != std::string::npos; at += file.size()) {
      s.replace(at, 2, file);
      named = true;
    }
    args.push_back(s);
  }
  if (!named) {
    if (args[0] == "render")
      args.insert(args.begin() + 1, {"--loop", file});
    else
      args.insert(args.begin() + 1, file);
  }
  if (std::find(args.begin(), args.end(), "--json") == args.end()) args.push_back("--json");
  return args;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// "main stalls per iteration: agi 1.00 (expected 0, line 14), ..." for the notes.
std::string stall_note(const nlohmann::json& report, const RunBlock& b) {
  std::string prefix = "summary.stalls";
  const char* unit = "iteration";
  if (report.contains("workload")) {
    prefix = "workload.stalls_per_pixel";
    unit = "pixel";
  }
  const nlohmann::json* stalls = json_at(report, prefix);
  if (!stalls || !stalls->is_object()) return "";
  std::vector<std::pair<double, std::string>> top;
  for (const auto& [name, v] : stalls->items())
    if (v.is_number() && v.get<double>() >= 0.005) top.emplace_back(v.get<double>(), name);
  std::sort(top.begin(), top.end(), std::greater<>());
  if (top.empty()) return fmt::format("no stall clocks per {}", unit);
  std::vector<std::string> parts;
  for (size_t i = 0; i < top.size() && i < 3; ++i) {
    std::string part = fmt::format("{} {:.2f}", top[i].second, top[i].first);
    for (const Check& c : b.checks)
      if (c.path == prefix + "." + top[i].second)
        part += fmt::format(" (expected {}, line {})", describe_expectation(c), c.line);
    parts.push_back(part);
  }
  return fmt::format("main stalls per {}: {}", unit, fmt::join(parts, ", "));
}

// What a path can name where it goes wrong: the keys of the deepest object (or the size of
// the array) at the path or above it.
std::string keys_note(const nlohmann::json& report, std::string prefix) {
  const nlohmann::json* at = json_at(report, prefix);
  while (!at || !(at->is_object() || at->is_array())) {
    if (prefix.empty()) return "";
    const size_t dot = prefix.rfind('.');
    prefix = dot == std::string::npos ? "" : prefix.substr(0, dot);
    at = prefix.empty() ? &report : json_at(report, prefix);
  }
  const std::string where = prefix.empty() ? "the report" : "'" + prefix + "'";
  if (at->is_array())
    return fmt::format("{} is an array of {} elements, numbered from 0", where, at->size());
  std::vector<std::string> keys;
  for (const auto& [key, v] : at->items()) keys.push_back(key);
  constexpr size_t kShown = 12;
  const std::string more =
      keys.size() > kShown ? fmt::format(" and {} more", keys.size() - kShown) : "";
  keys.resize(std::min(keys.size(), kShown));
  return fmt::format("{} has {}{}", where, fmt::join(keys, ", "), more);
}

// What check found: printed as it goes (`file:line: error: ...`), or with --json kept for
// one document at the end.
struct Tally {
  bool json = false;
  double slow = 0, timeout = 0;
  size_t max_checks = kDefaultMaxCheckLines;
  int passed = 0, failed = 0, updated = 0, warnings = 0, code = kExitOk;
  nlohmann::json messages = nlohmann::json::array(), checks = nlohmann::json::array(),
                 runs = nlohmann::json::array();

  void fail(int c) {
    ++failed;
    code = std::max(code, c);
  }
  // `file:line: error: message` and its notes, control characters escaped.
  void say(std::string_view severity, const Diag& d) {
    if (json) {
      messages.push_back({{"severity", severity},
                          {"file", d.file.empty() ? nlohmann::json() : nlohmann::json(d.file)},
                          {"line", d.line > 0 ? nlohmann::json(d.line) : nlohmann::json()},
                          {"message", d.message},
                          {"notes", d.notes}});
      return;
    }
    const std::string at =
        d.file.empty() ? ""
                       : printable(d.file) + (d.line > 0 ? fmt::format(":{}", d.line) : "") + ": ";
    fmt::print("{}{}: {}\n", at, severity, printable(d.message));
    for (const auto& n : d.notes) fmt::print("{}note: {}\n", at, printable(n));
  }
  // One CHECK line's outcome: passed, failed, updated, or error (no value to compare).
  void result(const std::string& file, const Check& c, std::string_view status,
              const nlohmann::json& got = nullptr) {
    checks.push_back({{"file", file},
                      {"line", c.line},
                      {"path", c.path},
                      {"expected", describe_expectation(c)},
                      {"got", got},
                      {"status", status}});
  }
};

bool holds_an_error(const std::string& err) { return err.find("error: ") != std::string::npos; }

// The run's own diagnostics from its stderr: `file:line: error: ...` lines at their own
// place, the others at the RUN line.
void relay(const std::string& err, const std::string& file, int run_line, Tally& t) {
  for (const std::string& l : lines_of(err)) {
    Diag d{file, run_line, l, {}};
    std::string_view severity = "note";
    for (std::string_view s : {"error", "warning", "note"}) {
      const std::string mark = fmt::format("{}: ", s);
      const size_t at = l.starts_with(mark) ? 0 : l.find(": " + mark);
      if (at == std::string::npos) continue;
      severity = s;
      d.message = l.substr(at == 0 ? mark.size() : at + 2 + mark.size());
      if (at == 0) break;
      // "file:line" or "file" before the severity.
      const std::string where = l.substr(0, at);
      const size_t colon = where.rfind(':');
      const bool numbered = colon != std::string::npos && colon + 1 < where.size() &&
                            where.size() - colon < 10 &&
                            where.find_first_not_of("0123456789", colon + 1) == std::string::npos;
      d.file = numbered ? where.substr(0, colon) : where;
      d.line = numbered ? std::stoi(where.substr(colon + 1)) : 0;
      break;
    }
    t.say(severity, d);
  }
}

// A RUN line's report, or nullopt after printing why there is none (and counting each
// of its checks as failed).
std::optional<nlohmann::json> run_report(const RunBlock& b, const std::string& file, Tally& t) {
  const auto start = std::chrono::steady_clock::now();
  const Child child = run_self(run_arguments(b, file), t.timeout);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.runs.push_back({{"file", file},
                    {"line", b.line},
                    {"args", b.args},
                    {"exit_code", child.exit_code},
                    {"seconds", seconds}});
  if (t.slow > 0 && seconds > t.slow)
    t.say(
        "note",
        {file, b.line, fmt::format("the RUN line took {:.1f} s (--slow {})", seconds, t.slow), {}});
  const std::string run = fmt::format("p5sim {}", b.args[0]);
  nlohmann::json report = nlohmann::json::parse(child.out, nullptr, false);
  const bool json = !report.is_discarded() && report.is_object();
  // Render exits 1 on mismatching pixels with its report printed: the checks decide.
  if (json && !report.contains("error") &&
      (child.exit_code == kExitOk || child.exit_code == kExitMismatch) && child.started &&
      child.signal == 0) {
    // What it said besides, such as "the code stopped after 11 of 100 iterations".
    relay(child.err, file, b.line, t);
    return report;
  }
  int code = child.exit_code == kExitAborted ? kExitAborted : kExitInput;
  const Diag run_note{
      file,
      b.line,
      fmt::format("in the run of this RUN line ({} exited with code {})", run, child.exit_code),
      {}};
  if (!child.started) {
    t.say("error", {file, b.line, child.err, {}});
  } else if (child.timed_out) {
    code = kExitAborted;
    t.say("error",
          {file, b.line, fmt::format("{} was stopped after --timeout {} s", run, t.timeout), {}});
  } else if (child.signal != 0) {
    code = kExitAborted;
    t.say("error", {file, b.line,
                    fmt::format("{} was killed by signal {} ({})", run, child.signal,
                                strsignal(child.signal)),
                    lines_of(child.err)});
  } else if (json && report.contains("error")) {
    Diag e = report_error(report["error"]);
    if (e.file.empty()) {
      e.file = file;
      e.line = b.line;
    }
    t.say("error", e);
    if (e.file != file || e.line != b.line) t.say("note", run_note);
  } else if (child.exit_code == kExitOk || child.exit_code == kExitMismatch) {
    const std::vector<std::string> out = lines_of(child.out);
    std::vector<std::string> notes;
    if (!out.empty()) notes.push_back(fmt::format("it printed '{}'", out[0].substr(0, 80)));
    t.say("error",
          {file, b.line,
           fmt::format("{} printed no JSON report (exit code {})", run, child.exit_code), notes});
  } else if (holds_an_error(child.err)) {
    relay(child.err, file, b.line, t);
    t.say("note", run_note);
  } else {
    std::vector<std::string> notes = lines_of(child.err);
    if (notes.empty()) notes.push_back(fmt::format("{} exited with code {}", run, child.exit_code));
    t.say("error", {file, b.line,
                    fmt::format("the RUN line failed (exit code {})", child.exit_code), notes});
  }
  for (const Check& c : b.checks) {
    t.result(file, c, "error");
    t.fail(code);
  }
  return std::nullopt;
}

// Writes lines over file through a temporary file beside it, so that a failed write never
// leaves the file half written.
std::string write_lines(const std::string& file, const std::vector<std::string>& lines,
                        bool final_newline) {
  const std::string temp = file + ".p5sim-update";
  {
    std::ofstream out(temp, std::ios::trunc | std::ios::binary);
    for (size_t i = 0; i < lines.size(); ++i)
      out << lines[i] << (i + 1 < lines.size() || final_newline ? "\n" : "");
    if (!out.flush()) {
      std::error_code ignored;
      fs::remove(temp, ignored);
      return "cannot write the file";
    }
  }
  std::error_code ec;
  fs::permissions(temp, fs::status(file, ec).permissions(), ec);
  fs::rename(temp, file, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    return fmt::format("cannot replace the file: {}", ec.message());
  }
  return "";
}

// One file: its RUN blocks run and checked; failing values rewritten when update is set.
void check_file(const std::string& file, bool update, Tally& t) {
  std::error_code ec;
  if (fs::exists(file, ec) && !fs::is_regular_file(file, ec)) {
    // A FIFO or a device could be read forever.
    t.say("error", {file, 0, "not a regular file", {}});
    t.fail(kExitInput);
    return;
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    t.say("error", {file, 0, fmt::format("cannot read the file: {}", std::strerror(errno)), {}});
    t.fail(kExitInput);
    return;
  }
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  const ParsedChecks parsed =
      parse_checks(file, text, t.max_checks, line_comment(source_language(file)));
  for (const Diag& w : parsed.warnings) t.say("warning", w);
  t.warnings += static_cast<int>(parsed.warnings.size());
  if (!parsed.errors.empty()) {
    for (const Diag& e : parsed.errors) t.say("error", e);
    for (size_t i = 0; i < parsed.errors.size(); ++i) t.fail(kExitInput);
    return;
  }
  if (parsed.blocks.empty()) {
    t.say("error",
          {file,
           0,
           fmt::format("no '{} RUN:' lines", line_comment(source_language(file))),
           {"every asm file that p5sim check reads needs RUN and CHECK lines; name included files "
            "*.inc"}});
    t.fail(kExitInput);
    return;
  }
  std::map<int, std::pair<const Check*, std::string>> rewrites;  // line -> (check, new value)
  for (const RunBlock& b : parsed.blocks) {
    if (b.checks.empty()) {
      t.say("error", {file, b.line, "a RUN line without CHECK lines under it", {}});
      t.fail(kExitInput);
      continue;
    }
    const auto report = run_report(b, file, t);
    if (!report) continue;
    for (const Check& c : b.checks) {
      const nlohmann::json* actual = json_at(*report, c.path);
      if (!actual || actual->is_object() || actual->is_array()) {
        std::vector<std::string> notes;
        if (std::string n = keys_note(*report, c.path); !n.empty()) notes.push_back(n);
        t.say("error", {file, c.line,
                        fmt::format("{}: {}", c.path,
                                    actual ? fmt::format("the report has an {} here, not a value",
                                                         actual->type_name())
                                           : "no such key in the report"),
                        notes});
        t.result(file, c, "error");
        t.fail(kExitInput);
        continue;
      }
      const CheckResult r = evaluate(c, *actual);
      if (r.passed) {
        ++t.passed;
        t.result(file, c, "passed", *actual);
        continue;
      }
      std::vector<std::string> notes;
      if (update) {
        if (auto v = updated_value(c, *actual)) {
          rewrites[c.line] = {&c, *v};
          ++t.updated;
          t.result(file, c, "updated", *actual);
          continue;
        }
        notes.push_back("--update has no value to write that makes this check pass");
      }
      if (std::string n = stall_note(*report, b); !n.empty()) notes.push_back(n);
      t.say("error",
            {file, c.line,
             fmt::format("{}: expected {}, got {}", c.path, describe_expectation(c), r.got),
             notes});
      t.result(file, c, "failed", *actual);
      t.fail(kExitMismatch);
    }
  }
  if (rewrites.empty()) return;
  std::vector<std::string> lines = lines_of(text);
  for (const auto& [line, change] : rewrites) {
    const auto& [c, value] = change;
    lines[static_cast<size_t>(line - 1)].replace(c->value_column, c->expected_text.size(), value);
    t.say("updated", {file, line, fmt::format("{} -> {}", c->expected_text, value), {}});
  }
  if (const std::string e = write_lines(file, lines, text.ends_with('\n')); !e.empty()) {
    t.say("error", {file, 0, e, {}});
    t.fail(kExitInput);
  }
}

}  // namespace

int check_command(const CheckFlags& f) {
  Tally t;
  t.json = f.json;
  t.slow = f.slow;
  t.timeout = f.timeout;
  t.max_checks = f.max_checks;
  std::vector<std::string> files;
  for (const std::string& p : f.paths) {
    std::error_code ec;
    if (!fs::is_directory(p, ec)) {
      files.push_back(p);
      continue;
    }
    std::vector<std::string> found;
    for (fs::recursive_directory_iterator it(p, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().extension() == ".asm" && it->is_regular_file(ec))
        found.push_back(it->path().string());
    if (ec) {
      t.say("error", {p, 0, fmt::format("cannot read the directory: {}", ec.message()), {}});
      t.fail(kExitInput);
    } else if (found.empty()) {
      // Most likely a CI job pointed at the wrong folder: passing would hide that.
      t.say("error", {p, 0, "no *.asm files in this directory", {}});
      t.fail(kExitInput);
    }
    std::sort(found.begin(), found.end());
    files.insert(files.end(), found.begin(), found.end());
  }
  // A file named twice (itself and in its directory) is checked, and updated, once.
  std::set<fs::path> seen;
  for (const std::string& file : files) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(file, ec);
    if (seen.insert(ec ? fs::path(file) : canonical).second) check_file(file, f.update, t);
  }
  // --strict: a line that is not read is as bad as a broken one.
  if (f.strict && t.warnings > 0) t.code = std::max(t.code, kExitInput);
  if (t.json) {
    std::cout << json_text({{"schema", kJsonSchemaVersion},
                            {"p5sim_version", P5SIM_VERSION},
                            {"passed", t.passed},
                            {"failed", t.failed},
                            {"updated", t.updated},
                            {"warnings", t.warnings},
                            {"exit_code", t.code},
                            {"messages", t.messages},
                            {"checks", t.checks},
                            {"runs", t.runs}});
    return t.code;
  }
  std::string summary = fmt::format("{} passed, {} failed", t.passed, t.failed);
  if (t.updated > 0) summary += fmt::format(", {} updated", t.updated);
  if (t.warnings > 0)
    summary += fmt::format(", {} warning{}", t.warnings, t.warnings == 1 ? "" : "s");
  fmt::print("{}\n", summary);
  return t.code;
}

}  // namespace p5::cli
