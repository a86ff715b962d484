// Replay speed (goal: 600 frames at 1280 × 720 to MP4 in ≤ 10 s on two cores).
// Run: build/<dir>/bench/vochart_bench --benchmark_filter=Anim
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "vochart/anim/ffmpeg_writer.hpp"
#include "vochart/anim/frame_raster.hpp"
#include "vochart/anim/replay_view.hpp"
#include "vochart/anim/schedule.hpp"
#include "vochart/chart/palette.hpp"
#include "vochart/core/parallel.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/simulator.hpp"

namespace {

using namespace vochart;

const SimResult& scenario2() {
  static const SimResult run = simulate(io::load_scenario_file(
      std::string(VOCHART_SOURCE_DIR) + "/scenarios/tian2015-scenario2.yaml"));
  return run;
}

// 600 frames over the 900 s run: one every 1.5 s (601 with t = 900 s, cut back to 600).
std::vector<anim::ReplayFrame> six_hundred_frames() {
  auto frames = anim::frame_schedule(scenario2(), 1.5);
  frames.resize(600);
  return frames;
}

// The default framing (auto: the whole run fitted).
const anim::ReplayView& view2() {
  static const anim::ReplayView view =
      anim::plan_replay_view(scenario2(), anim::ReplayViewMode::Auto);
  return view;
}

// What `vochart animate --format mp4 --size 1280x720` does per video, without the simulation.
void BM_AnimMp4600Frames1280x720(benchmark::State& state) {
  if (!anim::ffmpeg_available()) {
    state.SkipWithError("ffmpeg is not installed");
    return;
  }
  const SimResult& run = scenario2();
  const auto frames = six_hundred_frames();
  const chart::Palette& day = chart::palette("day");
  const anim::FrameSize size{1280, 720};
  const auto file = std::filesystem::temp_directory_path() / "vochart-bench-replay.mp4";
  for (auto _ : state) {
    anim::FfmpegWriter video(file, size, 30);
    run_ordered<image::Raster>(
        frames.size(), default_jobs(),
        [&](std::size_t i, image::Raster& r) {
          anim::render_frame_into(anim::build_replay_frame(run, frames[i], view2()), day, size, r);
        },
        [&](std::size_t, image::Raster& r) { video.write(r); });
    video.finish();
  }
  std::filesystem::remove(file);
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames.size()),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AnimMp4600Frames1280x720)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// Rendering alone, on every core: the ceiling for any encoder.
void BM_AnimRender600Frames1280x720(benchmark::State& state) {
  const SimResult& run = scenario2();
  const auto frames = six_hundred_frames();
  const chart::Palette& day = chart::palette("day");
  for (auto _ : state) {
    run_ordered<image::Raster>(
        frames.size(), default_jobs(),
        [&](std::size_t i, image::Raster& r) {
          anim::render_frame_into(anim::build_replay_frame(run, frames[i], view2()), day,
                                  {1280, 720}, r);
        },
        [&](std::size_t, image::Raster& r) { benchmark::DoNotOptimize(r.rgb.data()); });
  }
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames.size()),
                                                  benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AnimRender600Frames1280x720)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// One frame on one thread: display list, Cairo, letterbox.
void BM_AnimOneFrame1280x720(benchmark::State& state) {
  const SimResult& run = scenario2();
  const auto frames = six_hundred_frames();
  const chart::Palette& day = chart::palette("day");
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        anim::render_frame(anim::build_replay_frame(run, frames[i], view2()), day, {1280, 720}));
    i = (i + 37) % frames.size();
  }
}
BENCHMARK(BM_AnimOneFrame1280x720)->Unit(benchmark::kMillisecond);

}  // namespace
