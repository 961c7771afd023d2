#pragma once
#include <cstdint>

namespace p5 {

using Addr = uint32_t;
using Cycle = uint64_t;

// Where user code is loaded and where the stack starts unless the user says otherwise.
inline constexpr Addr kLoadAddress = 0x00400000;
inline constexpr Addr kInitialEsp = 0x00800000;
// Pushed as the entry routine's return address: returning to it ends a run.
inline constexpr Addr kReturnSentinel = 0xFFFFFFF0;

}  // namespace p5
