#include "timing/cache_tags.h"

namespace p5 {

CacheTags::CacheTags(uint32_t size_bytes, uint32_t ways, uint32_t line_bytes)
    : line_bytes_(line_bytes), line_shift_(static_cast<uint32_t>(__builtin_ctz(line_bytes))),
      sets_(size_bytes / line_bytes / ways), ways_per_set_(ways),
      ways_(static_cast<size_t>(sets_) * ways), mru_(sets_, 0) {}

void CacheTags::make_mru(size_t way) {
  ways_[way].used = ++clock_;
  mru_[way / ways_per_set_] = static_cast<uint32_t>(way % ways_per_set_);
}

bool CacheTags::access_other_way(Addr a, bool write) {
  const int w = find(a);
  if (w < 0) return false;
  make_mru(static_cast<size_t>(w));
  if (write) ways_[static_cast<size_t>(w)].dirty = true;
  return true;
}

std::optional<CacheTags::Evicted> CacheTags::fill(Addr a) {
  if (access(a, false)) return std::nullopt;
  const size_t first = static_cast<size_t>(set_of(a)) * ways_per_set_;
  size_t victim = first;
  for (size_t w = first; w < first + ways_per_set_; ++w) {
    if (!ways_[w].valid) {
      victim = w;
      break;
    }
    if (ways_[w].used < ways_[victim].used) victim = w;
  }
  Way& way = ways_[victim];
  std::optional<Evicted> evicted;
  if (way.valid) evicted = Evicted{way.line, way.dirty};
  way = {line_of(a), true, false, 0};
  make_mru(victim);
  return evicted;
}

bool CacheTags::invalidate(Addr a) {
  const int w = find(a);
  if (w < 0) return false;
  ways_[static_cast<size_t>(w)].valid = false;
  return true;
}

}  // namespace p5
