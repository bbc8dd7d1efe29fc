#pragma once
// Shared by the tests that check written files: a file's bytes, and the temporaries
// (`NAME.tmp-PID`, solver/io/atomic_file.hpp) left in a folder.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace adl::testing {

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline int temporaries_in(const std::filesystem::path& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) ++n;
  return n;
}

}  // namespace adl::testing
