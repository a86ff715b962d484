// The replay's framing: every ship stays in the picture in every frame, on every shipped scenario
// and on generated encounters of every type.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>

#include "support/display_list.hpp"
#include "support/generated_encounters.hpp"
#include "support/runs.hpp"
#include "support/shipped_scenarios.hpp"
#include "vochart/anim/replay_view.hpp"
#include "vochart/anim/schedule.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/core/check.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;
using anim::ReplayViewMode;

namespace {

struct NamedRun {
  std::string name;
  SimResult result;
};

// Every shipped scenario and a generated set (one of each single-target type, two mixed with a
// hazard), simulated once per process.
const std::vector<NamedRun>& runs() {
  static const std::vector<NamedRun> all = [] {
    std::vector<NamedRun> out;
    for (const auto& f : test::shipped_scenario_files())
      out.push_back({f.filename().string(), simulate(io::load_scenario_file(f))});
    for (const GeneratedScenario& g : test::generated_encounters({1, 2}))
      out.push_back({g.scenario.name, simulate(g.scenario)});
    return out;
  }();
  return all;
}

// A head-on encounter that sails on for three hours after its CPA: the whole run is about
// 100 km long, so fitting it would shrink R = 500 m to about a millimetre.
const SimResult& long_run() {
  static const SimResult run = [] {
    GeneratorSpec spec = test::single_target_spec();
    spec.count = 1;
    spec.types = {EncounterType::HeadOn};
    spec.after_cpa_s = 3 * 3600.0;
    spec.base.step_s = 0.05;
    spec.base.control_period_s = 0.5;
    spec.base.output_interval_s = 1.0;
    return simulate(generate_encounters(spec).front().scenario);
  }();
  return run;
}

chart::Viewport frame_viewport(const SimResult& r, const anim::ReplayView& view,
                               std::size_t instant) {
  chart::KeyFrameOptions options;
  options.fit_bounds = anim::replay_frame_bounds(r, view, instant);
  return chart::keyframe_viewport(r, options);
}

// The own ship with its whole course rose, and every target (or hazard) `shown` with its safety
// circle and its largest symbol, inside the chart area.
void check_in_picture(const SimResult& r, const chart::Viewport& vp, std::size_t instant,
                      const std::function<bool(std::size_t)>& shown) {
  const chart::ChartStyle style = chart::capped_to_scale(chart::ChartStyle{}, r, vp);
  const Instant& in = r.instants[instant];
  const chart::RectMm& area = vp.area();
  INFO("t = " << in.t_s << " s");
  CHECK(area.inflated(-(style.rose_radius_mm + style.rose_band_mm))
            .contains(vp.to_page({in.own.x_m, in.own.y_m})));
  for (std::size_t i = 0; i < in.targets.size(); ++i) {
    if (!shown(i)) continue;
    INFO("target " << r.scenario.targets[i].name);
    const double room_mm =
        std::max(r.scenario.targets[i].radius_m * vp.mm_per_m(), 0.5 * style.dangerous_target_mm);
    CHECK(area.inflated(-room_mm).contains(vp.to_page(in.targets[i].position_m)));
  }
}

double smallest_radius_m(const SimResult& r) {
  double out = 1e300;
  for (const TargetSpec& t : r.scenario.targets) out = std::min(out, t.radius_m);
  return out;
}

}  // namespace

TEST_CASE("replay views are named auto, fit or follow and other names are refused",
          "[anim][view]") {
  for (ReplayViewMode m : {ReplayViewMode::Auto, ReplayViewMode::Fit, ReplayViewMode::Follow})
    CHECK(anim::parse_replay_view(anim::replay_view_name(m)) == m);
  CHECK_THROWS_MATCHES(
      anim::parse_replay_view("zoom", "--player-view"), InputError,
      Catch::Matchers::Message("--player-view: want auto, fit or follow, got 'zoom'"));
  CHECK_THROWS_AS(anim::parse_replay_view("Fit"), InputError);
}

TEST_CASE("replay framing keeps the ships in the picture on every shipped and generated run",
          "[anim][view]") {
  // One test case, so the runs are simulated once per process for every section.
  REQUIRE(runs().size() >= 24 + 7);
  SECTION("fit: every ship, hazard and rose inside one view in every frame") {
    for (const NamedRun& n : runs()) {
      INFO(n.name);
      const SimResult& r = n.result;
      const anim::ReplayView view = anim::plan_replay_view(r, ReplayViewMode::Fit);
      REQUIRE(view.mode == ReplayViewMode::Fit);
      const chart::Viewport vp = frame_viewport(r, view, 0);
      for (const anim::ReplayFrame& f : anim::frame_schedule(r, 5.0)) {
        const chart::Viewport here = frame_viewport(r, view, f.instant);
        CHECK(here.mm_per_m() == vp.mm_per_m());
        CHECK(here.to_page({0.0, 0.0}).x_mm == vp.to_page({0.0, 0.0}).x_mm);
        check_in_picture(r, here, f.instant, [](std::size_t) { return true; });
      }
    }
  }
  SECTION("follow: the own ship centred, every target within the action range in the picture") {
    for (const NamedRun& n : runs()) {
      INFO(n.name);
      const SimResult& r = n.result;
      const anim::ReplayView view = anim::plan_replay_view(r, ReplayViewMode::Follow);
      REQUIRE(view.mode == ReplayViewMode::Follow);
      const double range_m = r.scenario.avoidance.action_range_m.value_or(1e300);
      double scale = 0.0;
      for (const anim::ReplayFrame& f : anim::frame_schedule(r, 5.0)) {
        const chart::Viewport vp = frame_viewport(r, view, f.instant);
        if (scale == 0.0) scale = vp.mm_per_m();
        CHECK(vp.mm_per_m() == Approx(scale).epsilon(1e-12));  // one scale for the replay
        const Instant& in = r.instants[f.instant];
        const chart::PointMm own = vp.to_page({in.own.x_m, in.own.y_m});
        CHECK(own.x_mm == Approx(vp.area().x_mm + 0.5 * vp.area().width_mm));
        CHECK(own.y_mm == Approx(vp.area().y_mm + 0.5 * vp.area().height_mm));
        check_in_picture(r, vp, f.instant, [&](std::size_t i) {
          return (in.targets[i].position_m - Eigen::Vector2d(in.own.x_m, in.own.y_m)).norm() <=
                 range_m;
        });
      }
    }
  }
  SECTION("the drawn frames put the ship symbols where the view says, inside the chart") {
    for (const NamedRun& n : runs()) {
      INFO(n.name);
      const SimResult& r = n.result;
      const auto frames = anim::frame_schedule(r, 5.0);
      for (ReplayViewMode mode : {ReplayViewMode::Fit, ReplayViewMode::Follow}) {
        const anim::ReplayView view = anim::plan_replay_view(r, mode);
        for (std::size_t k : {std::size_t{0}, frames.size() / 2, frames.size() - 1}) {
          const anim::ReplayFrame& f = frames[k];
          INFO(anim::replay_view_name(mode) << " frame " << k);
          const chart::DisplayList list = anim::build_replay_frame(r, f, view);
          const auto sea = test::shapes_of<chart::Path>(list, "sea");
          REQUIRE(sea.size() == 1);
          const chart::RectMm area{sea[0]->points[0].x_mm, sea[0]->points[0].y_mm,
                                   sea[0]->points[2].x_mm - sea[0]->points[0].x_mm,
                                   sea[0]->points[2].y_mm - sea[0]->points[0].y_mm};
          const chart::Viewport vp = frame_viewport(r, view, f.instant);
          const Instant& in = r.instants[f.instant];
          const auto own = test::shapes_of<chart::Symbol>(list, "own-ship");
          REQUIRE(own.size() == 1);
          CHECK(area.contains(own[0]->centre));
          CHECK(own[0]->centre.x_mm == Approx(vp.to_page({in.own.x_m, in.own.y_m}).x_mm));
          for (const auto* ring : test::shapes_of<chart::Arc>(list, "rose:ring")) {
            CHECK(area.contains(chart::PointMm{ring->centre.x_mm - ring->radius_mm,
                                               ring->centre.y_mm - ring->radius_mm}));
            CHECK(area.contains(chart::PointMm{ring->centre.x_mm + ring->radius_mm,
                                               ring->centre.y_mm + ring->radius_mm}));
          }
          if (mode == ReplayViewMode::Fit) {
            for (const auto* target : test::shapes_of<chart::Symbol>(list, "target:"))
              CHECK(area.contains(target->centre));
          }
        }
      }
    }
  }
  SECTION("auto fits every shipped and generated run: their safety circles stay readable") {
    for (const NamedRun& n : runs()) {
      INFO(n.name);
      const SimResult& r = n.result;
      const anim::ReplayView view = anim::plan_replay_view(r, ReplayViewMode::Auto);
      CHECK(view.mode == ReplayViewMode::Fit);
      CHECK(smallest_radius_m(r) * frame_viewport(r, view, 0).mm_per_m() >= anim::kMinFitRadiusMm);
    }
  }
}

TEST_CASE("auto follows the own ship when fitting a long run would make the encounter unreadable",
          "[anim][view]") {
  const SimResult& r = long_run();
  const anim::ReplayView fit = anim::plan_replay_view(r, ReplayViewMode::Fit);
  const double fit_r_mm = smallest_radius_m(r) * frame_viewport(r, fit, 0).mm_per_m();
  CHECK(fit_r_mm < anim::kMinFitRadiusMm);
  const anim::ReplayView view = anim::plan_replay_view(r, ReplayViewMode::Auto);
  REQUIRE(view.mode == ReplayViewMode::Follow);
  // Following shows the action range around the own ship: R is drawn larger than in the fit.
  CHECK(view.follow_radius_m ==
        Approx(*r.scenario.avoidance.action_range_m + chart::kViewMarginRadii * 500.0));
  CHECK(smallest_radius_m(r) * frame_viewport(r, view, 0).mm_per_m() > 4.0 * fit_r_mm);
  const double range_m = *r.scenario.avoidance.action_range_m;
  for (const anim::ReplayFrame& f : anim::frame_schedule(r, 60.0)) {
    const Instant& in = r.instants[f.instant];
    check_in_picture(r, frame_viewport(r, view, f.instant), f.instant, [&](std::size_t i) {
      return (in.targets[i].position_m - Eigen::Vector2d(in.own.x_m, in.own.y_m)).norm() <= range_m;
    });
  }
}

TEST_CASE("following a run without an action range keeps every target in the picture",
          "[anim][view]") {
  SimResult r = test::paper_run(2);
  r.scenario.avoidance.action_range_m.reset();
  const anim::ReplayView view = anim::plan_replay_view(r, ReplayViewMode::Follow);
  for (const anim::ReplayFrame& f : anim::frame_schedule(r, 5.0))
    check_in_picture(r, frame_viewport(r, view, f.instant), f.instant,
                     [](std::size_t) { return true; });
}

TEST_CASE("a fitted replay ignores the scenario's view block, which would lose the ships",
          "[anim][view]") {
  SimResult r = test::paper_run(1);
  r.scenario.view = ViewSettings{0.0, 0.0, 1000.0};  // 1 km around the start
  const anim::ReplayView view = anim::plan_replay_view(r, ReplayViewMode::Fit);
  for (const anim::ReplayFrame& f : anim::frame_schedule(r, 30.0))
    check_in_picture(r, frame_viewport(r, view, f.instant), f.instant,
                     [](std::size_t) { return true; });
}

TEST_CASE("a replay view is planned from a run with instants and resolved before use",
          "[anim][view]") {
  SimResult empty = test::paper_run(1);
  empty.instants.clear();
  CHECK_THROWS_AS(anim::plan_replay_view(empty, ReplayViewMode::Fit), PreconditionError);
  anim::ReplayView unresolved;
  unresolved.mode = ReplayViewMode::Auto;
  CHECK_THROWS_AS(anim::replay_frame_bounds(test::paper_run(1), unresolved, 0), PreconditionError);
}
