#include <algorithm>
#include <catch2/catch.hpp>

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

TEST_CASE("the replay frame at each key-frame instant is the key-frame figure byte for byte",
          "[anim][frames]") {
  const chart::Palette& day = chart::palette("day");
  const anim::FrameSize size{640, 480};
  for (int scenario : {1, 2}) {
    const SimResult& r = paper_run(scenario);
    const auto frames = anim::frame_schedule(r, 5.0);
    for (const KeyFrame& k : r.keyframes) {
      INFO("scenario " << scenario << ", key frame " << k.label);
      const auto f = std::find_if(frames.begin(), frames.end(), [&](const anim::ReplayFrame& x) {
        return x.instant == k.instant;
      });
      REQUIRE(f != frames.end());
      const double dpi = anim::fit_dpi(size, chart::kKeyFrameWidthMm, chart::kKeyFrameHeightMm);
      // The figure's PNG records its DPI (pHYs); the replay frame is encoded with the same.
      const std::string replay =
          image::encode_png(anim::render_frame(anim::build_replay_frame(r, *f), day, size),
                            image::PngCompression::Fast, dpi);
      const std::string figure = render::render_png(chart::build_keyframe(r, k), day, dpi);
      CHECK(replay == figure);
    }
  }
}

TEST_CASE("neighbouring replay frames differ, the ships and cones having moved", "[anim][frames]") {
  const SimResult& r = paper_run(2);
  const auto frames = anim::frame_schedule(r, 5.0);
  const chart::Palette& day = chart::palette("day");
  const image::Raster a =
      anim::render_frame(anim::build_replay_frame(r, frames[10]), day, {320, 240});
  const image::Raster b =
      anim::render_frame(anim::build_replay_frame(r, frames[11]), day, {320, 240});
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
