#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>
#include <set>

#include "support/display_list.hpp"
#include "support/runs.hpp"
#include "vochart/anim/frame_raster.hpp"
#include "vochart/anim/schedule.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/chart/palette.hpp"
#include "vochart/chart/style.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/image/png_encoder.hpp"
#include "vochart/render/cairo_render.hpp"

using namespace vochart;
using vochart::test::paper_run;

TEST_CASE("a fitted replay draws every frame on one chart: grid and scale bar do not move",
          "[anim][frames]") {
  const SimResult& r = paper_run(2);
  const auto frames = anim::frame_schedule(r, 5.0);
  const anim::ReplayView view = anim::plan_replay_view(r, anim::ReplayViewMode::Fit);
  const chart::DisplayList first = anim::build_replay_frame(r, frames.front(), view);
  const chart::DisplayList last = anim::build_replay_frame(r, frames.back(), view);
  for (const char* role : {"grid:tick", "scale-bar"}) {
    INFO(role);
    const auto a = test::shapes_of<chart::Path>(first, role);
    const auto b = test::shapes_of<chart::Path>(last, role);
    REQUIRE(!a.empty());
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i]->points == b[i]->points);
  }
  // ... while the own ship has moved across it.
  const auto own_a = test::shapes_of<chart::Symbol>(first, "own-ship");
  const auto own_b = test::shapes_of<chart::Symbol>(last, "own-ship");
  REQUIRE(own_a.size() == 1);
  REQUIRE(own_b.size() == 1);
  CHECK(std::hypot(own_a[0]->centre.x_mm - own_b[0]->centre.x_mm,
                   own_a[0]->centre.y_mm - own_b[0]->centre.y_mm) > 50.0);
}

TEST_CASE("a following replay keeps the own ship at one point while the chart moves under it",
          "[anim][frames]") {
  const SimResult& r = paper_run(2);
  const auto frames = anim::frame_schedule(r, 60.0);
  const anim::ReplayView view = anim::plan_replay_view(r, anim::ReplayViewMode::Follow);
  std::optional<chart::PointMm> at;
  std::set<std::string> scale_bars;
  std::size_t grids_moved = 0;
  std::vector<chart::PointMm> previous_grid;
  for (const anim::ReplayFrame& f : frames) {
    const chart::DisplayList list = anim::build_replay_frame(r, f, view);
    const auto own = test::shapes_of<chart::Symbol>(list, "own-ship");
    REQUIRE(own.size() == 1);
    if (!at) at = own[0]->centre;
    CHECK(own[0]->centre.x_mm == Approx(at->x_mm));
    CHECK(own[0]->centre.y_mm == Approx(at->y_mm));
    for (const auto* label : test::shapes_of<chart::Text>(list, "scale-bar:label"))
      scale_bars.insert(label->text);
    const auto grid = test::shapes_of<chart::Path>(list, "grid:tick");
    REQUIRE(!grid.empty());
    if (!previous_grid.empty() && grid.front()->points != previous_grid) ++grids_moved;
    previous_grid = grid.front()->points;
  }
  CHECK(scale_bars.size() == 1);  // one scale for the whole replay
  CHECK(grids_moved > frames.size() / 2);
}

TEST_CASE("replay frames render byte for byte the same every time", "[anim][frames]") {
  const SimResult& r = paper_run(1);
  const auto frames = anim::frame_schedule(r, 100.0);
  const chart::Palette& day = chart::palette("day");
  for (anim::ReplayViewMode mode : {anim::ReplayViewMode::Fit, anim::ReplayViewMode::Follow}) {
    const anim::ReplayView view = anim::plan_replay_view(r, mode);
    for (const std::size_t i : {std::size_t{0}, frames.size() - 1}) {
      const std::string a = image::encode_png(
          anim::render_frame(anim::build_replay_frame(r, frames[i], view), day, {320, 240}));
      const std::string b = image::encode_png(anim::render_frame(
          anim::build_replay_frame(r, frames[i], anim::plan_replay_view(r, mode)), day,
          {320, 240}));
      CHECK(a == b);
    }
  }
}

TEST_CASE("neighbouring replay frames differ, the ships and cones having moved", "[anim][frames]") {
  const SimResult& r = paper_run(2);
  const auto frames = anim::frame_schedule(r, 5.0);
  const anim::ReplayView view = anim::plan_replay_view(r, anim::ReplayViewMode::Auto);
  const chart::Palette& day = chart::palette("day");
  const image::Raster a =
      anim::render_frame(anim::build_replay_frame(r, frames[10], view), day, {320, 240});
  const image::Raster b =
      anim::render_frame(anim::build_replay_frame(r, frames[11], view), day, {320, 240});
  CHECK(a.rgb != b.rgb);
}

TEST_CASE("a wide frame holds the 4:3 key frame centred between bars of the page colour",
          "[anim][frames]") {
  const SimResult& r = paper_run(1);
  const chart::Palette& day = chart::palette("day");
  const chart::DisplayList list = chart::build_keyframe(r, r.keyframes[1]);
  const anim::FrameSize wide{1280, 720};
  const image::Raster frame = anim::render_frame(list, day, wide);
  REQUIRE(frame.width_px == 1280);
  REQUIRE(frame.height_px == 720);
  const image::Raster chart =
      render::rasterize(list, day, anim::fit_dpi(wide, list.width_mm, list.height_mm));
  REQUIRE(chart.width_px == 960);
  REQUIRE(chart.height_px == 720);
  const image::Pixel page = render::pixel_of(day.colour(list.background_token));
  CHECK(frame.at(0, 0) == page);
  CHECK(frame.at(159, 400) == page);
  CHECK(frame.at(1279, 719) == page);
  CHECK(frame.at(1120, 10) == page);
  for (int y : {0, 100, 359, 719}) {
    for (int x : {0, 37, 480, 959}) {
      INFO("chart pixel " << x << ", " << y);
      CHECK(frame.at(160 + x, y) == chart.at(x, y));
    }
  }
}

TEST_CASE("frame sizes are read as WxH pixels and bad ones are refused naming the option",
          "[anim][frames]") {
  CHECK(anim::parse_frame_size("1280x720") == anim::FrameSize{1280, 720});
  CHECK(anim::parse_frame_size("64x64") == anim::FrameSize{64, 64});
  // Every bad form is the core size parser's (tests/core/size_test.cpp); here, that the option
  // given is the one named.
  CHECK_THROWS_WITH(anim::parse_frame_size("12x720", "--player-size"),
                    Catch::Matchers::StartsWith("--player-size: want WxH") &&
                        Catch::Matchers::EndsWith("got '12x720'"));
  CHECK_THROWS_AS(anim::parse_frame_size("1280X720"), InputError);
}
