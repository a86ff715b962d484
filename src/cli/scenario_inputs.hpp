#pragma once
// Turning command-line arguments into scenarios: files, folders of *.yaml, or the embedded
// default. Every scenario is loaded and validated before anything is written.

#include <filesystem>
#include <string>
#include <vector>

#include "vochart/sim/scenario.hpp"

namespace vochart::cli {

struct LoadedScenario {
  std::string origin;  ///< the file it came from, or "embedded:<name>"
  Scenario scenario;
};

/// Loads every argument (a folder contributes its *.yaml files, sorted, recursively). Errors are
/// printed one per line; throws InputError naming how many failed when any did.
std::vector<LoadedScenario> load_inputs(const std::vector<std::string>& arguments);

/// The embedded scenarios (every file of scenarios/: the paper's two first, then the Imazu set).
std::vector<LoadedScenario> load_embedded();

/// A folder name for a scenario name that cannot climb out of the output folder: letters,
/// digits, '.', '-' and '_' kept, anything else '_', no leading dot.
std::string safe_folder_name(const std::string& scenario_name);

}  // namespace vochart::cli
