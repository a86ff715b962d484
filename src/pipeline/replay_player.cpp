#include "vochart/pipeline/replay_player.hpp"

#include <fmt/format.h>

#include "vochart/anim/schedule.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/parallel.hpp"
#include "vochart/image/png_encoder.hpp"
#include "vochart/io/result_writer.hpp"
#include "vochart/io/safe_write.hpp"
#include "vochart/report/scenario_page.hpp"

namespace vochart::pipeline {

void check_replay_spacing(const std::vector<ScenarioInput>& inputs, double every_s,
                          std::string_view option) {
  for (const ScenarioInput& input : inputs) {
    try {
      // pipeline runs record every control instant (simulate's default).
      anim::check_frame_spacing(every_s, input.scenario.control_period_s);
    } catch (const InputError& e) {
      throw InputError(
          fmt::format("{} {:g}: {}: {}", option, every_s, input.scenario.name, e.what()));
    }
  }
}

report::Player build_player(const SimResult& result, const PlayerSettings& settings,
                            const std::filesystem::path& folder, std::size_t threads,
                            const ProgressFn& progress) {
  const std::vector<anim::ReplayFrame> schedule = anim::frame_schedule(result, settings.every_s);
  const anim::ReplayView view = anim::plan_replay_view(result, settings.view);
  const chart::Palette& palette = chart::palette(settings.palette);
  report::Player player;
  player.fps = settings.fps;
  player.every_s = settings.every_s;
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
