#include "animate_command.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <iostream>

#include "app.hpp"
#include "progress.hpp"
#include "vochart/anim/replay_view.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/io/safe_write.hpp"
#include "vochart/pipeline/animate.hpp"
#include "vochart/pipeline/replay_player.hpp"
#include "vochart/report/templates.hpp"

namespace vochart::cli {

CLI::App* add_animate_subcommand(CLI::App& app, AnimateOptions& o) {
  auto* cmd = app.add_subcommand(
      "animate", "Replay whole runs: MP4 (ffmpeg), animated PNG and an HTML player");
  add_input_options(cmd, o.inputs);
  cmd->add_option("-o,--output", o.output_dir,
                  "Output folder (default: output); writes DIR/<name>/replay.*");
  cmd->add_option("--fps", o.fps, "Playback frames per second (default 10)")
      ->check(CLI::Range(1, 60));
  cmd->add_option("--every", o.every_s,
                  "Simulated seconds per frame (default 5), a whole number of control periods; "
                  "key frames are marks in the HTML player");
  cmd->add_option("--speed", o.speed,
                  "Simulated seconds per second of playback; sets --every to speed/fps");
  cmd->add_option("--format", o.formats,
                  "Comma-separated: mp4, apng, html (default: mp4 and html; apng without ffmpeg)");
  cmd->add_option("--size", o.size,
                  "Video and APNG frame size WxH in px (default 1280x960; other ratios "
                  "letterboxed)");
  cmd->add_option("--player-size", o.player_size,
                  "HTML player frame size WxH in px (default 640x480)");
  cmd->add_flag("--frames-beside", o.frames_beside,
                "HTML: write frames/NNNN.png beside replay.html, not embedded");
  cmd->add_option("--palette", o.palette, "day, dusk, night or print (default: day)");
  cmd->add_option("--view", o.view,
                  "auto, fit (every ship over the whole run) or follow (centred on the own ship); "
                  "default auto: fit unless that shrinks the safety circles below 1.5 mm");
  cmd->add_option("-j,--jobs", o.jobs, "Rendering threads (default: every core)")
      ->check(CLI::Range(1, 256));
  return cmd;
}

int run_animate(const AnimateOptions& o) {
  if (o.every_s && o.speed)
    throw InputError("--every and --speed both set the frame spacing: give one");
  pipeline::AnimateSettings s;
  s.output_dir = o.output_dir;
  s.fps = o.fps;
  s.every_s = o.speed ? *o.speed / o.fps : o.every_s.value_or(5.0);
  // The spacing --speed gives is checked as --speed: the user never typed an --every.
  if (o.speed && !(s.every_s >= 0.1 && std::isfinite(s.every_s))) {
    throw InputError(
        fmt::format("--speed {:g}: at --fps {} it is a frame every {:g} s; it must be "
                    "at least 0.1 s (one control period), so --speed at least {:g}",
                    *o.speed, o.fps, s.every_s, 0.1 * o.fps));
  }
  s.size = anim::parse_frame_size(o.size, "--size");
  s.player_size = anim::parse_frame_size(o.player_size, "--player-size");
  s.formats = pipeline::parse_replay_formats(o.formats);
  s.frames_beside = o.frames_beside;
  s.palette = o.palette;
  s.view = anim::parse_replay_view(o.view, "--view");
  s.threads = o.jobs;
  pipeline::validate(s);
  if (!s.formats.note.empty()) std::cerr << "vochart: " << s.formats.note << "\n";
  const report::Templates templates = report::load_templates(std::nullopt);
  const bool terminal = stderr_is_terminal();

  const std::vector<pipeline::ScenarioInput> inputs = o.inputs.load();
  pipeline::check_replay_spacing(inputs, s.every_s, o.speed ? "--speed/--fps" : "--every",
                                 s.formats.html && !s.frames_beside);
  const io::OutputLock lock(o.output_dir);
  for (const pipeline::ScenarioInput& input : inputs) {
    std::optional<Progress> bar;
    pipeline::ProgressFn progress;
    if (terminal) {
      bar.emplace(0, true);
      progress = [&](std::size_t total, const std::string& what) { bar->done(what, total); };
    }
    const pipeline::AnimateOutcome r = pipeline::animate_scenario(input, s, templates, progress);
    if (bar) bar->finish();
    std::cout << fmt::format("{}: {} frames ({:g} s apart, {} fps, {:g}x, view {}) -> {}/{{{}}}\n",
                             r.name, r.frames, s.every_s, s.fps, s.every_s * s.fps,
                             anim::replay_view_name(r.view), r.folder.string(),
                             fmt::join(r.written, ","));
  }
  return kExitOk;
}

}  // namespace vochart::cli
