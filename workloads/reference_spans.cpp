#include "workloads/reference_spans.h"

#include <utility>

#include "workloads/span_contract.h"

namespace p5::workloads {

// Pixel i of a 24:8 loop: u and v stepped i times by the 24:8 deltas (which drop the low
// 8 bits of dudx, dvdx: the seed's "shaky textures").
TexelPos texel_24_8(const Span& s, int i) {
  const int32_t u = wrap((s.u >> 8) + int64_t{i} * (s.dudx >> 8)),
                v = wrap((s.v >> 8) + int64_t{i} * (s.dvdx >> 8));
  return {(u >> 8) & 0xFF, (v >> 8) & 0xFF};
}

TexelPos texel_16_16(const Span& s, int i) {
  const int32_t u = wrap(s.u + int64_t{i} * s.dudx), v = wrap(s.v + int64_t{i} * s.dvdx);
  return {(u >> 16) & 0xFF, (v >> 16) & 0xFF};
}

namespace {

void draw(const Span& s, const Texture& t, Frame& f, TexelPos (*rule)(const Span&, int)) {
  for (int i = 0; i < s.width; ++i) {
    const TexelPos p = rule(s, i);
    f.at(s.x + i, s.y) = t.at(p.u, p.v);
  }
}

}  // namespace

void span_24_8(const Span& s, const Texture& t, Frame& f) { draw(s, t, f, texel_24_8); }

std::vector<int32_t> lookup_table(const TriangleSetup& t, int length) {
  std::vector<int32_t> table(static_cast<size_t>(length));
  const int32_t du = t.dudx >> 8, dv = t.dvdx >> 8;
  int32_t u = 0, v = 0;
  for (int32_t& entry : table) {
    entry = (v & ~0xFF) | ((u >> 8) & 0xFF);
    u = wrap(int64_t{u} + du);
    v = wrap(int64_t{v} + dv);
  }
  return table;
}

namespace {

int32_t lookup_offset(const Span& s, const std::vector<int32_t>& table, int i) {
  return wrap(((s.u >> 16) & 0xFF) + ((s.v >> 16) & 0xFF) * 256 +
              int64_t{table[static_cast<size_t>(i)]});
}

}  // namespace

void span_lookup(const Span& s, const std::vector<int32_t>& table, const Texture& t, Frame& f) {
  for (int i = 0; i < s.width && i < static_cast<int>(table.size()); ++i) {
    const int32_t at = lookup_offset(s, table, i);
    f.at(s.x + i, s.y) = at >= 0 && at < 256 * 256 ? t.texels[static_cast<size_t>(at)] : 0;
  }
}

TexelPos texel_lookup(const Span& s, const std::vector<int32_t>& table, int i) {
  const int32_t at = lookup_offset(s, table, i);
  return {at & 0xFF, (at >> 8) & 0xFF};
}

namespace {

// Palmer's registers (see span_palmer) at the first pixel the loop draws; step() is one
// pass of its inner loop's arithmetic.
struct PalmerRegisters {
  uint32_t edx, ebx, ecx, ebp;

  PalmerRegisters(const Span& s, PalmerDirection d) {
    // 24:8, wrapping as the asm's 32-bit registers do: only the low 16 bits are packed.
    uint32_t u = static_cast<uint32_t>(s.u >> 8), v = static_cast<uint32_t>(s.v >> 8);
    int32_t du = s.dudx >> 8, dv = s.dvdx >> 8;
    if (d == PalmerDirection::RightToLeft) {
      const uint32_t steps = static_cast<uint32_t>(s.width - 1);
      u += steps * static_cast<uint32_t>(du);
      v += steps * static_cast<uint32_t>(dv);
      du = -du;
      dv = -dv;
    }
    const uint32_t m = dv < 0 ? 0xFF : 0;
    edx = contract::kTexture | (v & 0xFF00) | ((u >> 8) & 0xFF);
    ebx = (u & 0xFF) << 24 | (v & 0xFFFF);
    ecx = (static_cast<uint32_t>(du) & 0xFF) << 24 | m << 16 | (static_cast<uint32_t>(dv) & 0xFFFF);
    ebp = (static_cast<uint32_t>(du) >> 8) & 0xFF;
  }

  // add ebx, ecx / adc edx, ebp / mov dh, bh
  void step() {
    const uint64_t sum = uint64_t{ebx} + ecx;
    ebx = static_cast<uint32_t>(sum);
    edx += ebp + static_cast<uint32_t>(sum >> 32);
    edx = (edx & ~0xFF00u) | (ebx & 0xFF00u);
  }

  uint8_t texel(const Texture& t) const {
    const uint32_t offset = edx - contract::kTexture;
    return offset < 256 * 256 ? t.texels[offset] : 0;
  }
};

// How many steps the loop takes before it draws pixel i (from the left); run right to
// left it starts at the right end. The mapping is its own inverse: step k draws pixel
// palmer_steps_before(s, d, k).
int palmer_steps_before(const Span& s, PalmerDirection d, int i) {
  return d == PalmerDirection::RightToLeft ? s.width - 1 - i : i;
}

}  // namespace

void span_palmer(const Span& s, PalmerDirection d, const Texture& t, Frame& f) {
  PalmerRegisters r(s, d);
  for (int k = 0; k < s.width; ++k, r.step())
    f.at(s.x + palmer_steps_before(s, d, k), s.y) = r.texel(t);
}

TexelPos texel_palmer(const Span& s, PalmerDirection d, int i) {
  PalmerRegisters r(s, d);
  for (int k = palmer_steps_before(s, d, i); k > 0; --k) r.step();
  return {static_cast<int>(r.edx & 0xFF), static_cast<int>((r.edx >> 8) & 0xFF)};
}

namespace {

constexpr std::pair<const char*, SpanKind> kSpanKindNames[] = {
    {"24.8", SpanKind::Fixed24_8},
    {"16.16", SpanKind::Fixed16_16},
    {"lookup", SpanKind::Lookup},
    {"palmer-rtl", SpanKind::PalmerRightToLeft},
    {"palmer-ltr", SpanKind::PalmerLeftToRight},
    {"tiled", SpanKind::Tiled},
    {"perspective-fdiv", SpanKind::PerspectiveFdiv},
    {"perspective-16", SpanKind::Perspective16},
    {"perspective-8", SpanKind::Perspective8},
    {"perspective-4-magic", SpanKind::Perspective4Magic},
    {"perspective-16-unrolled", SpanKind::Perspective16Unrolled},
};

}  // namespace

std::optional<SpanKind> parse_span_kind(const std::string& name) {
  for (const auto& [text, kind] : kSpanKindNames)
    if (name == text) return kind;
  return std::nullopt;
}

std::string span_kind_names() {
  std::string names;
  for (const auto& [text, kind] : kSpanKindNames)
    names += (names.empty() ? "" : ", ") + std::string(text);
  return names;
}
void span_16_16(const Span& s, const Texture& t, Frame& f) { draw(s, t, f, texel_16_16); }

int tiled_offset(int u, int v) {
  u &= 0xFF;
  v &= 0xFF;
  return (u >> 3) << 11 | v << 3 | (u & 7);
}

std::vector<uint8_t> tiled_layout(const Texture& t) {
  std::vector<uint8_t> tiled(t.texels.size());
  for (int v = 0; v < 256; ++v)
    for (int u = 0; u < 256; ++u) tiled[static_cast<size_t>(tiled_offset(u, v))] = t.at(u, v);
  return tiled;
}

void span_tiled(const Span& s, const std::vector<uint8_t>& tiled, Frame& f) {
  for (int i = 0; i < s.width; ++i) {
    const TexelPos p = texel_16_16(s, i);
    f.at(s.x + i, s.y) = tiled[static_cast<size_t>(tiled_offset(p.u, p.v))];
  }
}

}  // namespace p5::workloads
