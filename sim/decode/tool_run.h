#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace p5 {

// A temporary folder for a tool's outputs, removed with the object.
class TempDir {
 public:
  // Made under the system's temporary folder as PREFIX-XXXXXX; empty path on failure.
  explicit TempDir(const std::string& prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// How an external tool (nasm, as, gcc, ld, objdump) ended.
struct ToolRun {
  bool started = false;  // false: not found on PATH
  int exit_code = -1;    // -1: killed by a signal
  std::string output;    // its stdout, when asked for
  std::string errors;    // its stderr
};
// Runs args[0] from PATH with args, its stderr (and, with keep_output, its stdout) captured
// through files in `dir`; stdout is dropped otherwise.
ToolRun run_tool(const std::vector<std::string>& args, const std::filesystem::path& dir,
                 bool keep_output = false);

// A whole file's bytes; nullopt when it cannot be read.
std::optional<std::string> slurp(const std::string& path);
// A tool's text: its lines (LF or CRLF), and a line's blank-separated words.
std::vector<std::string> split_lines(const std::string& text);
std::vector<std::string> words(const std::string& line);

}  // namespace p5
