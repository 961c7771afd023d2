#pragma once
// For targets whose code under test reads a file: the input written to a file of this
// process (parallel fuzzers do not share it), to be removed once read.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace p5::fuzz {

inline std::string input_file(const uint8_t* data, size_t size, const std::string& extension) {
  const std::string path = "/tmp/p5sim-fuzz-" + std::to_string(getpid()) + extension;
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace p5::fuzz
