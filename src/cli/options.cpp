#include "options.hpp"

namespace vochart::cli {

pipeline::Overrides InputOptions::overrides() const {
  pipeline::Overrides out;
  if (seed) out.push_back({"seed", *seed, "--seed " + *seed});
  for (const std::string& s : set) out.push_back(io::parse_set_override(s));
  return out;
}

std::vector<pipeline::ScenarioInput> InputOptions::load() const {
  return pipeline::load_inputs(scenarios, overrides());
}

void add_input_options(CLI::App* command, InputOptions& options) {
  command->add_option("scenarios", options.scenarios, "Scenario files or folders of *.yaml")
      ->required();
  command->add_option(
      "--seed", options.seed,
      "Seed for the target course noise, overriding the scenarios' (= --set seed=N)");
  command
      ->add_option("--set", options.set,
                   "Override a scenario key by its path, validated like the file, e.g. "
                   "--set avoidance.policy=nearest-current --set targets[0].speed_kn=12 "
                   "(repeatable; an empty value unsets an optional key)")
      ->allow_extra_args(false);
}

}  // namespace vochart::cli
