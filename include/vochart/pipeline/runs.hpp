#pragma once
// One scenario run and what it writes. Each command is a list of artifacts made from one
// simulation: the data files, the figures in every format asked for (each display list built
// once), the 3D view, the report page; they run on the pipeline's one thread pool and are
// written safely (temporary file, then rename; a report folder is swapped in when complete).

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "vochart/chart/style.hpp"
#include "vochart/pipeline/figures.hpp"
#include "vochart/pipeline/inputs.hpp"
#include "vochart/pipeline/progress.hpp"
#include "vochart/pipeline/replay_player.hpp"
#include "vochart/render/cairo_render.hpp"
#include "vochart/report/templates.hpp"
#include "vochart/scene3d/spacetime_builder.hpp"
#include "vochart/sim/result.hpp"

namespace vochart::pipeline {

/// The default number of threads: every core.
std::size_t default_threads();

// --- simulate --------------------------------------------------------------------------------

/// Writes folder/{trajectory.csv, events.json, summary.json} for one run.
void write_simulation_files(const SimResult& result, const std::filesystem::path& folder);

/// Simulates and writes the data files into output_dir/<name>/; returns the run.
SimResult simulate_scenario(const ScenarioInput& input, const std::filesystem::path& output_dir);

// --- render ----------------------------------------------------------------------------------

struct RenderSettings {
  std::filesystem::path output_dir = "output";
  std::vector<const FigureFormat*> formats;            ///< empty: every format
  render::RenderOptions render;                        ///< palette, DPI, PNG compression
  chart::FigurePreset preset;                          ///< the composite's and the plots' page
  std::optional<std::vector<double>> frame_times_s;    ///< explicit key frames; else the run's
  std::optional<scene3d::SpacetimeOptions> spacetime;  ///< also the 3D view
  std::size_t threads = 0;                             ///< 0: every core
};

struct RenderOutcome {
  std::string name;
  std::filesystem::path folder;
  std::size_t keyframes = 0;
  std::size_t plots = 0;
  bool spacetime = false;
};

/// Simulates and writes the key frames, composite and plots (and the 3D view) into
/// output_dir/<name>/. InputError when an explicit frame lies after the end of the run.
RenderOutcome render_scenario(const ScenarioInput& input, const RenderSettings& settings);

// --- report and batch ------------------------------------------------------------------------

struct ReportSettings {
  std::filesystem::path output_dir = "output";
  std::string palette = "day";
  bool spacetime = true;                 ///< add the 3D view when the build has it
  std::optional<PlayerSettings> replay;  ///< add the replay player
  std::size_t threads = 0;               ///< 0: every core
  bool junit_times = false;  ///< batch: wall-clock times in junit.xml (else it is deterministic)
};

/// What a report leaves for a batch's index: the run's facts (its instants are released once
/// the page is written, so a batch holds the facts of many runs, not their histories).
struct ScenarioReport {
  SimResult result;
  std::string folder;  ///< relative to the output folder
  std::string thumbnail_data_uri;
  double run_time_s = 0.0;  ///< wall time to simulate and write
};

/// InputError unless each input's report folder in settings.output_dir is missing or holds only
/// what vochart writes there: a report replaces its folder whole, and must not take a folder of
/// the user's that happens to have the scenario's name (checked before anything runs).
void require_report_folders(std::span<const ScenarioInput> inputs, const ReportSettings& settings);

/// One self-contained page with every figure and data file beside it, in output_dir/<name>/,
/// replacing the folder there only when all of it is written. It checks its own folder as
/// require_report_folders does; a caller of several calls that first, so none is written when
/// one would be refused.
ScenarioReport report_scenario(const ScenarioInput& input, const ReportSettings& settings,
                               const report::Templates& templates);

struct BatchOutcome {
  std::vector<ScenarioReport> reports;  ///< in input order
  std::size_t failed = 0;               ///< scenarios whose verdict is not pass
  std::filesystem::path index;          ///< output_dir/index.html
};

/// A report for every input, scenarios in parallel, then output_dir/index.html, summary.json
/// and junit.xml. `progress` hears of each scenario as it is done.
BatchOutcome run_batch(const std::vector<ScenarioInput>& inputs, const ReportSettings& settings,
                       const report::Templates& templates, const ProgressFn& progress = {});

}  // namespace vochart::pipeline
