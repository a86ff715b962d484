#pragma once
// Scenario files (YAML; schema in docs/scenario-format.md). The only place that sees yaml-cpp.

#include <filesystem>
#include <string>
#include <string_view>

#include "vochart/sim/scenario.hpp"

namespace vochart::io {

/// Loads and validates a scenario file. Throws ScenarioError (file, line, column, key) for every
/// mistake, InputError when the file cannot be read.
Scenario load_scenario_file(const std::filesystem::path& file);

/// The same from text; `file_label` names the source in error messages.
Scenario load_scenario_text(std::string_view text, const std::string& file_label);

}  // namespace vochart::io
