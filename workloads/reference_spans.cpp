#include "workloads/reference_spans.h"

namespace p5::workloads {

// Pixel i of a 24:8 loop: u and v stepped i times by the 24:8 deltas (which drop the low
// 8 bits of dudx, dvdx: the seed's "shaky textures").
TexelPos texel_24_8(const Span& s, int i) {
  const int32_t u = (s.u >> 8) + i * (s.dudx >> 8), v = (s.v >> 8) + i * (s.dvdx >> 8);
  return {(u >> 8) & 0xFF, (v >> 8) & 0xFF};
}

TexelPos texel_16_16(const Span& s, int i) {
  const int32_t u = s.u + i * s.dudx, v = s.v + i * s.dvdx;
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
    u += du;
    v += dv;
  }
  return table;
}

namespace {

int32_t lookup_offset(const Span& s, const std::vector<int32_t>& table, int i) {
  return ((s.u >> 16) & 0xFF) + ((s.v >> 16) & 0xFF) * 256 + table[static_cast<size_t>(i)];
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

std::optional<SpanKind> parse_span_kind(const std::string& name) {
  if (name == "24.8") return SpanKind::Fixed24_8;
  if (name == "16.16") return SpanKind::Fixed16_16;
  if (name == "lookup") return SpanKind::Lookup;
  return std::nullopt;
}
void span_16_16(const Span& s, const Texture& t, Frame& f) { draw(s, t, f, texel_16_16); }

}  // namespace p5::workloads
