// Key-frame chart speed (targets: 1600 × 1200 PNG ≤ 8 ms built, drawn and encoded; SVG ≤ 5 ms;
// two at once on two cores). Run: build/<dir>/bench/vochart_bench --benchmark_filter=Chart
#include <benchmark/benchmark.h>

#include <string>
#include <thread>

#include "vochart/chart/composite.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/image/png_encoder.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/render/cairo_render.hpp"
#include "vochart/sim/simulator.hpp"

namespace {

using namespace vochart;

const SimResult& scenario1() {
  static const SimResult run = simulate(io::load_scenario_file(
      std::string(VOCHART_SOURCE_DIR) + "/scenarios/tian2015-scenario1.yaml"));
  return run;
}

void BM_ChartBuildDisplayList(benchmark::State& state) {
  const SimResult& run = scenario1();
  for (auto _ : state) benchmark::DoNotOptimize(chart::build_keyframe(run, run.keyframes.at(2)));
}
BENCHMARK(BM_ChartBuildDisplayList)->Unit(benchmark::kMillisecond);

// Build plus render plus encode: what `vochart render` spends per key frame and format. The
// counter is the file's size.
void key_frame_png(benchmark::State& state, image::PngCompression compression) {
  const SimResult& run = scenario1();
  const chart::Palette& day = chart::palette("day");
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string png = render::render_png(chart::build_keyframe(run, run.keyframes.at(2)), day,
                                               chart::kDefaultDpi, compression);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}

void BM_ChartKeyFramePng1600x1200(benchmark::State& state) {
  key_frame_png(state, image::PngCompression::Fast);
}
BENCHMARK(BM_ChartKeyFramePng1600x1200)->Unit(benchmark::kMillisecond);

void BM_ChartKeyFramePngMaxCompression(benchmark::State& state) {
  key_frame_png(state, image::PngCompression::Max);
}
BENCHMARK(BM_ChartKeyFramePngMaxCompression)->Unit(benchmark::kMillisecond);

// The single-column composite at its preset's 300 DPI (1004 px wide): built, drawn, encoded.
void BM_ChartCompositeSinglePng300Dpi(benchmark::State& state) {
  const SimResult& run = scenario1();
  const chart::Palette& day = chart::palette("day");
  const chart::FigurePreset single = chart::figure_preset("single");
  for (auto _ : state) {
    const chart::DisplayList list = chart::build_composite(run, run.keyframes, single);
    benchmark::DoNotOptimize(render::render_png(list, day, list.png_dpi));
  }
}
BENCHMARK(BM_ChartCompositeSinglePng300Dpi)->Unit(benchmark::kMillisecond);

void BM_ChartKeyFrameSvg(benchmark::State& state) {
  const SimResult& run = scenario1();
  const chart::Palette& day = chart::palette("day");
  for (auto _ : state)
    benchmark::DoNotOptimize(
        render::render_svg(chart::build_keyframe(run, run.keyframes.at(2)), day));
}
BENCHMARK(BM_ChartKeyFrameSvg)->Unit(benchmark::kMillisecond);

void BM_ChartKeyFramePdf(benchmark::State& state) {
  const SimResult& run = scenario1();
  const chart::Palette& day = chart::palette("day");
  for (auto _ : state)
    benchmark::DoNotOptimize(
        render::render_pdf(chart::build_keyframe(run, run.keyframes.at(2)), day));
}
BENCHMARK(BM_ChartKeyFramePdf)->Unit(benchmark::kMillisecond);

// Two key frames at once, one per thread: wall time per pair.
void BM_ChartTwoKeyFramesPngOnTwoThreads(benchmark::State& state) {
  const SimResult& run = scenario1();
  const chart::Palette& day = chart::palette("day");
  for (auto _ : state) {
    std::string a, b;
    std::thread t([&] {
      a = render::render_png(chart::build_keyframe(run, run.keyframes.at(1)), day,
                             chart::kDefaultDpi);
    });
    b = render::render_png(chart::build_keyframe(run, run.keyframes.at(2)), day,
                           chart::kDefaultDpi);
    t.join();
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
  }
}
BENCHMARK(BM_ChartTwoKeyFramesPngOnTwoThreads)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

namespace {

void BM_ChartKeyFrameRasterOnly(benchmark::State& state) {
  const SimResult& run = scenario1();
  const chart::DisplayList list = chart::build_keyframe(run, run.keyframes.at(2));
  for (auto _ : state)
    benchmark::DoNotOptimize(render::rasterize(list, chart::palette("day"), chart::kDefaultDpi));
}
BENCHMARK(BM_ChartKeyFrameRasterOnly)->Unit(benchmark::kMillisecond);

void BM_ChartKeyFramePngEncodeOnly(benchmark::State& state) {
  const SimResult& run = scenario1();
  const image::Raster raster = render::rasterize(chart::build_keyframe(run, run.keyframes.at(2)),
                                                 chart::palette("day"), chart::kDefaultDpi);
  for (auto _ : state) benchmark::DoNotOptimize(image::encode_png(raster));
}
BENCHMARK(BM_ChartKeyFramePngEncodeOnly)->Unit(benchmark::kMillisecond);

}  // namespace
