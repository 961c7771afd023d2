#include "tools/check_command.h"

#include <fmt/format.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "report/checks.h"
#include "tools/render_command.h"

extern char** environ;

namespace p5::cli {
namespace {

namespace fs = std::filesystem;

struct Child {
  int exit_code = kExitAborted;
  std::string out, err;
};

// Runs this executable with args and collects what it prints.
Child run_self(const std::vector<std::string>& args) {
  Child c;
  std::array<int, 2> out_pipe{}, err_pipe{};
  if (pipe(out_pipe.data()) != 0 || pipe(err_pipe.data()) != 0) {
    c.err = "cannot create a pipe";
    return c;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) posix_spawn_file_actions_addclose(&actions, fd);
  const std::string self = fs::read_symlink("/proc/self/exe").string();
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
  while (spawned == 0 && open_fds > 0) {
    if (poll(fds.data(), fds.size(), -1) < 0) break;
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
  int status = 0;
  waitpid(pid, &status, 0);
  c.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : kExitAborted;
  return c;
}

// The p5sim arguments of a RUN line: `%s` stands for the file; without it the file is what
// analyze times or the loop render draws.
std::vector<std::string> run_arguments(const RunBlock& b, const std::string& file) {
  std::vector<std::string> args;
  bool named = false;
  for (const auto& a : b.args) {
    std::string s = a;
    for (size_t at; (at = s.find("%s")) != std::string::npos;) {
      s.replace(at, 2, file);
      named = true;
    }
    args.push_back(s);
  }
  if (!named) {
    if (args[0] == "render") args.insert(args.begin() + 1, {"--loop", file});
    else args.insert(args.begin() + 1, file);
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
  if (top.empty()) return fmt::format("no stall cycles per {}", unit);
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

struct Tally {
  int passed = 0, failed = 0, code = kExitOk;
  void fail(int c) {
    ++failed;
    code = std::max(code, c);
  }
};

void print_diag(const std::string& file, int line, const std::string& message,
                const std::vector<std::string>& notes) {
  fmt::print("{}:{}: error: {}\n", file, line, message);
  for (const auto& n : notes) fmt::print("{}:{}: note: {}\n", file, line, n);
}

// One file: its RUN blocks run and checked; failing values rewritten when update is set.
void check_file(const std::string& file, bool update, Tally& t) {
  std::ifstream in(file);
  if (!in) {
    fmt::print("{}: error: cannot read the file\n", file);
    t.fail(kExitInput);
    return;
  }
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  auto parsed = parse_checks(file, text);
  if (auto* d = std::get_if<Diag>(&parsed)) {
    fmt::print("{}", d->format());
    t.fail(kExitInput);
    return;
  }
  const auto& blocks = std::get<std::vector<RunBlock>>(parsed);
  if (blocks.empty()) {
    fmt::print("{}: error: no '; RUN:' lines\n", file);
    t.fail(kExitInput);
    return;
  }
  std::map<int, std::pair<size_t, std::string>> rewrites;  // line -> (column, new value)
  std::map<int, std::string> old_values;
  for (const RunBlock& b : blocks) {
    if (b.checks.empty()) {
      print_diag(file, b.line, "a RUN line without CHECK lines under it", {});
      t.fail(kExitInput);
      continue;
    }
    const Child child = run_self(run_arguments(b, file));
    nlohmann::json report = nlohmann::json::parse(child.out, nullptr, false);
    // Render exits 1 on mismatching pixels with its report printed: the checks decide.
    const bool usable = !report.is_discarded() && report.is_object() && !report.contains("error") &&
                        (child.exit_code == kExitOk || child.exit_code == kExitMismatch);
    if (!usable) {
      std::vector<std::string> notes = lines_of(child.err);
      if (notes.empty()) notes.push_back(fmt::format("p5sim {} exited with code {}", b.args[0], child.exit_code));
      print_diag(file, b.line, fmt::format("the RUN line failed (exit code {})", child.exit_code), notes);
      for (size_t i = 0; i < b.checks.size(); ++i)
        t.fail(child.exit_code == kExitAborted ? kExitAborted : kExitInput);
      continue;
    }
    for (const Check& c : b.checks) {
      const nlohmann::json* actual = json_at(report, c.path);
      if (!actual) {
        print_diag(file, c.line, fmt::format("{}: no such key in the report", c.path), {});
        t.fail(kExitInput);
        continue;
      }
      const CheckResult r = evaluate(c, *actual);
      if (r.passed) {
        ++t.passed;
        continue;
      }
      if (update) {
        rewrites[c.line] = {c.value_column, updated_value(c, *actual)};
        old_values[c.line] = c.expected_text;
        ++t.passed;
        continue;
      }
      std::vector<std::string> notes;
      if (std::string n = stall_note(report, b); !n.empty()) notes.push_back(n);
      print_diag(file, c.line, fmt::format("{}: expected {}, got {}", c.path, describe_expectation(c), r.got),
                 notes);
      t.fail(kExitMismatch);
    }
  }
  if (rewrites.empty()) return;
  std::vector<std::string> lines = lines_of(text);
  for (const auto& [line, change] : rewrites) {
    std::string& l = lines[static_cast<size_t>(line - 1)];
    l.replace(change.first, old_values[line].size(), change.second);
    fmt::print("{}:{}: updated: {} -> {}\n", file, line, old_values[line], change.second);
  }
  std::ofstream out(file, std::ios::trunc);
  for (size_t i = 0; i < lines.size(); ++i) out << lines[i] << (i + 1 < lines.size() || text.ends_with('\n') ? "\n" : "");
  if (!out) {
    fmt::print("{}: error: cannot write the file\n", file);
    t.fail(kExitInput);
  }
}

}  // namespace

int check_command(const CheckFlags& f) {
  std::vector<std::string> files;
  for (const std::string& p : f.paths) {
    if (fs::is_directory(p)) {
      std::vector<std::string> found;
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file() && e.path().extension() == ".asm") found.push_back(e.path().string());
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else {
      files.push_back(p);
    }
  }
  Tally t;
  for (const std::string& file : files) check_file(file, f.update, t);
  fmt::print("{} passed, {} failed\n", t.passed, t.failed);
  return t.code;
}

}  // namespace p5::cli
