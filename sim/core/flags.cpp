#include "core/flags.h"

namespace p5 {

std::string flag_names(FlagSet f) {
  static constexpr struct {
    uint32_t bit;
    const char* name;
  } kNames[] = {{eflags::CF, "cf"}, {eflags::PF, "pf"}, {eflags::AF, "af"}, {eflags::ZF, "zf"},
                {eflags::SF, "sf"}, {eflags::DF, "df"}, {eflags::OF, "of"}};
  std::string out;
  for (auto [bit, name] : kNames) {
    if (!(f.bits() & bit)) continue;
    if (!out.empty()) out += '|';
    out += name;
  }
  return out.empty() ? "-" : out;
}

}  // namespace p5
