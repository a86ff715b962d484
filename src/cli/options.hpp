#pragma once
// Options every scenario command shares: the scenarios and the overrides applied to each.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vochart/pipeline/inputs.hpp"

namespace vochart::cli {

struct InputOptions {
  std::vector<std::string> scenarios;
  /// As typed: checked as `--set seed=…` is, so that "-5" or "0x10" are refused as in a file.
  std::optional<std::string> seed;
  std::vector<std::string> set;  ///< KEY=VALUE overrides

  /// --seed and --set as overrides (InputError for a malformed --set).
  pipeline::Overrides overrides() const;
  /// Loads the scenarios with the overrides applied (throws InputErrors for bad files).
  std::vector<pipeline::ScenarioInput> load() const;
};

/// Adds the positional scenarios, --seed and --set to a subcommand.
void add_input_options(CLI::App* command, InputOptions& options);

}  // namespace vochart::cli
