// Reading a whole file in tests (byte-for-byte comparisons of rendered frames, text checks).
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace ryan::test {

// The file's bytes; empty when it cannot be read.
inline std::string fileBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace ryan::test
