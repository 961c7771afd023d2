#pragma once
#include <cstdint>

// The span contract between `p5sim render` and a loop's `span` routine; asm/span_contract.inc
// declares the same addresses for the asm side and the two must agree.
namespace p5::workloads::contract {

inline constexpr uint32_t kTexture = 0x00500000;  // 64 KiB aligned
// The frame buffer, row by row: 320x200 bytes unless `render --size`, up to kFrameBytes.
inline constexpr uint32_t kFrame = 0x00600000;
inline constexpr uint32_t kFrameBytes = 0x00100000;
// Below the texture: in the same L1 and L2 sets as 0x00620000, where it was when the
// frame was always 320x200, so that the figures stay those of that layout.
inline constexpr uint32_t kVars = 0x004E0000;
inline constexpr uint32_t kSpanDest = kVars + 0;
inline constexpr uint32_t kSpanWidth = kVars + 4;
inline constexpr uint32_t kLeftU = kVars + 8;
inline constexpr uint32_t kLeftV = kVars + 12;
inline constexpr uint32_t kDudx = kVars + 16;
inline constexpr uint32_t kDvdx = kVars + 20;
inline constexpr uint32_t kDu = kVars + 24;
inline constexpr uint32_t kDv = kVars + 28;
inline constexpr uint32_t kTextureVar = kVars + 32;
inline constexpr uint32_t kTableVar = kVars + 36;
inline constexpr uint32_t kTableLength = kVars + 40;
inline constexpr uint32_t kSpanY = kVars + 44;
// The perspective loops' floats (workloads/perspective.h): 1/z, u/z, v/z at the first
// pixel, then their steps per pixel.
inline constexpr uint32_t kLeftW = kVars + 48;
inline constexpr uint32_t kLeftUW = kVars + 52;
inline constexpr uint32_t kLeftVW = kVars + 56;
inline constexpr uint32_t kDwdx = kVars + 60;
inline constexpr uint32_t kDuwdx = kVars + 64;
inline constexpr uint32_t kDvwdx = kVars + 68;
// A triangle routine's (render --triangle): the corners, x y u v each (u, v 26:6), in
// the scene's order; the prestep flag; the clip rectangle; the frame's row in bytes.
inline constexpr uint32_t kTriCorners = kVars + 128;
inline constexpr uint32_t kTriPrestep = kVars + 176;
inline constexpr uint32_t kClipLeft = kVars + 180;
inline constexpr uint32_t kClipTop = kVars + 184;
inline constexpr uint32_t kClipRight = kVars + 188;
inline constexpr uint32_t kClipBottom = kVars + 192;
inline constexpr uint32_t kFrameWidth = kVars + 196;
inline constexpr uint32_t kTable = 0x00700000;  // per-triangle tables (section 13)

}  // namespace p5::workloads::contract
