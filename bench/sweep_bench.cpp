// Sweep benchmarks: one run of scenario 1 (900 s) as a sweep makes it (no instant recorded),
// against the same run recording instants; and whole sweeps of scenario 1 on one thread, rows,
// summary and report included (docs/sweeps.md, "Speed and memory").
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "vochart/io/scenario_loader.hpp"
#include "vochart/pipeline/sweep.hpp"
#include "vochart/report/templates.hpp"
#include "vochart/sim/simulator.hpp"

namespace {

using namespace vochart;
namespace fs = std::filesystem;

const std::string kScenario1 =
    std::string(VOCHART_SOURCE_DIR) + "/scenarios/tian2015-scenario1.yaml";

// Runs of scenario 1, one seed after another, simulated with `options`.
void run_scenario1(benchmark::State& state, const SimOptions& options) {
  const Scenario s = io::load_scenario_file(kScenario1);
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Scenario run = s;
    run.seed = seed++;
    benchmark::DoNotOptimize(simulate(run, options));
  }
  state.SetItemsProcessed(state.iterations());
}

// A run as a sweep makes it: the outcome facts and the COLREG review, no instant recorded.
void BM_Scenario1SweepRun(benchmark::State& state) {
  SimOptions options;
  options.record_instants = false;
  run_scenario1(state, options);
}
BENCHMARK(BM_Scenario1SweepRun)->Unit(benchmark::kMillisecond);

// The same run recording an instant every Arg tenths of a second (1: every control instant, as
// `vochart simulate` and the reports do), with events and key frames.
void BM_Scenario1RunRecording(benchmark::State& state) {
  SimOptions options;
  options.record_interval_s = static_cast<double>(state.range(0)) / 10.0;
  run_scenario1(state, options);
}
BENCHMARK(BM_Scenario1RunRecording)->Arg(1)->Arg(10)->Arg(100)->Unit(benchmark::kMillisecond);

// Arg: seeds. `vochart sweep` of scenario 1 on one thread (-j 1): items/s is runs per second per
// core with the fixed cost of the summary and report (key frames of the five worst) spread over
// the runs; the difference between the two sizes gives the cost of one more run.
void BM_SweepScenario1OneThread(benchmark::State& state) {
  const fs::path dir = fs::temp_directory_path() / "vochart-bench-sweep";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path spec = dir / "scenario1.sweep.yaml";
  std::ofstream(spec) << "scenarios: [\"" << kScenario1
                      << "\"]\nseeds: {from: 1, count: " << state.range(0) << "}\n";
  const report::Templates templates = report::load_templates(std::nullopt);
  pipeline::SweepSettings settings;
  settings.output_dir = dir / "out";
  settings.jobs = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pipeline::run_sweep(spec.string(), settings, templates));
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  fs::remove_all(dir);
}
// Process CPU time: the runs are made on a worker thread, not the benchmark's own.
BENCHMARK(BM_SweepScenario1OneThread)
    ->Arg(50)
    ->Arg(400)
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
