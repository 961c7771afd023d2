#pragma once
#include <optional>
#include <string>
#include <vector>

#include "workloads/reference_spans.h"

namespace p5::workloads {

// Procedural textures: checker (8x8 squares), xor (u ^ v), noise (seeded, blurred).
std::vector<std::string> texture_names();
std::optional<Texture> builtin_texture(const std::string& name);

}  // namespace p5::workloads
