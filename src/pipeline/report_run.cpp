#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <numeric>
#include <optional>

#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/chart/palette.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/parallel.hpp"
#include "vochart/io/commit_queue.hpp"
#include "vochart/io/output_names.hpp"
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

// A scenario's report written into its staging folder, not yet committed.
struct StagedReport {
  ScenarioReport report;
  std::unique_ptr<io::StagedFolder> folder;
};

// One scenario's report as jobs of a queue (queue_report); shared by its jobs.
struct ReportWork {
  const ScenarioInput* input = nullptr;
  const ReportSettings* settings = nullptr;
  const report::Templates* templates = nullptr;
  std::size_t replay_threads = 1;
  std::function<void(StagedReport&)> done;  ///< called with the written report
  std::exception_ptr* error = nullptr;      ///< where a failure goes
  std::mutex error_mutex;
  std::size_t error_step = 0;  ///< the step *error comes from: the lowest that failed

  std::chrono::steady_clock::time_point start;
  StagedReport staged;
  render::RenderOptions ro;
  std::vector<Figure> figures;
  SvgStore svgs;
  report::ScenarioPage page;
  std::atomic<std::size_t> left{0};  ///< artifact jobs not yet done

  // The failure of step `step` (0 the simulation, 1 + i artifact i, then the page): of several,
  // the lowest step's is kept, whichever thread failed first.
  void fail(std::exception_ptr e, std::size_t step) {
    const std::lock_guard lock(error_mutex);
    if (!*error || step < error_step) {
      *error = std::move(e);
      error_step = step;
    }
  }
  bool failed() {
    const std::lock_guard lock(error_mutex);
    return *error != nullptr;
  }
};

// The artifacts besides the page, in the order they are queued: the 3D view first (the longest
// job, and the first call loads the GL library), the data files, the thumbnail, each figure in
// every format.
constexpr std::size_t kSpacetimeJob = 0, kDataJob = 1, kThumbnailJob = 2, kFigureJobs = 3;

void write_artifact(ReportWork& w, std::size_t i) {
  const SimResult& r = w.staged.report.result;
  const fs::path& folder = w.staged.folder->path();
  if (i >= kFigureJobs) {
    static const std::vector<const FigureFormat*> formats = [] {
      std::vector<const FigureFormat*> all;
      for (const FigureFormat& f : figure_formats()) all.push_back(&f);
      return all;
    }();
    const Figure& figure = w.figures[i - kFigureJobs];
    w.svgs.put(figure.stem, write_figure(figure, folder, formats, w.ro, &figure_format("svg")));
  } else if (i == kDataJob) {
    write_simulation_files(r, folder);
  } else if (i == kSpacetimeJob && w.settings->spacetime && render3d::is_available()) {
    const std::string png =
        render3d::render_spacetime_png(r, report_spacetime_view(), chart::palette(w.ro.palette));
    io::write_file_atomic(folder / "spacetime.png", png);
    w.page.spacetime = report::Figure{report::data_uri("image/png", png), kSpacetimeCaption};
  } else if (i == kThumbnailJob && !r.keyframes.empty()) {
    // Twice the index's 180 px, for high-density screens.
    w.staged.report.thumbnail_data_uri =
        report::data_uri("image/png", thumbnail_png(r, r.keyframes.back(), w.ro, 360));
  }
}

// After the last artifact: the replay when asked, then the page, which embeds the figures.
void write_page(ReportWork& w) {
  const SimResult& r = w.staged.report.result;
  const fs::path& folder = w.staged.folder->path();
  report::ScenarioPage& page = w.page;
  if (w.settings->replay) {
    PlayerSettings player = *w.settings->replay;
    player.palette = w.ro.palette;
    page.replay = build_player(r, player, folder, w.replay_threads);
  }
  page.result = &r;
  page.origin = w.input->origin;
  page.tool_version = tool_version();
  for (const KeyFrame& k : r.keyframes) {
    page.keyframes.push_back(
        {report::data_uri("image/svg+xml", w.svgs.at(std::string("frame-") + k.label)),
         report::keyframe_caption(r, k)});
  }
  for (const Figure& figure : w.figures) {
    const report::Figure f{report::data_uri("image/svg+xml", w.svgs.at(figure.stem)),
                           figure_caption(figure.stem)};
    if (figure.stem == "composite") page.composite = f;
    if (figure.stem.rfind("plot-", 0) == 0) page.plots.push_back(f);
  }
  page.files = file_links(w.figures, page.spacetime.has_value());
  io::write_file_atomic(folder / "index.html", report::render_scenario_page(page, *w.templates));
  w.staged.report.run_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - w.start).count();
  w.done(w.staged);
}

// Queues one scenario's report on `jobs`: a job that simulates and then queues the artifacts,
// each a job of its own for whichever thread is free, the last of them writing the page. The
// written report goes to `done`, uncommitted; a failure to `error`.
void queue_report(JobQueue& jobs, const std::shared_ptr<ReportWork>& work) {
  jobs.add([&jobs, work] {
    ReportWork& w = *work;
    try {
      w.start = std::chrono::steady_clock::now();
      // One statement each: GCC 12 destroys a braced temporary twice when a later element
      // throws (the folder refusing a planted link).
      w.staged.report.result = simulate(w.input->scenario);
      w.staged.report.folder = w.input->folder;
      w.staged.folder =
          std::make_unique<io::StagedFolder>(w.settings->output_dir / w.input->folder);
      w.ro.palette = chart::palette(w.settings->palette).name();
      const SimResult& r = w.staged.report.result;
      w.figures = scenario_figures(r, r.keyframes, chart::figure_preset("double"));
    } catch (...) {
      w.fail(std::current_exception(), 0);
      return;
    }
    const std::size_t n = kFigureJobs + w.figures.size();
    w.left = n;
    std::vector<JobQueue::Job> artifacts;
    for (std::size_t i = 0; i < n; ++i) {
      artifacts.push_back([work, i] {
        try {
          write_artifact(*work, i);
        } catch (...) {
          work->fail(std::current_exception(), 1 + i);
        }
        if (work->left.fetch_sub(1) != 1 || work->failed()) return;
        try {
          write_page(*work);
        } catch (...) {
          work->fail(std::current_exception(), 1 + work->figures.size() + kFigureJobs);
        }
      });
    }
    jobs.add_next(std::move(artifacts));
  });
}

std::shared_ptr<ReportWork> report_work(const ScenarioInput& input, const ReportSettings& settings,
                                        const report::Templates& templates,
                                        std::exception_ptr& error) {
  auto work = std::make_shared<ReportWork>();
  work->input = &input;
  work->settings = &settings;
  work->templates = &templates;
  work->error = &error;
  return work;
}

}  // namespace

void require_report_folders(std::span<const ScenarioInput> inputs, const ReportSettings& settings) {
  for (const ScenarioInput& input : inputs)
    io::require_replaceable(settings.output_dir / input.folder, io::is_scenario_output_name);
}

ScenarioReport report_scenario(const ScenarioInput& input, const ReportSettings& settings,
                               const report::Templates& templates) {
  require_report_folders({&input, 1}, settings);
  const std::size_t threads = settings.threads == 0 ? default_threads() : settings.threads;
  std::exception_ptr error;
  std::optional<StagedReport> written;
  JobQueue jobs;
  std::shared_ptr<ReportWork> work = report_work(input, settings, templates, error);
  work->replay_threads = threads;
  work->done = [&](StagedReport& staged) { written = std::move(staged); };
  queue_report(jobs, work);
  jobs.run(threads);
  if (error) std::rethrow_exception(error);
  written->folder->commit();
  return std::move(written->report);
}

BatchOutcome run_batch(const std::vector<ScenarioInput>& inputs, const ReportSettings& settings,
                       const report::Templates& templates, const ProgressFn& progress) {
  BatchOutcome outcome;
  outcome.reports.resize(inputs.size());
  require_report_folders(inputs, settings);
  const std::size_t threads = settings.threads == 0 ? default_threads() : settings.threads;
  // The index files describe one whole batch and are written last: an earlier batch's are
  // removed first, so a batch that stops part way leaves no index that disagrees with the
  // folders (the caller holds the output folder's lock, so no other batch writes meanwhile).
  for (const char* file : kBatchFiles) {
    std::error_code ec;
    std::filesystem::remove(settings.output_dir / file, ec);
  }
  JobQueue jobs;
  // Loading the GL library and making its context takes a quarter of a second, under the lock
  // every 3D view takes: as a job of its own it runs beside the first scenario, where else the
  // second thread would wait for it at its first view.
  if (settings.spacetime && inputs.size() > 1) {
    jobs.add([] {
      try {
        render3d::prepare_spacetime(report_spacetime_view());
      } catch (const InputError&) {  // the scenarios' own views say why
      }
    });
  }
  // Each scenario's failure, from its jobs or from its commit: the lowest-numbered is thrown.
  // Declared before the commit queue, whose destructor may still write commit errors.
  std::vector<std::exception_ptr> errors(inputs.size()), commit_errors(inputs.size());
  // The disk's work overlaps the next scenarios': the threads stage, another thread commits.
  io::CommitQueue commits;
  for (const std::size_t i : longest_first(inputs)) {
    std::shared_ptr<ReportWork> work = report_work(inputs[i], settings, templates, errors[i]);
    work->done = [&, i](StagedReport& staged) {
      ScenarioReport& report = staged.report;
      // The page is written: keep the facts, release the history (its memory too: `= {}` would
      // assign an empty list and keep the capacity, tens of megabytes per scenario).
      report.result.instants = InstantHistory();
      if (progress) {
        progress(inputs.size(), fmt::format("{} {}", report.result.scenario.name,
                                            verdict_status_name(report.result.verdict.status)));
      }
      commits.push(std::move(staged.folder), &commit_errors[i]);
      outcome.reports[i] = std::move(report);
    };
    queue_report(jobs, work);
  }
  jobs.run(threads);
  const bool computed = std::none_of(errors.begin(), errors.end(),
                                     [](const std::exception_ptr& e) { return e != nullptr; });
  std::vector<report::BatchEntry> entries;
  std::string summary, junit, index;
  if (computed) {  // made while the last folders are committed, written once they are
    for (const ScenarioReport& r : outcome.reports) {
      entries.push_back({&r.result, "", r.folder, r.thumbnail_data_uri, r.run_time_s});
      outcome.failed += r.result.verdict.pass() ? 0 : 1;
    }
    for (std::size_t i = 0; i < inputs.size(); ++i) entries[i].origin = inputs[i].origin;
    summary = report::batch_summary_json(entries, tool_version());
    junit = report::junit_xml(entries, settings.junit_times);
    index = report::render_index_page(entries, templates, "vochart scenarios", tool_version());
  }
  commits.finish();
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    if (errors[i]) std::rethrow_exception(errors[i]);
    if (commit_errors[i]) std::rethrow_exception(commit_errors[i]);
  }
  io::write_file_atomic(settings.output_dir / "summary.json", summary);
  io::write_file_atomic(settings.output_dir / "junit.xml", junit);
  outcome.index = settings.output_dir / "index.html";
  io::write_file_atomic(outcome.index, index);
  return outcome;
}

}  // namespace vochart::pipeline
