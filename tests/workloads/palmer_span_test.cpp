// Sean L. Palmer's packed registers (fatmap.txt section 9) as the reference span emulates
// them: where they agree with 24:8 and where their carries make them differ.
#include <gtest/gtest.h>

#include "workloads/reference_spans.h"

namespace p5::workloads {
namespace {

constexpr int32_t kTexel = 1 << 16;  // one texel in 16:16

// Texel (u, v) holds u: a pixel's value is the u it read.
Texture u_ramp() {
  Texture t;
  for (int v = 0; v < 256; ++v)
    for (int u = 0; u < 256; ++u)
      t.texels[static_cast<size_t>(v * 256 + u)] = static_cast<uint8_t>(u);
  return t;
}

// No negative v step either way (m = 0) and v off the last row: the carries out of u's
// whole part land in dh, which mov dh,bh overwrites.
TEST(PalmerSpan, AgreesWith24_8WithoutANegativeVStepOrTheLastRow) {
  const Span s{5, 10, 40, 3 * kTexel, 7 * kTexel + kTexel / 3, kTexel / 2 + 77, 0};
  const Texture t = u_ramp();
  Frame exact, ltr, rtl;
  span_24_8(s, t, exact);
  span_palmer(s, PalmerDirection::LeftToRight, t, ltr);
  span_palmer(s, PalmerDirection::RightToLeft, t, rtl);
  EXPECT_EQ(ltr.pixels, exact.pixels);
  EXPECT_EQ(rtl.pixels, exact.pixels);
}

// m = 0FFh makes ecx (h + 1) * 2^24 + dv: u's fraction gains 1/256 a pixel, a whole texel
// after 256 pixels.
TEST(PalmerSpan, ANegativeVStepAddsOne256thToUEveryPixel) {
  const Span s{0, 0, 300, 0, 200 * kTexel, 0, -kTexel / 4};
  EXPECT_EQ(texel_palmer(s, PalmerDirection::LeftToRight, 255).u, 0);
  EXPECT_EQ(texel_palmer(s, PalmerDirection::LeftToRight, 256).u, 1);
  EXPECT_EQ(texel_24_8(s, 256).u, 0);
  const Span positive{0, 0, 300, 0, 20 * kTexel, 0, kTexel / 4};
  EXPECT_EQ(texel_palmer(positive, PalmerDirection::LeftToRight, 299).u, 0);
}

// A negative du is H = 0FFh: u's whole part carries out at almost every pixel; with v's
// whole part 255 in dh the carry reaches the texture base, and the rest reads zero.
TEST(PalmerSpan, ACarryOutOfUOnTheLastRowLeavesTheTexture) {
  Texture t;
  t.texels.assign(t.texels.size(), 7);
  const Span last_row{0, 0, 4, 10 * kTexel, 255 * kTexel + kTexel / 2, -kTexel, 0};
  Frame f;
  span_palmer(last_row, PalmerDirection::LeftToRight, t, f);
  EXPECT_EQ(f.at(0, 0), 7);
  EXPECT_EQ(f.at(1, 0), 0);
  EXPECT_EQ(f.at(3, 0), 0);
  Span row_above = last_row;
  row_above.v -= kTexel;
  Frame g;
  span_palmer(row_above, PalmerDirection::LeftToRight, t, g);
  EXPECT_EQ(g.at(3, 0), 7);
}

TEST(PalmerSpan, RightToLeftStartsAtTheLastPixel) {
  // Drawn leftwards a u growing to the right is a negative step: it leaves the texture on
  // the last row from the right end on, which left to right it never does.
  Texture t;
  t.texels.assign(t.texels.size(), 7);
  const Span s{0, 0, 4, 10 * kTexel, 255 * kTexel + kTexel / 2, kTexel, 0};
  Frame rtl, ltr;
  span_palmer(s, PalmerDirection::RightToLeft, t, rtl);
  span_palmer(s, PalmerDirection::LeftToRight, t, ltr);
  EXPECT_EQ(rtl.at(3, 0), 7);
  EXPECT_EQ(rtl.at(0, 0), 0);
  EXPECT_EQ(ltr.at(0, 0), 7);
  EXPECT_EQ(ltr.at(3, 0), 7);
}

TEST(PalmerSpan, ReferenceLinesNameBothDirections) {
  EXPECT_EQ(parse_span_kind("palmer-rtl"), SpanKind::PalmerRightToLeft);
  EXPECT_EQ(parse_span_kind("palmer-ltr"), SpanKind::PalmerLeftToRight);
  EXPECT_EQ(parse_span_kind("palmer"), std::nullopt);
  EXPECT_NE(span_kind_names().find("palmer-rtl"), std::string::npos);
}

}  // namespace
}  // namespace p5::workloads
