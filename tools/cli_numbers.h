#pragma once
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "decode/front_end.h"

namespace p5::cli {

// Numbers on the command line: decimal (10) or hex (0x0A). A leading zero is an error
// rather than C's octal (010 would be 8), and so are signs, junk after the digits and
// values out of range. The error says why, to be shown as "OPTION: error".
std::variant<uint64_t, std::string> parse_whole(std::string_view text, uint64_t min, uint64_t max);

// A 32-bit register value for --reg: a whole number up to 0xFFFFFFFF, or a negative one
// down to -2147483648 as its two's complement (-1 is 0xFFFFFFFF, -320 is 0xFFFFFEC0).
std::variant<uint32_t, std::string> parse_reg_value(std::string_view text);

// A CLI11 check for a whole-number option: parse_whole's rules; the value is passed on in
// decimal, so CLI11's own conversion never sees hex or octal.
CLI::Validator whole_number(uint64_t min, uint64_t max);

// A CLI11 check for a real-number option: a number, and finite.
CLI::Validator real_number();

// --max-memory MIB: the memory the sandbox allocates for a program's writes (run, analyze
// and render alike).
void add_memory_limit(CLI::App& command, uint32_t& mib);

// -I DIR, -D NAME[=VALUE] and --cflags: how a source is built (run, analyze and render
// alike).
void add_build_options(CLI::App& command, BuildOptions& build);

}  // namespace p5::cli
