#pragma once
// The scenarios a command runs: files, folders of *.yaml, or the embedded default, every one
// loaded and validated, and the command's overrides applied, before anything is written.

#include <filesystem>
#include <string>
#include <vector>

#include "vochart/io/overrides.hpp"
#include "vochart/sim/scenario.hpp"

namespace vochart::pipeline {

struct ScenarioInput {
  std::string origin;  ///< the file it came from, or "embedded:<file name>"
  Scenario scenario;   ///< with the overrides applied
  std::string folder;  ///< its output folder's name, unique among the inputs (io/output_names)
};

/// What a command changes in every scenario it runs (`--seed N` is the override `seed=N`),
/// applied to each file's YAML before it is validated, so every output records the values used.
using Overrides = std::vector<io::SetOverride>;

/// The scenario files an argument names: itself, or a folder's *.yaml files, sorted,
/// recursively, leaving out sweep specs (*.sweep.yaml). InputError for a folder without any.
std::vector<std::filesystem::path> scenario_files(const std::string& argument);

/// Loads every argument (a file; a folder, as scenario_files expands it; or
/// `embedded:<file name>`, one embedded scenario), each file once, in the order first named (a
/// folder and its subfolder, or one file by two paths, do not run it twice). Every bad input is
/// reported: throws InputErrors with one line per error when any failed.
std::vector<ScenarioInput> load_inputs(const std::vector<std::string>& arguments,
                                       const Overrides& overrides = {});

/// The embedded scenarios (every file of scenarios/: the paper's two first, then the Imazu set).
std::vector<ScenarioInput> load_embedded(const Overrides& overrides = {});

}  // namespace vochart::pipeline
