#pragma once
// The runs of a sweep, private to the pipeline: every scenario × parameter set loaded once and
// validated (a cell), and the runs numbered cell-major, seeds fastest, so that run ids, shards
// and the order of runs.csv are the same wherever the sweep runs.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "vochart/io/overrides.hpp"
#include "vochart/io/sweep_spec.hpp"
#include "vochart/sim/scenario.hpp"

namespace vochart::pipeline {

/// One scenario × parameter set: the scenario as loaded with the set's overrides.
struct SweepCell {
  std::size_t source = 0;  ///< index into SweepPlan::sources
  std::size_t set = 0;     ///< index into SweepPlan::sets
  Scenario scenario;       ///< with the set's overrides applied
  std::vector<io::SetOverride> overrides;
};

/// A scenario file of the sweep: where it came from and its text (read once).
struct SweepSource {
  std::string origin;  ///< file path, or embedded:<file name>
  std::string text;
};

struct SweepPlan {
  io::SweepSpec spec;
  std::vector<SweepSource> sources;
  std::vector<std::vector<std::string>> sets;  ///< per set: one value text per parameter
  std::vector<SweepCell> cells;                ///< sources × sets, source-major

  std::size_t runs_total() const { return cells.size() * spec.seeds.size(); }
  std::size_t cell_of(std::size_t run) const { return run / spec.seeds.size(); }
  std::uint64_t seed_of(std::size_t run) const { return spec.seeds[run % spec.seeds.size()]; }
  /// The scenario of a run: its cell's, with the run's seed.
  Scenario scenario_of(std::size_t run) const;
  /// The command that reproduces a run with every instant recorded:
  /// `vochart report FILE --seed N --set PATH=VALUE ...`, quoted for a POSIX shell.
  std::string command_of(std::size_t run) const;
};

/// Loads every scenario of the spec with every parameter set. Throws InputErrors (one line
/// each, located in the spec where a value is refused) before anything runs.
SweepPlan plan_sweep(io::SweepSpec spec);

/// `text` quoted for a POSIX shell when it needs to be (single quotes).
std::string shell_quoted(const std::string& text);

}  // namespace vochart::pipeline
