#include <fmt/format.h>

#include <cmath>
#include <memory>

#include "vochart/anim/apng_writer.hpp"
#include "vochart/anim/ffmpeg_writer.hpp"
#include "vochart/anim/schedule.hpp"
#include "vochart/chart/palette.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/parallel.hpp"
#include "vochart/image/png_encoder.hpp"
#include "vochart/io/result_writer.hpp"
#include "vochart/io/safe_write.hpp"
#include "vochart/pipeline/animate.hpp"
#include "vochart/pipeline/replay_player.hpp"
#include "vochart/pipeline/runs.hpp"
#include "vochart/report/player.hpp"
#include "vochart/sim/simulator.hpp"

namespace vochart::pipeline {

namespace {

// What one worker makes of one frame.
struct RenderedFrame {
  image::Raster video;    ///< for ffmpeg
  std::string apng_data;  ///< the frame's zlib stream
};

}  // namespace

ReplayFormats parse_replay_formats(std::string_view spec) {
  ReplayFormats f;
  if (spec == "auto") {
    f.mp4 = anim::ffmpeg_available();
    f.apng = !f.mp4;
    f.html = true;
    if (!f.mp4) f.note = "ffmpeg is not installed: writing replay.png (APNG) instead of replay.mp4";
    return f;
  }
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t comma = std::min(spec.find(',', start), spec.size());
    const std::string name(spec.substr(start, comma - start));
    start = comma + 1;
    if (name == "mp4") {
      f.mp4 = true;
    } else if (name == "apng") {
      f.apng = true;
    } else if (name == "html") {
      f.html = true;
    } else if (name == "webp" || name == "gif") {
      throw InputError("--format " + name +
                       " is not written; the animated-image format is apng (replay.png)");
    } else {
      throw InputError("--format: unknown format '" + name + "' (known: mp4, apng, html)");
    }
  }
  if (f.mp4 && !anim::ffmpeg_available()) throw InputError(anim::kFfmpegMissingMessage);
  return f;
}

void validate(const AnimateSettings& s) {
  if (!(s.every_s >= 0.1 && std::isfinite(s.every_s))) {
    throw InputError(fmt::format(
        "--every {} s is out of range (at least 0.1 s, one control period)", s.every_s));
  }
  chart::palette(s.palette);
  if (s.formats.mp4 && (s.size.width_px % 2 != 0 || s.size.height_px % 2 != 0)) {
    throw InputError(fmt::format("--size {}x{}: mp4 (H.264) needs an even width and height",
                                 s.size.width_px, s.size.height_px));
  }
}

AnimateOutcome animate_scenario(const ScenarioInput& input, const AnimateSettings& s,
                                const report::Templates& templates, const ProgressFn& progress) {
  const chart::Palette& palette = chart::palette(s.palette);
  const std::size_t threads = s.threads == 0 ? default_threads() : s.threads;
  const SimResult result = simulate(input.scenario);
  const std::vector<anim::ReplayFrame> frames = anim::frame_schedule(result, s.every_s);
  const anim::ReplayView view = anim::plan_replay_view(result, s.view);
  AnimateOutcome out{result.scenario.name,
                     io::output_folder(s.output_dir, input.folder),
                     frames.size(),
                     view.mode,
                     {}};

  if (s.formats.mp4 || s.formats.apng) {
    std::unique_ptr<anim::FfmpegWriter> video;
    if (s.formats.mp4)
      video = std::make_unique<anim::FfmpegWriter>(out.folder / "replay.mp4", s.size, s.fps);
    anim::ApngWriter apng(s.size, s.fps);
    run_ordered<RenderedFrame>(
        frames.size(), threads,
        [&](std::size_t i, RenderedFrame& r) {
          anim::render_frame_into(anim::build_replay_frame(result, frames[i], view), palette,
                                  s.size, r.video);
          if (s.formats.apng) r.apng_data = image::png_image_data(r.video);
        },
        [&](std::size_t i, RenderedFrame& r) {
          if (video) video->write(r.video);
          if (s.formats.apng) apng.add_frame(std::move(r.apng_data));
          if (progress)
            progress(frames.size(), fmt::format("{} t = {:.0f} s", out.name, frames[i].t_s));
        });
    if (video) {
      video->finish();
      out.written.push_back("replay.mp4");
    }
    if (s.formats.apng) {
      io::write_file_atomic(out.folder / "replay.png", apng.bytes());
      out.written.push_back("replay.png");
    }
  }
  if (s.formats.html) {
    // The decided mode, so that the player frames the run as the video does.
    const PlayerSettings player{s.every_s,       s.fps,          s.player_size,
                                s.frames_beside, palette.name(), view.mode};
    const report::Player built = build_player(result, player, out.folder, threads);
    io::write_file_atomic(
        out.folder / "replay.html",
        report::render_replay_page(built, result, templates, input.origin, tool_version()));
    out.written.push_back("replay.html");
  }
  return out;
}

}  // namespace vochart::pipeline
