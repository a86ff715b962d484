#include "vochart/anim/schedule.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "support/generated_encounters.hpp"
#include "support/runs.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/core/check.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/time_text.hpp"

using namespace vochart;
using vochart::test::paper_run;

namespace {

// The schedule's rule checked from the run alone: frame k at exactly k · every_s, from 0 to the
// last multiple of every_s the run reached, nothing else.
void check_even_schedule(const SimResult& r, double every_s) {
  const auto frames = anim::frame_schedule(r, every_s);
  const double end_s = r.instants.back().t_s;
  const auto expected = static_cast<std::size_t>(std::floor(end_s / every_s + 1e-9)) + 1;
  REQUIRE(frames.size() == expected);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    INFO("frame " << k);
    CHECK_THAT(frames[k].t_s,
               Catch::Matchers::WithinAbs(static_cast<double>(k) * every_s, 1e-9 * end_s));
    CHECK(r.instants[frames[k].instant].t_s == frames[k].t_s);
    if (k > 0) {
      CHECK_THAT(frames[k].t_s - frames[k - 1].t_s, Catch::Matchers::WithinAbs(every_s, 1e-9));
      CHECK(frames[k].instant - frames[k - 1].instant == frames[1].instant - frames[0].instant);
    }
  }
}

}  // namespace

TEST_CASE("replay frames are exactly every interval from the start, key frames not inserted",
          "[anim][schedule]") {
  for (int scenario : {1, 2}) {
    const SimResult& r = paper_run(scenario);
    for (double every_s : {5.0, 7.0, 0.1, 30.0, 1000.0}) {
      INFO("scenario " << scenario << ", every " << every_s << " s");
      check_even_schedule(r, every_s);
    }
  }
}

TEST_CASE("generated encounters of every type replay in evenly spaced frames",
          "[anim][schedule][generated]") {
  for (const GeneratedScenario& g : test::generated_encounters({1, 2})) {
    INFO(g.scenario.name);
    const SimResult r = simulate(g.scenario);
    check_even_schedule(r, 5.0);
    check_even_schedule(r, 12.5);
  }
}

TEST_CASE("key frames off the frame grid get no frame of their own", "[anim][schedule]") {
  const SimResult& r = paper_run(2);
  const auto frames = anim::frame_schedule(r, 5.0);
  std::size_t off_grid = 0;
  for (const KeyFrame& k : r.keyframes) {
    const double k_frames = k.t_s / 5.0;
    if (std::abs(k_frames - std::round(k_frames)) < 1e-6) continue;
    ++off_grid;
    INFO("key frame " << k.label << " at " << k.t_s << " s");
    CHECK(std::none_of(frames.begin(), frames.end(),
                       [&](const anim::ReplayFrame& f) { return f.instant == k.instant; }));
  }
  CHECK(off_grid > 0);  // the paper's (b)–(d) are not at multiples of 5 s
}

TEST_CASE("every key frame becomes a marker at the frame nearest its time", "[anim][schedule]") {
  for (int scenario : {1, 2}) {
    const SimResult& r = paper_run(scenario);
    REQUIRE(r.keyframes.size() == 4);
    for (double every_s : {5.0, 30.0, 1000.0}) {
      INFO("scenario " << scenario << ", every " << every_s << " s");
      const auto frames = anim::frame_schedule(r, every_s);
      const auto markers = anim::replay_markers(r, frames);
      REQUIRE(markers.size() == r.keyframes.size());
      for (std::size_t i = 0; i < markers.size(); ++i) {
        const KeyFrame& k = r.keyframes[i];
        const anim::ReplayMarker& m = markers[i];
        CHECK(m.label == k.label);
        CHECK(m.t_s == k.t_s);
        CHECK(m.reason == k.reason);
        REQUIRE(m.frame < frames.size());
        // Brute force: no frame is nearer the key frame than the marked one.
        for (const anim::ReplayFrame& f : frames)
          CHECK(std::abs(frames[m.frame].t_s - k.t_s) <= std::abs(f.t_s - k.t_s));
        if (k.t_s <= frames.back().t_s)
          CHECK(std::abs(frames[m.frame].t_s - k.t_s) <= 0.5 * every_s + 1e-9);
        else
          CHECK(m.frame == frames.size() - 1);  // after the last frame: marked on it
      }
    }
  }
}

TEST_CASE("a run without key frames replays without markers", "[anim][schedule]") {
  SimResult r = paper_run(1);
  r.keyframes.clear();
  CHECK(anim::replay_markers(r, anim::frame_schedule(r, 5.0)).empty());
}

TEST_CASE("a frame spacing off the run's recorded steps is refused, naming the step",
          "[anim][schedule]") {
  // Frames at 0.12 s steps would sit on 0.1 s instants unevenly (0, 0.1, 0.2, 0.4, 0.5, ...).
  CHECK_THROWS_MATCHES(anim::frame_schedule(paper_run(1), 0.12), InputError,
                       Catch::Matchers::Message("replay frames every 0.12 s are not a whole "
                                                "number of the run's 0.1 s steps: use a multiple "
                                                "of 0.1 s"));
  CHECK_THROWS_AS(anim::frame_schedule(paper_run(1), 2.55), InputError);
  CHECK_THROWS_AS(anim::check_frame_spacing(0.05, 0.1), InputError);  // under one step
  CHECK_NOTHROW(anim::check_frame_spacing(0.3, 0.1));  // 0.3 / 0.1 is 2.9999999999999996
  CHECK_NOTHROW(anim::check_frame_spacing(7.0, 0.1));
}

TEST_CASE("a replay frame is labelled with its time alone", "[anim][schedule]") {
  const SimResult& r = paper_run(2);
  const auto frames = anim::frame_schedule(r, 5.0);
  const anim::ReplayView view = anim::plan_replay_view(r, anim::ReplayViewMode::Fit);
  for (const std::size_t i : {std::size_t{0}, std::size_t{25}, frames.size() - 1}) {
    const chart::DisplayList list = anim::build_replay_frame(r, frames[i], view);
    const auto items = list.find_all("panel-label");
    REQUIRE(items.size() == 1);
    const auto* text = std::get_if<chart::Text>(&items.front()->shape);
    REQUIRE(text != nullptr);
    CHECK(text->text == "t = " + compact_time_text(frames[i].t_s));  // the figures' format
  }
}

TEST_CASE("the frames of a replay follow the recorded run, the own ship turning",
          "[anim][schedule]") {
  const SimResult& r = paper_run(2);
  const auto frames = anim::frame_schedule(r, 5.0);
  std::set<long> courses;
  for (const auto& f : frames) courses.insert(std::lround(r.instants[f.instant].own.course_deg));
  CHECK(courses.size() > 5);  // the own ship's course changes during the replay
}

TEST_CASE("a replay needs a positive frame spacing", "[anim][schedule]") {
  CHECK_THROWS_AS(anim::frame_schedule(paper_run(1), 0.0), PreconditionError);
  CHECK_THROWS_AS(anim::frame_schedule(paper_run(1), -5.0), PreconditionError);
}
