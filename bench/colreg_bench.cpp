// COLREG benchmarks: encounter classification of 1000 targets at one control instant (what an
// online policy pays per decision), and the whole post-run analysis of scenario 1.
#include <benchmark/benchmark.h>

#include <random>

#include "vochart/avoidance/encounter.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/colreg_review.hpp"
#include "vochart/sim/simulator.hpp"

namespace {

using namespace vochart;

// n targets 1–12 km away all round, any course, up to 8 m/s, R = 500 m: some on collision
// courses (risk, a held type), most not.
std::vector<EncounterObservation> traffic(int n) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> range(1000.0, 12000.0), angle(0.0, 360.0), speed(0.0, 8.0);
  std::vector<EncounterObservation> out;
  for (int i = 0; i < n; ++i) {
    EncounterObservation o;
    o.own_course_deg = 45.0;
    o.own_speed_mps = 6.0;
    o.target_position_m = range(rng) * course_vector(angle(rng));
    o.target_course_deg = angle(rng);
    o.target_velocity_mps = velocity_vector(speed(rng), o.target_course_deg);
    o.radius_m = 500.0;
    out.push_back(o);
  }
  return out;
}

// One control instant: every target's tracker fed its observation.
void BM_ClassifyTargetsPerInstant(benchmark::State& state) {
  const auto observations = traffic(static_cast<int>(state.range(0)));
  const ColregSettings settings;
  std::vector<EncounterTracker> trackers(observations.size(), EncounterTracker(settings));
  double t = 0.0;
  std::size_t held = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < trackers.size(); ++i) {
      held += trackers[i].update(t, observations[i]).type != EncounterType::None ? 1 : 0;
    }
    t += 0.1;
  }
  benchmark::DoNotOptimize(held);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ClassifyTargetsPerInstant)->Arg(1)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// Tracking and reviewing a recorded 900 s run of scenario 1 (9001 instants, 2 targets).
void BM_Scenario1ColregAnalysis(benchmark::State& state) {
  const Scenario s = io::load_scenario_file(std::string(VOCHART_SOURCE_DIR) +
                                            "/scenarios/tian2015-scenario1.yaml");
  const SimResult recorded = simulate(s);
  for (auto _ : state) {
    state.PauseTiming();  // copying the recorded run is not part of the analysis
    SimResult r = recorded;
    state.ResumeTiming();
    derive_colreg(r);
    benchmark::DoNotOptimize(r.colreg.failures());
  }
}
BENCHMARK(BM_Scenario1ColregAnalysis)->Unit(benchmark::kMillisecond);

}  // namespace
