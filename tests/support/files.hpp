#pragma once
// Files for tests: a fresh private folder, and a file's bytes.

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "support/temp_path.hpp"

namespace vochart::test {

/// A file's bytes; empty when it cannot be read.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// An empty folder of that name under the temporary folder, private to this test process (test
/// runs of several builds on one machine do not share it).
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = temp_path(name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace vochart::test
