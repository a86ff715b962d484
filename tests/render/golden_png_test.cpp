// A golden PNG beside the golden SVGs: scenario 1's frame (b) rendered, decoded by an independent
// reader and compared with tests/golden/ within a tolerance, so that another machine's font
// rasteriser (hinting, antialiasing) passes but a symbol that moved fails. Each pixel is matched
// with the closest pixel within one pixel of it in the other image (both ways); only pixels with
// no match there count, and a handful of them is tolerated. To re-approve after an intended change:
//   VOCHART_APPROVE=1 build/<dir>/tests/tests_render "[golden]"
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/paths.hpp"
#include "support/png_decode.hpp"
#include "support/runs.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/render/cairo_render.hpp"

using namespace vochart;
using namespace vochart::chart;

namespace {

constexpr double kGoldenDpi = 64.0;  // 806 × 605 px: small in the repository, symbols ≥ 15 px
constexpr int kReachPx = 1;          // a pixel may match any pixel this far away in the other image
constexpr int kStrongDifference = 64;  // per channel, 0..255

struct Difference {
  std::size_t strong = 0;  ///< pixels with no match within kReachPx, in either image
  int max = 0;             ///< the largest of their differences
};

// The largest channel difference between pixel (x, y) of `a` and the best match for it within
// kReachPx of (x, y) in `b`.
int unmatched(const test::DecodedPng& a, const test::DecodedPng& b, int x, int y) {
  const auto at = [](const test::DecodedPng& img, int px, int py) {
    return img.pixels.data() + (static_cast<std::size_t>(py) * img.width_px + px) * 3;
  };
  const std::uint8_t* p = at(a, x, y);
  int best = 255;
  for (int dy = -kReachPx; dy <= kReachPx && best > 0; ++dy) {
    for (int dx = -kReachPx; dx <= kReachPx && best > 0; ++dx) {
      const int qx = x + dx, qy = y + dy;
      if (qx < 0 || qy < 0 || qx >= b.width_px || qy >= b.height_px) continue;
      const std::uint8_t* q = at(b, qx, qy);
      int worst = 0;
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int{p[c]} - int{q[c]}));
      best = std::min(best, worst);
    }
  }
  return best;
}

Difference compare(const std::string& golden_png, const std::string& actual_png) {
  const test::DecodedPng a = test::decode_png(golden_png), b = test::decode_png(actual_png);
  REQUIRE(a.channels == 3);
  REQUIRE(b.channels == 3);
  REQUIRE(a.width_px == b.width_px);
  REQUIRE(a.height_px == b.height_px);
  Difference d;
  for (int y = 0; y < a.height_px; ++y) {
    for (int x = 0; x < a.width_px; ++x) {
      const int e = std::max(unmatched(a, b, x, y), unmatched(b, a, x, y));
      d.max = std::max(d.max, e);
      if (e > kStrongDifference) ++d.strong;
    }
  }
  return d;
}

// The tolerance: glyphs rasterised a pixel apart, or antialiased otherwise, find their match
// within a pixel; a symbol moved by more leaves pixels that match nothing near.
bool within_tolerance(const Difference& d) { return d.strong <= 8; }

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string png_of(const DisplayList& list) {
  return render::render_png(list, palette("day"), kGoldenDpi);
}

const std::filesystem::path kGolden = std::filesystem::path(vochart::test::source_dir()) /
                                      "tests/golden/tian2015-scenario1-frame-b.png";

DisplayList frame_b() {
  const SimResult& run = test::paper_run(1);
  return build_keyframe(run, run.keyframes.at(1));
}

// Moves every item whose role starts with `prefix` by (dx, dy) mm.
void move(DisplayList& list, const std::string& prefix, double dx_mm, double dy_mm) {
  int moved = 0;
  for (Item& item : list.items) {
    if (!item.role.starts_with(prefix)) continue;
    std::visit(
        [&](auto& s) {
          using S = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<S, Path>) {
            for (PointMm& p : s.points) p = {p.x_mm + dx_mm, p.y_mm + dy_mm};
          } else if constexpr (std::is_same_v<S, Text>) {
            s.anchor = {s.anchor.x_mm + dx_mm, s.anchor.y_mm + dy_mm};
          } else {
            s.centre = {s.centre.x_mm + dx_mm, s.centre.y_mm + dy_mm};
          }
        },
        item.shape);
    ++moved;
  }
  REQUIRE(moved > 0);
}

}  // namespace

TEST_CASE("scenario 1's frame (b) matches the approved PNG within a tolerance",
          "[render][golden]") {
  const std::string png = png_of(frame_b());
  if (std::getenv("VOCHART_APPROVE") != nullptr) {
    std::ofstream(kGolden, std::ios::binary) << png;
    WARN("approved " << kGolden.string());
    return;
  }
  INFO(kGolden.string() << " (re-approve: VOCHART_APPROVE=1 tests_render \"[golden]\")");
  REQUIRE(std::filesystem::exists(kGolden));
  const Difference d = compare(read_file(kGolden), png);
  INFO(d.strong << " unmatched pixels, largest difference " << d.max);
  CHECK(within_tolerance(d));
}

TEST_CASE("the PNG tolerance passes text placed a fraction of a pixel apart, fails a moved symbol",
          "[render][golden]") {
  const std::string reference = png_of(frame_b());
  SECTION("every text up to a pixel off, as another rasteriser's hinting may place it") {
    DisplayList nudged = frame_b();
    for (Item& item : nudged.items) {
      if (auto* t = std::get_if<Text>(&item.shape))
        t->anchor = {t->anchor.x_mm + 0.3, t->anchor.y_mm - 0.3};
    }
    const Difference d = compare(reference, png_of(nudged));
    INFO(d.strong << " unmatched pixels, largest difference " << d.max);
    CHECK(d.max > 0.0);  // the images do differ
    CHECK(within_tolerance(d));
  }
  SECTION("the own ship moved by 1 mm (2.5 px)") {
    DisplayList moved = frame_b();
    move(moved, "own-ship", 1.0, 0.0);
    const Difference d = compare(reference, png_of(moved));
    INFO(d.strong << " unmatched pixels, largest difference " << d.max);
    CHECK_FALSE(within_tolerance(d));
  }
  SECTION("a target moved by 1 mm (2.5 px)") {
    DisplayList moved = frame_b();
    move(moved, "target:TS2", 0.0, 1.0);
    const Difference d = compare(reference, png_of(moved));
    INFO(d.strong << " unmatched pixels, largest difference " << d.max);
    CHECK_FALSE(within_tolerance(d));
  }
}
