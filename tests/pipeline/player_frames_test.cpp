// The replay player's frame count is bounded: a default spacing widens for a long run, a spacing
// the user chose that would embed too many frames is refused before anything runs.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "support/runs.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/pipeline/replay_player.hpp"

using namespace vochart;
using namespace vochart::pipeline;
using Catch::Matchers::Contains;

TEST_CASE("the widened spacing is the least whole multiple that keeps a run to the cap") {
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 2000; ++trial) {
    const double step = std::uniform_int_distribution<int>(0, 1)(rng) == 0 ? 0.1 : 1.0;
    const double every = step * std::uniform_int_distribution<int>(1, 600)(rng);
    const double end = std::uniform_real_distribution<double>(0.0, 200000.0)(rng);
    INFO("every " << every << " s over " << end << " s");
    const double widened = widened_spacing_s(every, end);
    const double m = widened / every;
    CHECK(std::abs(m - std::round(m)) < 1e-9);  // still on the run's grid of instants
    CHECK(player_frame_count(end, widened) <= kMaxEmbeddedFrames);
    if (m > 1.5) {
      CHECK(player_frame_count(end, (std::round(m) - 1) * every) > kMaxEmbeddedFrames);
    } else {
      CHECK(player_frame_count(end, every) <= kMaxEmbeddedFrames);
    }
  }
  // The count is the frame schedule's: t = 0, every, … up to the end, both ends included.
  CHECK(player_frame_count(900.0, 10.0) == 91);
  CHECK(player_frame_count(905.0, 10.0) == 91);
  CHECK(player_frame_count(0.0, 10.0) == 1);
}

TEST_CASE("a long run's default player widens its spacing, and a chosen spacing is refused") {
  Scenario s = test::collision_scenario();
  s.duration_s = 9000.0;
  const SimResult r = simulate(s);
  PlayerSettings settings;
  settings.every_s = 5.0;
  settings.size = {160, 120};
  settings.widen = true;
  const report::Player player = build_player(r, settings, ".", 2);
  CHECK(player.frames.size() <= kMaxEmbeddedFrames);
  CHECK(player.every_s == widened_spacing_s(5.0, 9000.0));
  CHECK(player.every_s > 5.0);
  CHECK(player.frames.back().t_s == 9000.0);
  // Frames beside the page are not embedded: the spacing stays.
  settings.widen = false;
  settings.every_s = 600.0;
  CHECK(build_player(r, settings, ".", 2).every_s == 600.0);

  const std::vector<ScenarioInput> inputs{{"memory", s, "head-on-collision"}};
  CHECK_NOTHROW(check_replay_spacing(inputs, 5.0, "--player-every", false));
  CHECK_THROWS_WITH(check_replay_spacing(inputs, 5.0, "--player-every", true),
                    Contains("--player-every 5: head-on-collision: 1801 frames over its 9000 s, "
                             "more than the 720 a page embeds; take --player-every 15 or more"));
  CHECK_NOTHROW(check_replay_spacing(inputs, 15.0, "--player-every", true));
}
