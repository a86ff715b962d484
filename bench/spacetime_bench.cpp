// Space-time view: one 1600 × 1200 frame on a live context (the budget is 50 ms on
// llvmpipe), context creation on its own, and the GL-free stages around them.
#include <benchmark/benchmark.h>

#include "vochart/chart/palette.hpp"
#include "vochart/image/png_encoder.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/render3d/renderer.hpp"
#include "vochart/render3d/spacetime.hpp"
#include "vochart/render3d/text_overlay.hpp"
#include "vochart/sim/simulator.hpp"

namespace {

vochart::SimResult scenario2() {
  return vochart::simulate(
      vochart::io::load_scenario_file(VOCHART_SOURCE_DIR "/scenarios/tian2015-scenario2.yaml"));
}

const vochart::chart::Palette& day() { return vochart::chart::palette("day"); }

void BM_SpacetimeSceneBuild(benchmark::State& state) {
  const auto result = scenario2();
  const vochart::scene3d::SpacetimeOptions options;
  for (auto _ : state)
    benchmark::DoNotOptimize(vochart::scene3d::build_spacetime_scene(result, options, day()));
}
BENCHMARK(BM_SpacetimeSceneBuild)->Unit(benchmark::kMillisecond);

// The text layer of a frame: labels, title and legend drawn with Cairo, then blended over it.
void BM_SpacetimeTextOverlay(benchmark::State& state) {
  const auto result = scenario2();
  const auto scene = vochart::scene3d::build_spacetime_scene(result, {}, day());
  vochart::image::Raster frame;
  frame.resize(scene.width_px, scene.height_px);
  frame.fill({200, 230, 250});
  for (auto _ : state) {
    vochart::render3d::composite(vochart::render3d::draw_overlay(scene), frame);
    benchmark::DoNotOptimize(frame.rgb.data());
  }
  state.counters["labels"] = static_cast<double>(scene.labels.size());
}
BENCHMARK(BM_SpacetimeTextOverlay)->Unit(benchmark::kMillisecond);

void BM_SpacetimeContextCreation(benchmark::State& state) {
  if (!vochart::render3d::is_available()) {
    state.SkipWithError(vochart::render3d::kUnavailableMessage);
    return;
  }
  for (auto _ : state) {
    vochart::render3d::OffscreenRenderer renderer(1600, 1200, 2);
    benchmark::DoNotOptimize(renderer.supersample());
  }
}
BENCHMARK(BM_SpacetimeContextCreation)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Supersampling factor as the argument: 2 is the default (anti-aliased), 1 the plain frame.
void BM_SpacetimeFrame(benchmark::State& state) {
  if (!vochart::render3d::is_available()) {
    state.SkipWithError(vochart::render3d::kUnavailableMessage);
    return;
  }
  const auto result = scenario2();
  vochart::scene3d::SpacetimeOptions options;
  options.supersample = static_cast<int>(state.range(0));
  const auto scene = vochart::scene3d::build_spacetime_scene(result, options, day());
  vochart::render3d::OffscreenRenderer renderer(options.width_px, options.height_px,
                                                options.supersample);
  benchmark::DoNotOptimize(renderer.render(scene));  // the first frame compiles llvmpipe's shaders
  for (auto _ : state) benchmark::DoNotOptimize(renderer.render(scene));
  state.counters["triangles"] = static_cast<double>(scene.triangle_count());
}
// Wall time is the budget; the CPU column then counts llvmpipe's worker threads too, which tells
// how much of a busy machine's wall time was waiting.
BENCHMARK(BM_SpacetimeFrame)
    ->Arg(2)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// What one `vochart render --spacetime` pays in GL: a fresh context and its first frame, in
// which llvmpipe compiles its shaders.
void BM_SpacetimeFirstFrame(benchmark::State& state) {
  if (!vochart::render3d::is_available()) {
    state.SkipWithError(vochart::render3d::kUnavailableMessage);
    return;
  }
  const auto scene = vochart::scene3d::build_spacetime_scene(scenario2(), {}, day());
  for (auto _ : state) {
    vochart::render3d::OffscreenRenderer renderer(scene.width_px, scene.height_px, 2);
    benchmark::DoNotOptimize(renderer.render(scene));
  }
}
BENCHMARK(BM_SpacetimeFirstFrame)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Encoding the 1600 × 1200 view; argument 0 fast, 1 max compression; the counter is the size.
void BM_SpacetimePngEncode(benchmark::State& state) {
  if (!vochart::render3d::is_available()) {
    state.SkipWithError(vochart::render3d::kUnavailableMessage);
    return;
  }
  const auto compression = state.range(0) == 0 ? vochart::image::PngCompression::Fast
                                               : vochart::image::PngCompression::Max;
  const auto image = vochart::render3d::render_spacetime_image(scenario2(), {}, day());
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string png = vochart::image::encode_png(image, compression);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_SpacetimePngEncode)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
