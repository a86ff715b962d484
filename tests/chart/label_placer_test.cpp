// The label placer on hand-made pages: where a label goes, when it takes a leader line, what a
// leader may cross, and that a label the chart can do without is left out rather than overlap.

#include "label_placer.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "page_geometry.hpp"

using namespace vochart::chart;
using namespace vochart::chart::detail;

namespace {

constexpr double kGapMm = 2.0;
const PointMm kAt{50.0, 50.0};

Text label(const std::string& s) {
  Text t;
  t.text = s;
  t.size_mm = 3.5;
  return t;
}

// A square frame of `width_mm` around kAt, from `inner_mm` out (Chebyshev distance), blocked as
// symbols (`solid`) or as marks a leader may cross.
void block_frame(LabelPlacer& placer, double inner_mm, double width_mm, bool solid) {
  const double lo = kAt.x_mm - inner_mm - width_mm, side = 2 * (inner_mm + width_mm);
  const RectMm sides[] = {{lo, lo, side, width_mm},
                          {lo, kAt.y_mm + inner_mm, side, width_mm},
                          {lo, lo, width_mm, side},
                          {kAt.x_mm + inner_mm, lo, width_mm, side}};
  for (const RectMm& r : sides) {
    if (solid)
      placer.block(r);
    else
      placer.block_mark(r);
  }
}

double chebyshev_mm(PointMm p, const RectMm& box) {
  const PointMm q = nearest_on_box(p, box);
  return std::max(std::abs(p.x_mm - q.x_mm), std::abs(p.y_mm - q.y_mm));
}

}  // namespace

TEST_CASE("a label on an empty page sits to the right of what it names, without a leader",
          "[chart][labels]") {
  LabelPlacer placer({0.0, 0.0, 100.0, 100.0}, default_text_metrics());
  const PlacedLabel placed = placer.place_with_leader(label("TS1"), kAt, kGapMm);
  const RectMm box = text_box(placed.text, default_text_metrics());
  CHECK(placed.free);
  CHECK_FALSE(placed.leader.has_value());
  CHECK(box.x_mm == Approx(kAt.x_mm + kGapMm));
  CHECK(box.y_mm < kAt.y_mm);
  CHECK(box.bottom_mm() > kAt.y_mm);
  // It is blocked now: the next label for the same point goes elsewhere.
  const PlacedLabel next = placer.place_with_leader(label("TS2"), kAt, kGapMm);
  CHECK(next.free);
  CHECK_FALSE(text_box(next.text, default_text_metrics()).intersects(box));
}

TEST_CASE(
    "a crowded label moves out with a leader that starts on its own symbol and may cross "
    "track dots",
    "[chart][labels]") {
  LabelPlacer placer({0.0, 0.0, 100.0, 100.0}, default_text_metrics());
  // The symbol named is wider than the gap, so every leader starts inside it.
  placer.block({kAt.x_mm - 1.5 * kGapMm, kAt.y_mm - 1.5 * kGapMm, 3 * kGapMm, 3 * kGapMm});
  block_frame(placer, 3.0, 12.0, false);  // dots all around, 3–15 mm out
  const PlacedLabel placed = placer.place_with_leader(label("TS1"), kAt, kGapMm);
  REQUIRE(placed.free);
  REQUIRE(placed.leader.has_value());
  const RectMm box = text_box(placed.text, default_text_metrics());
  CHECK(chebyshev_mm(kAt, box) >= 15.0);
  CHECK(detail::distance_mm(placed.leader->first, kAt) == Approx(kGapMm));
  CHECK(distance_to_box_mm(placed.leader->second, box) < 1e-9);
}

TEST_CASE("an optional label is left out, blocking nothing, where only a covered place is left",
          "[chart][labels]") {
  const Text text = label("ψd");
  auto crowded = [](LabelPlacer& placer) {
    placer.block({kAt.x_mm - 1.5 * kGapMm, kAt.y_mm - 1.5 * kGapMm, 3 * kGapMm, 3 * kGapMm});
    block_frame(placer, 3.0, 12.0, true);  // symbols all around: a leader may not cross them
  };
  LabelPlacer optional({0.0, 0.0, 100.0, 100.0}, default_text_metrics());
  crowded(optional);
  const std::size_t blocked = optional.boxes().size();
  CHECK_FALSE(optional.place_if_free(text, kAt, kGapMm).has_value());
  CHECK(optional.boxes().size() == blocked);
  // A label that must be drawn takes the least covered place instead, and says so.
  LabelPlacer needed({0.0, 0.0, 100.0, 100.0}, default_text_metrics());
  crowded(needed);
  CHECK_FALSE(needed.place_with_leader(text, kAt, kGapMm).free);
  CHECK(needed.boxes().size() > blocked);
  // With room left, the optional one is placed and blocked like any other.
  LabelPlacer roomy({0.0, 0.0, 100.0, 100.0}, default_text_metrics());
  const auto placed = roomy.place_if_free(text, kAt, kGapMm);
  REQUIRE(placed.has_value());
  CHECK(roomy.boxes().size() == 1);
  CHECK(roomy.boxes().front().intersects(text_box(placed->text, default_text_metrics())));
}
