// The batch index's thumbnails: the key frame's chart, cropped to it, for every shipped scenario.
#include <catch2/catch.hpp>
#include <string>
#include <variant>

#include "support/paths.hpp"
#include "support/png_decode.hpp"
#include "support/shipped_scenarios.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/pipeline/figures.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;

namespace {

bool has_role_prefix(const chart::DisplayList& list, const std::string& prefix) {
  return !list.find_all(prefix).empty();
}

chart::RectMm bounds_of(const chart::Item& item) {
  const auto& points = std::get<chart::Path>(item.shape).points;
  chart::RectMm box{points[0].x_mm, points[0].y_mm, 0.0, 0.0};
  for (const chart::PointMm& p : points) {
    const double right = std::max(box.right_mm(), p.x_mm),
                 bottom = std::max(box.bottom_mm(), p.y_mm);
    box.x_mm = std::min(box.x_mm, p.x_mm);
    box.y_mm = std::min(box.y_mm, p.y_mm);
    box.width_mm = right - box.x_mm;
    box.height_mm = bottom - box.y_mm;
  }
  return box;
}

}  // namespace

TEST_CASE("a thumbnail is its key frame's chart with nothing of the sidebar",
          "[pipeline][thumbnail][shipped]") {
  for (const auto& file : test::shipped_scenario_files()) {
    const SimResult r = simulate(io::load_scenario_file(file.string()));
    REQUIRE_FALSE(r.keyframes.empty());
    const KeyFrame& last = r.keyframes.back();
    const chart::DisplayList frame = chart::build_keyframe(r, last);
    const chart::DisplayList thumb = pipeline::thumbnail_chart(r, last);
    INFO(file.filename().string());
    // Cropped: the chart fills the page but for the key frame's own edge, the same size.
    REQUIRE(frame.find("sea") != nullptr);
    REQUIRE(thumb.find("sea") != nullptr);
    const chart::RectMm frame_sea = bounds_of(*frame.find("sea"));
    const chart::RectMm sea = bounds_of(*thumb.find("sea"));
    CHECK(sea.width_mm == Approx(frame_sea.width_mm));
    CHECK(sea.height_mm == Approx(frame_sea.height_mm));
    CHECK(thumb.width_mm == Approx(sea.width_mm + 2 * sea.x_mm));
    CHECK(thumb.height_mm == Approx(sea.height_mm + 2 * sea.y_mm));
    CHECK(thumb.width_mm < 0.75 * frame.width_mm);  // the sidebar is gone
    for (const char* sidebar : {"legend", "data-box", "data:", "inset"}) {
      CHECK(has_role_prefix(frame, sidebar));
      CHECK_FALSE(has_role_prefix(thumb, sidebar));
    }
    // The chart's own content is all there: every ship the frame draws, the scale bar.
    std::size_t checked = 0;
    for (const chart::Item& item : frame.items) {
      if (item.role == "own-ship" || item.role.rfind("target:", 0) == 0 ||
          item.role == "scale-bar") {
        CHECK(thumb.find(item.role) != nullptr);
        ++checked;
      }
    }
    CHECK(checked >= 3);  // the own ship, a target at least, the scale bar
  }
}

TEST_CASE("a thumbnail PNG has the width asked for and the chart's proportions",
          "[pipeline][thumbnail]") {
  const SimResult r = simulate(io::load_scenario_file(std::string(vochart::test::source_dir()) +
                                                      "/scenarios/tian2015-scenario2.yaml"));
  const chart::DisplayList thumb = pipeline::thumbnail_chart(r, r.keyframes.back());
  const test::DecodedPng png =
      test::decode_png(pipeline::thumbnail_png(r, r.keyframes.back(), {}, 360));
  CHECK(png.width_px == 360);
  CHECK(png.height_px == Approx(360 * thumb.height_mm / thumb.width_mm).margin(1.0));
}
