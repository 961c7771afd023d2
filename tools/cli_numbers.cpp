#include "tools/cli_numbers.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>

namespace p5::cli {

std::variant<uint64_t, std::string> parse_whole(std::string_view text, uint64_t min, uint64_t max) {
  const std::string shown(text);
  if (text.starts_with('-'))
    return fmt::format("'{}' is negative; the value must be at least {}", shown, min);
  const bool hex = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
  const std::string_view digits = hex ? text.substr(2) : text;
  uint64_t v = 0;
  const char* end = digits.data() + digits.size();
  auto [p, ec] = std::from_chars(digits.data(), end, v, hex ? 16 : 10);
  if (digits.empty() || p != end || (ec != std::errc() && ec != std::errc::result_out_of_range))
    return fmt::format("'{}' is not a whole number (write it in decimal, or in hex as 0x...)",
                       shown);
  if (!hex && digits.size() > 1 && digits[0] == '0')
    return fmt::format("'{}' has a leading zero: write it in decimal without it, or in hex as "
                       "0x... (p5sim does not read C's octal)",
                       shown);
  if (ec == std::errc::result_out_of_range || v > max)
    return fmt::format("'{}' is too large; the value must be at most {}", shown, max);
  if (v < min) return fmt::format("'{}' is too small; the value must be at least {}", shown, min);
  return v;
}

std::variant<uint32_t, std::string> parse_reg_value(std::string_view text) {
  const bool negative = text.starts_with('-');
  auto v = parse_whole(negative ? text.substr(1) : text, 0,
                       negative ? uint64_t{0x80000000} : uint64_t{0xFFFFFFFF});
  if (auto* e = std::get_if<std::string>(&v)) {
    if (!negative) return *e;
    return fmt::format("'{}' is not a 32-bit value: a negative value must be -2147483648 or "
                       "more, in decimal or hex",
                       std::string(text));
  }
  const auto magnitude = static_cast<uint32_t>(std::get<uint64_t>(v));
  return negative ? 0u - magnitude : magnitude;
}

CLI::Validator whole_number(uint64_t min, uint64_t max) {
  return CLI::Validator(
      [min, max](std::string& value) -> std::string {
        auto v = parse_whole(value, min, max);
        if (auto* e = std::get_if<std::string>(&v)) return *e;
        value = std::to_string(std::get<uint64_t>(v));
        return {};
      },
      min == 0 ? std::string() : fmt::format(">= {}", min));
}

void add_memory_limit(CLI::App& command, uint32_t& mib) {
  command
      .add_option("--max-memory", mib,
                  fmt::format("MiB the sandbox allocates for the program's writes, at most "
                              "(default {}); a write past it is a memory fault",
                              mib))
      ->check(whole_number(1, 4096))
      ->type_name("MIB");
}

void add_build_options(CLI::App& command, BuildOptions& build) {
  command.add_option("-I", build.include_dirs,
                     "a folder that %include, #include and .include search (repeatable)");
  command.add_option("-D", build.defines,
                     "NAME[=VALUE] for NASM and the C preprocessor (repeatable)");
  command.add_option("--cflags", build.cflags,
                     fmt::format("GCC's options for a .c source (default \"{}\")", build.cflags));
}

CLI::Validator real_number() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        if (value.empty() || end != value.c_str() + value.size())
          return fmt::format("'{}' is not a number", value);
        if (!std::isfinite(v)) return fmt::format("'{}' is not a finite number", value);
        return {};
      },
      "");
}

}  // namespace p5::cli
