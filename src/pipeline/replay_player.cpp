#include "vochart/pipeline/replay_player.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "vochart/anim/schedule.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/parallel.hpp"
#include "vochart/image/png_encoder.hpp"
#include "vochart/io/result_writer.hpp"
#include "vochart/io/safe_write.hpp"
#include "vochart/report/scenario_page.hpp"

namespace vochart::pipeline {

std::size_t player_frame_count(double end_s, double every_s) {
  return static_cast<std::size_t>(std::floor(end_s / every_s + 1e-9)) + 1;
}

double widened_spacing_s(double every_s, double end_s) {
  if (player_frame_count(end_s, every_s) <= kMaxEmbeddedFrames) return every_s;
  // The count fits once end / spacing < cap: from the multiple just below that, step up (the
  // count's rounding decides the last step).
  double m = std::max(1.0, std::floor(end_s / (static_cast<double>(kMaxEmbeddedFrames) * every_s)));
  while (player_frame_count(end_s, m * every_s) > kMaxEmbeddedFrames) m += 1.0;
  return m * every_s;
}

void check_replay_spacing(const std::vector<ScenarioInput>& inputs, double every_s,
                          std::string_view option, bool embedded_as_given) {
  for (const ScenarioInput& input : inputs) {
    const Scenario& sc = input.scenario;
    try {
      // pipeline runs record every control instant (simulate's default).
      anim::check_frame_spacing(every_s, sc.control_period_s);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{} {:g}: {}: {}", option, every_s, sc.name, e.what()));
    }
    const std::size_t frames = player_frame_count(sc.duration_s, every_s);
    if (embedded_as_given && frames > kMaxEmbeddedFrames) {
      throw InputError(fmt::format(
          "{} {:g}: {}: {} frames over its {:g} s, more than the {} a page embeds; take {} {:g} "
          "or more, or --frames-beside",
          option, every_s, sc.name, frames, sc.duration_s, kMaxEmbeddedFrames, option,
          widened_spacing_s(every_s, sc.duration_s)));
    }
  }
}

report::Player build_player(const SimResult& result, const PlayerSettings& settings,
                            const std::filesystem::path& folder, std::size_t threads,
                            const ProgressFn& progress) {
  const double every_s = settings.widen && !settings.frames_beside
                             ? widened_spacing_s(settings.every_s, result.end_s())
                             : settings.every_s;
  const std::vector<anim::ReplayFrame> schedule = anim::frame_schedule(result, every_s);
  const anim::ReplayView view = anim::plan_replay_view(result, settings.view);
  const chart::Palette& palette = chart::palette(settings.palette);
  report::Player player;
  player.fps = settings.fps;
  player.every_s = every_s;
  player.width_px = settings.size.width_px;
  player.height_px = settings.size.height_px;
  player.linked_frames = settings.frames_beside;
  player.frames.resize(schedule.size());
  for (const anim::ReplayMarker& m : anim::replay_markers(result, schedule))
    player.markers.push_back({m.label, m.t_s, m.frame, m.reason});
  if (settings.frames_beside) io::output_folder(folder, "frames");
  run_parallel(schedule.size(), threads, [&](std::size_t i) {
    const anim::ReplayFrame& f = schedule[i];
    // Fast compression: on an hour-long run (360 frames of 640 x 480) max makes the page only
    // 17 % smaller (27.1 against 32.6 MB) for five times the CPU time (16 s against 3.1 s).
    thread_local image::Raster raster;  // reused: see render::rasterize_into
    anim::render_frame_into(anim::build_replay_frame(result, f, view), palette, settings.size,
                            raster);
    const std::string png = image::encode_png(raster, image::PngCompression::Fast);
    report::PlayerFrame& out = player.frames[i];
    out.t_s = f.t_s;
    if (settings.frames_beside) {
      const std::string name = fmt::format("frames/{:04d}.png", i);
      io::write_file_atomic(folder / name, png);
      out.src = name;
    } else {
      out.src = report::data_uri("image/png", png);
    }
    if (progress) progress(schedule.size(), fmt::format("player frame t = {:.0f} s", f.t_s));
  });
  return player;
}

}  // namespace vochart::pipeline
