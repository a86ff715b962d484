#include "report_command.hpp"

#include <fmt/format.h>

#include <iostream>

#include "app.hpp"
#include "progress.hpp"
#include "vochart/anim/frame_raster.hpp"
#include "vochart/anim/replay_view.hpp"
#include "vochart/chart/palette.hpp"
#include "vochart/io/safe_write.hpp"
#include "vochart/pipeline/runs.hpp"
#include "vochart/report/narrative.hpp"
#include "vochart/report/templates.hpp"

namespace vochart::cli {

namespace {

void add_common_options(CLI::App* cmd, ReportOptions& o) {
  add_input_options(cmd, o.inputs);
  cmd->add_option("-o,--output", o.output_dir, "Output folder (default: output)");
  cmd->add_option("--templates", o.templates,
                  "Folder with scenario.html.mustache, index.html.mustache, style.css");
  cmd->add_option("--palette", o.palette, "day, dusk, night or print (default: day)");
  cmd->add_option("--player-every", o.player_every_s,
                  "Replay player: simulated seconds per frame (default 10, wider for a run "
                  "too long to embed at most 720 frames)")
      ->check(CLI::Range(0.1, 1e6));
  cmd->add_option("--player-size", o.player_size,
                  "Replay player frame size WxH in px (default 640x480)");
  cmd->add_option("--player-view", o.player_view,
                  "Replay player framing: auto, fit (the whole run) or follow (the own ship); "
                  "default auto");
  cmd->add_flag(
      "--frames-beside", o.frames_beside,
      "Replay player frames as frames/NNNN.png beside index.html (relative links), not embedded");
}

constexpr double kPlayerEveryS = 10.0;

void check_player_spacing(const std::vector<pipeline::ScenarioInput>& inputs,
                          const ReportOptions& o) {
  pipeline::check_replay_spacing(inputs, o.player_every_s.value_or(kPlayerEveryS), "--player-every",
                                 o.player_every_s && !o.frames_beside);
}

// Every option is checked here, before anything is simulated or written.
pipeline::ReportSettings settings_of(const ReportOptions& o) {
  pipeline::ReportSettings s;
  s.output_dir = o.output_dir;
  s.palette = chart::palette(o.palette).name();
  s.threads = o.jobs;
  s.junit_times = o.junit_times;
  const anim::FrameSize player_size = anim::parse_frame_size(o.player_size, "--player-size");
  const anim::ReplayViewMode view = anim::parse_replay_view(o.player_view, "--player-view");
  if (o.replay) {
    s.replay = pipeline::PlayerSettings{o.player_every_s.value_or(kPlayerEveryS),
                                        10,
                                        player_size,
                                        o.frames_beside,
                                        s.palette,
                                        view,
                                        !o.player_every_s};
  }
  return s;
}

int batch(const std::vector<pipeline::ScenarioInput>& inputs, const ReportOptions& o) {
  const pipeline::ReportSettings settings = settings_of(o);
  if (o.replay) check_player_spacing(inputs, o);
  const report::Templates templates = report::load_templates(o.templates);
  const io::OutputLock lock(o.output_dir);
  Progress progress(inputs.size(), stderr_is_terminal());
  const pipeline::BatchOutcome outcome =
      pipeline::run_batch(inputs, settings, templates,
                          [&](std::size_t, const std::string& what) { progress.done(what); });
  progress.finish();
  std::size_t colreg_failed = 0;
  for (const pipeline::ScenarioReport& r : outcome.reports)
    colreg_failed += r.result.colreg.failures() > 0 ? 1 : 0;
  std::cout << fmt::format(
      "{} scenarios, {} failed{} -> {}\n", outcome.reports.size(), outcome.failed,
      o.check_colreg ? fmt::format(", {} with COLREG rule failures", colreg_failed) : "",
      outcome.index.string());
  const bool check_failed = (o.check || o.check_colreg) && outcome.failed > 0;
  return check_failed || (o.check_colreg && colreg_failed > 0) ? kExitCheckFailed : kExitOk;
}

}  // namespace

CLI::App* add_report_subcommand(CLI::App& app, ReportOptions& o) {
  o.replay = true;  // one page: worth the few seconds; a batch asks with --replay
  auto* cmd = app.add_subcommand(
      "report", "Simulate, render and write a self-contained HTML page per scenario");
  add_common_options(cmd, o);
  cmd->add_flag("!--no-replay", o.replay, "Leave the replay player out of the page");
  return cmd;
}

CLI::App* add_batch_subcommand(CLI::App& app, ReportOptions& o) {
  auto* cmd = app.add_subcommand(
      "batch", "Reports for many scenarios in parallel, with index.html, summary.json, junit.xml");
  add_common_options(cmd, o);
  cmd->add_option("-j,--jobs", o.jobs, "Scenarios run at once (default: every core)")
      ->check(CLI::Range(1, 256));
  cmd->add_flag("--check", o.check,
                "Exit 1 when any scenario failed (a distance below R, no admissible course or a "
                "numerical failure)");
  cmd->add_flag("--check-colreg", o.check_colreg,
                "As --check, and exit 1 when a COLREG rule check failed in any scenario too");
  cmd->add_flag("--replay", o.replay,
                "Add the replay player to every page (slower; off by default in a batch)");
  cmd->add_flag(
      "--junit-times", o.junit_times,
      "Write each scenario's wall-clock time into junit.xml (then it differs run to run)");
  return cmd;
}

int run_report(const ReportOptions& o) {
  const pipeline::ReportSettings settings = settings_of(o);
  const report::Templates templates = report::load_templates(o.templates);
  const std::vector<pipeline::ScenarioInput> inputs = o.inputs.load();
  if (o.replay) check_player_spacing(inputs, o);
  const io::OutputLock lock(o.output_dir);
  pipeline::require_report_folders(inputs, settings);
  for (const pipeline::ScenarioInput& input : inputs) {
    const pipeline::ScenarioReport r = pipeline::report_scenario(input, settings, templates);
    std::cout << fmt::format("{}: {} -> {}\n", r.result.scenario.name,
                             report::verdict_text(r.result),
                             (o.output_dir / r.folder / "index.html").string());
  }
  return kExitOk;
}

int run_batch(const ReportOptions& o) { return batch(o.inputs.load(), o); }

int run_default(const std::filesystem::path& output_dir) {
  ReportOptions o;
  o.output_dir = output_dir;
  return batch(pipeline::load_embedded(), o);
}

}  // namespace vochart::cli
