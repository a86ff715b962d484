#pragma once
// Sweep spec files (YAML; docs/sweeps.md): which scenarios, which seeds, which scenario keys to
// vary (a grid, or random draws), and the check a CI job applies. Every mistake is located:
// file:line:column and key, like a scenario file.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vochart::io {

/// Where something stands in the spec file, for errors found later (a scenario that does not
/// load, a value the scenario refuses). Line and column are 1-based.
struct SpecMark {
  int line = 0;
  int column = 0;
};

/// A scenario entry as written: a file, a folder of *.yaml, `embedded` (every embedded
/// scenario) or `embedded:<file name>`.
struct SweepScenarioEntry {
  std::string path;  ///< resolved against the spec's folder unless absolute or embedded
  SpecMark mark;
};

/// One value of a varied key, as YAML text (`400`, `colreg`), passed to the scenario loader as
/// the override `path=text`.
struct SweepValue {
  std::string text;
  SpecMark mark;
};

/// A scenario key to vary, by the path `--set` takes (`safety_radius_m`, `targets[1].speed_kn`).
struct SweepParameter {
  std::string path;
  SpecMark mark;
  std::vector<SweepValue> values;  ///< grid values; with sample:, the choices drawn from
  /// With sample: a range [min, max] drawn uniformly instead of a list of values.
  std::optional<double> min, max;
  bool integer = false;  ///< draw whole numbers in [min, max]
};

/// `sample: {count, seed}`: that many parameter sets drawn instead of the grid.
struct SweepSample {
  std::size_t count = 0;
  std::uint64_t seed = 1;
};

/// What `--check` tests in every cell (scenario × parameter set).
struct SweepCheck {
  double max_violation_rate = 0.0;  ///< the rate (or its bound) must not exceed this
  bool wilson_upper = false;        ///< test the upper Wilson 95 % bound instead of the rate
  bool colreg = false;              ///< also fail a cell with any COLREG rule failure
};

struct SweepSpec {
  std::string file;  ///< as given: labels errors and outputs
  std::string text;  ///< the file's bytes (outputs record them; merge checks shards agree)
  std::string name;  ///< study name (file stem unless `name:` says)
  std::string title;
  std::vector<SweepScenarioEntry> scenarios;
  SpecMark scenarios_mark;
  std::vector<std::uint64_t> seeds;
  std::optional<std::pair<std::uint64_t, std::uint64_t>> seed_range;  ///< {from, count}
  std::vector<SweepParameter> parameters;                             ///< in file order
  std::optional<SweepSample> sample;
  SweepCheck check;
  bool check_given = false;
  std::size_t worst_listed = 20;  ///< worst runs listed in the report and summary.json
};

/// Most seeds, parameter sets (grid points or draws) and cells of one sweep: generous bounds
/// that keep planning quick and the report readable.
inline constexpr std::size_t kMaxSweepSeeds = 10'000'000;
inline constexpr std::size_t kMaxSweepParameterSets = 100'000;
inline constexpr std::size_t kMaxSweepCells = 100'000;

/// Loads and checks a spec (not its scenarios: the pipeline loads each scenario × parameter set
/// and locates what they refuse at the spec's value). ScenarioError for every mistake.
SweepSpec load_sweep_spec_file(const std::filesystem::path& file);
SweepSpec load_sweep_spec_text(std::string_view text, const std::string& file_label,
                               const std::filesystem::path& folder);

/// The spec's parameter sets, in order: the grid (the last parameter varies fastest), or the
/// sample's draws (seeded, the same numbers on every machine). One text per parameter.
std::vector<std::vector<std::string>> parameter_sets(const SweepSpec& spec);

/// Whether `file` names a sweep spec by its name (`*.sweep.yaml`); folders of scenarios skip
/// these, so a study can live beside the scenarios it runs.
bool is_sweep_spec_name(const std::filesystem::path& file);

}  // namespace vochart::io
