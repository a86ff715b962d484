#include <fmt/format.h>

#include "vochart/chart/palette.hpp"
#include "vochart/chart/plots.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/parallel.hpp"
#include "vochart/io/result_writer.hpp"
#include "vochart/io/safe_write.hpp"
#include "vochart/pipeline/runs.hpp"
#include "vochart/render3d/spacetime.hpp"
#include "vochart/sim/simulator.hpp"

namespace vochart::pipeline {

std::size_t default_threads() { return default_jobs(); }

RenderOutcome render_scenario(const ScenarioInput& input, const RenderSettings& settings) {
  const std::optional<std::vector<double>>& times = settings.frame_times_s;
  if (times && !times->empty() && times->back() > input.scenario.duration_s) {
    throw InputError(fmt::format("{}: --frames {} s lies after the end of the run ({} s)",
                                 input.origin, times->back(), input.scenario.duration_s));
  }
  // Times asked for are the run's key frames, as a scenario's keyframes_s would be, so every
  // figure (and its framing) is of them.
  Scenario scenario = input.scenario;
  if (times) scenario.keyframe_times_s = *times;
  const SimResult result = simulate(scenario);
  const std::vector<KeyFrame>& frames = result.keyframes;
  const auto folder = io::output_folder(settings.output_dir, input.folder);
  std::vector<const FigureFormat*> formats = settings.formats;
  if (formats.empty()) {
    for (const FigureFormat& f : figure_formats()) formats.push_back(&f);
  }

  const std::vector<Figure> figures = scenario_figures(result, frames, settings.preset);
  const std::size_t threads = settings.threads == 0 ? default_threads() : settings.threads;
  // The 3D view is one more job beside the figures, so it overlaps with them.
  const std::size_t jobs = figures.size() + (settings.spacetime ? 1 : 0);
  run_parallel(jobs, threads, [&](std::size_t i) {
    if (i < figures.size()) {
      write_figure(figures[i], folder, formats, settings.render);
      return;
    }
    io::write_file_atomic(folder / "spacetime.png",
                          render3d::render_spacetime_png(result, *settings.spacetime,
                                                         chart::palette(settings.render.palette),
                                                         settings.render.png));
  });
  return {result.scenario.name, folder, frames.size(), chart::all_plot_kinds().size(),
          settings.spacetime.has_value()};
}

}  // namespace vochart::pipeline
