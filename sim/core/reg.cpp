#include "core/reg.h"

namespace p5 {

std::string_view gpr_name(uint8_t gpr) {
  static constexpr std::string_view kNames[] = {"eax", "ecx", "edx", "ebx",
                                                "esp", "ebp", "esi", "edi"};
  return gpr < kGprCount ? kNames[gpr] : "?";
}

std::string_view reg_name(RegRef r) {
  static constexpr std::string_view kByte[] = {"al", "cl", "dl", "bl", "ah", "ch", "dh", "bh"};
  static constexpr std::string_view kWord[] = {"ax", "cx", "dx", "bx", "sp", "bp", "si", "di"};
  if (!r.valid()) return "?";
  switch (r.lane) {
    case Lane::Low8: return kByte[r.gpr];
    case Lane::High8: return kByte[r.gpr + 4];
    case Lane::Word: return kWord[r.gpr];
    case Lane::Dword: return gpr_name(r.gpr);
  }
  return "?";
}

}  // namespace p5
