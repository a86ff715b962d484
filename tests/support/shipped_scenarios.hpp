#pragma once
// Every scenario file shipped under scenarios/ (the paper's, the Imazu set and any added later),
// sorted; study specs (*.sweep.yaml) are not scenarios and are left out.

#include <algorithm>
#include <filesystem>
#include <vector>

#include "support/paths.hpp"
#include "vochart/io/sweep_spec.hpp"

namespace vochart::test {

inline std::vector<std::filesystem::path> shipped_scenario_files() {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path root =
      std::filesystem::path(vochart::test::source_dir()) / "scenarios";
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.path().extension() == ".yaml" && !io::is_sweep_spec_name(entry.path()))
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace vochart::test
