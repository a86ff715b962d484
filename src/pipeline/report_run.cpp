#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <mutex>
#include <numeric>

#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/chart/palette.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/parallel.hpp"
#include "vochart/io/result_writer.hpp"
#include "vochart/io/safe_write.hpp"
#include "vochart/pipeline/runs.hpp"
#include "vochart/render3d/gl_context.hpp"
#include "vochart/render3d/spacetime.hpp"
#include "vochart/report/batch_outputs.hpp"
#include "vochart/report/narrative.hpp"
#include "vochart/report/scenario_page.hpp"
#include "vochart/sim/simulator.hpp"

namespace vochart::pipeline {

namespace {

namespace fs = std::filesystem;

std::string figure_caption(const std::string& stem) {
  if (stem == "composite")
    return "The key frames (a)–(d) as one figure, as in the paper's Fig. 4 and 5.";
  static const std::map<std::string, std::string> plots{
      {"plot-course", "Course ψ and demanded course ψd; key frames marked."},
      {"plot-rudder", "Rudder angle δ and demanded rudder δd."},
      {"plot-range", "Range to each target with the safety radius R and the CPAs."},
      {"plot-dcpa", "DCPA of each target for the current own velocity."},
      {"plot-tcpa", "TCPA of each target for the current own velocity."}};
  const auto it = plots.find(stem);
  return it == plots.end() ? stem : it->second;
}

constexpr const char* kBatchFiles[] = {"index.html", "summary.json", "junit.xml"};

// The report's 3D view.
scene3d::SpacetimeOptions report_spacetime_view() {
  scene3d::SpacetimeOptions view;
  view.width_px = 1280;
  view.height_px = 960;
  return view;
}

constexpr const char* kSpacetimeCaption =
    "Space-time view: north and east on the ground, time rising; the own track passes the "
    "cylinders swept by the targets' safety circles.";

// The figures' SVG text, kept for the page (data URIs), filled from worker threads.
class SvgStore {
 public:
  void put(const std::string& stem, std::string svg) {
    const std::lock_guard lock(mutex_);
    svgs_[stem] = std::move(svg);
  }
  const std::string& at(const std::string& stem) const { return svgs_.at(stem); }

 private:
  std::mutex mutex_;
  std::map<std::string, std::string> svgs_;
};

// Every file of the folder, for the page's list of links.
std::vector<report::Link> file_links(const std::vector<Figure>& figures, bool spacetime) {
  std::vector<report::Link> links;
  if (spacetime) links.push_back({"spacetime.png", "spacetime.png"});
  for (const Figure& figure : figures) {
    for (const FigureFormat& f : figure_formats()) {
      const std::string file = figure.stem + "." + std::string(f.extension);
      links.push_back({file, file});
    }
  }
  for (const char* data : {"trajectory.csv", "events.json", "summary.json"})
    links.push_back({data, data});
  return links;
}

// The scenarios by their estimated work, most first (ties in input order): the last ones a
// worker takes are then the shortest, and the workers finish together.
std::vector<std::size_t> longest_first(const std::vector<ScenarioInput>& inputs) {
  std::vector<double> work;
  for (const ScenarioInput& in : inputs) {
    const Scenario& s = in.scenario;
    work.push_back(s.duration_s / s.control_period_s * static_cast<double>(1 + s.targets.size()));
  }
  std::vector<std::size_t> order(inputs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return work[a] > work[b]; });
  return order;
}

}  // namespace

ScenarioReport report_scenario(const ScenarioInput& input, const ReportSettings& settings,
                               const report::Templates& templates) {
  const auto start = std::chrono::steady_clock::now();
  ScenarioReport out{simulate(input.scenario), input.folder, {}, 0.0};
  const SimResult& r = out.result;
  io::StagedFolder folder(settings.output_dir / out.folder);
  const std::size_t threads = settings.threads == 0 ? default_threads() : settings.threads;

  render::RenderOptions ro;
  ro.palette = chart::palette(settings.palette).name();
  std::vector<const FigureFormat*> formats;
  for (const FigureFormat& f : figure_formats()) formats.push_back(&f);
  const FigureFormat* svg = &figure_format("svg");
  const std::vector<Figure> figures =
      scenario_figures(r, r.keyframes, chart::figure_preset("double"));

  // Every artifact but the page at once: the 3D view first (the longest job, and the first call
  // loads the GL library), each figure in every format, the data files and the thumbnail; then
  // the page, which embeds them.
  report::ScenarioPage page;
  SvgStore svgs;
  constexpr std::size_t spacetime_job = 0, data_job = 1, thumbnail_job = 2, figure_jobs = 3;
  run_parallel(figure_jobs + figures.size(), threads, [&](std::size_t i) {
    if (i >= figure_jobs) {
      const Figure& figure = figures[i - figure_jobs];
      svgs.put(figure.stem, write_figure(figure, folder.path(), formats, ro, svg));
    } else if (i == data_job) {
      write_simulation_files(r, folder.path());
    } else if (i == spacetime_job && settings.spacetime && render3d::is_available()) {
      const std::string png =
          render3d::render_spacetime_png(r, report_spacetime_view(), chart::palette(ro.palette));
      io::write_file_atomic(folder.path() / "spacetime.png", png);
      page.spacetime = report::Figure{report::data_uri("image/png", png), kSpacetimeCaption};
    } else if (i == thumbnail_job && !r.keyframes.empty()) {
      // Twice the index's 180 px, for high-density screens.
      out.thumbnail_data_uri =
          report::data_uri("image/png", thumbnail_png(r, r.keyframes.back(), ro, 360));
    }
  });
  if (settings.replay) {
    PlayerSettings player = *settings.replay;
    player.palette = ro.palette;
    page.replay = build_player(r, player, folder.path(), threads);
  }

  page.result = &r;
  page.origin = input.origin;
  page.tool_version = tool_version();
  for (const KeyFrame& k : r.keyframes) {
    page.keyframes.push_back(
        {report::data_uri("image/svg+xml", svgs.at(std::string("frame-") + k.label)),
         report::keyframe_caption(r, k)});
  }
  for (const Figure& figure : figures) {
    const report::Figure f{report::data_uri("image/svg+xml", svgs.at(figure.stem)),
                           figure_caption(figure.stem)};
    if (figure.stem == "composite") page.composite = f;
    if (figure.stem.rfind("plot-", 0) == 0) page.plots.push_back(f);
  }
  page.files = file_links(figures, page.spacetime.has_value());
  io::write_file_atomic(folder.path() / "index.html",
                        report::render_scenario_page(page, templates));
  folder.commit();
  out.run_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

BatchOutcome run_batch(const std::vector<ScenarioInput>& inputs, const ReportSettings& settings,
                       const report::Templates& templates, const ProgressFn& progress) {
  BatchOutcome outcome;
  outcome.reports.resize(inputs.size());
  const std::size_t threads = settings.threads == 0 ? default_threads() : settings.threads;
  // The index files describe one whole batch and are written last: an earlier batch's are
  // removed first, so a batch that stops part way leaves no index that disagrees with the
  // folders (the caller holds the output folder's lock, so no other batch writes meanwhile).
  for (const char* file : kBatchFiles) {
    std::error_code ec;
    std::filesystem::remove(settings.output_dir / file, ec);
  }
  // Scenarios in parallel, each on one thread: with many scenarios that keeps every core busy
  // without nesting pools.
  ReportSettings one = settings;
  one.threads = 1;
  const std::vector<std::size_t> order = longest_first(inputs);
  // Loading the GL library and making its context takes a quarter of a second, under the lock
  // every 3D view takes: as a job of its own it runs beside the first scenarios, where else
  // the second worker would wait for it at its first view.
  const std::size_t gl_jobs = settings.spacetime && inputs.size() > 1 ? 1 : 0;
  run_parallel(gl_jobs + inputs.size(), threads, [&](std::size_t job) {
    if (job < gl_jobs) {
      try {
        render3d::prepare_spacetime(report_spacetime_view());
      } catch (const InputError&) {  // the scenarios' own views say why
      }
      return;
    }
    const std::size_t i = order[job - gl_jobs];
    ScenarioReport report = report_scenario(inputs[i], one, templates);
    // The page is written: keep the facts, release the history (its memory too: `= {}` would
    // assign an empty list and keep the capacity, tens of megabytes per scenario).
    report.result.instants = InstantHistory();
    if (progress) {
      progress(inputs.size(), fmt::format("{} {}", report.result.scenario.name,
                                          verdict_status_name(report.result.verdict.status)));
    }
    outcome.reports[i] = std::move(report);
  });

  std::vector<report::BatchEntry> entries;
  for (const ScenarioReport& r : outcome.reports) {
    entries.push_back({&r.result, "", r.folder, r.thumbnail_data_uri, r.run_time_s});
    outcome.failed += r.result.verdict.pass() ? 0 : 1;
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) entries[i].origin = inputs[i].origin;
  io::write_file_atomic(settings.output_dir / "summary.json",
                        report::batch_summary_json(entries, tool_version()));
  io::write_file_atomic(settings.output_dir / "junit.xml",
                        report::junit_xml(entries, settings.junit_times));
  outcome.index = settings.output_dir / "index.html";
  io::write_file_atomic(
      outcome.index,
      report::render_index_page(entries, templates, "vochart scenarios", tool_version()));
  return outcome;
}

}  // namespace vochart::pipeline
