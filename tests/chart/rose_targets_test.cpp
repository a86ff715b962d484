// A target under the course rose (a pass near R on a chart where R is about the rose's radius)
// is drawn again over the rose, so the frame of the pass shows the ship; a target clear of the
// rose is drawn once.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "support/generated_encounters.hpp"
#include "support/runs.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/chart/text_metrics.hpp"

using namespace vochart;
using namespace vochart::chart;

namespace {

std::vector<SimResult> runs() {
  std::vector<SimResult> out{test::paper_run(1), test::paper_run(2)};
  for (const GeneratedScenario& g : test::generated_encounters())
    out.push_back(simulate(g.scenario));
  // A fast own ship makes long charts, where R is small on the page.
  GeneratorSpec fast = test::single_target_spec();
  fast.name = "fast";
  fast.count = 6;
  fast.min_targets = 1;
  fast.max_targets = 2;
  fast.own_speed_mps = {13.0, 15.0};
  fast.own_course_deg = {0.0, 360.0};
  for (const GeneratedScenario& g : generate_encounters(fast)) out.push_back(simulate(g.scenario));
  return out;
}

// The farthest and nearest distance of a box from a point.
std::pair<double, double> near_far(const RectMm& box, PointMm at) {
  const double nx = std::clamp(at.x_mm, box.x_mm, box.right_mm()) - at.x_mm;
  const double ny = std::clamp(at.y_mm, box.y_mm, box.bottom_mm()) - at.y_mm;
  const double fx = std::max(std::abs(box.x_mm - at.x_mm), std::abs(box.right_mm() - at.x_mm));
  const double fy = std::max(std::abs(box.y_mm - at.y_mm), std::abs(box.bottom_mm() - at.y_mm));
  return {std::hypot(nx, ny), std::hypot(fx, fy)};
}

}  // namespace

TEST_CASE("a target under the course rose is drawn over it") {
  const TextMetrics& metrics = default_text_metrics();
  int redrawn = 0, clear = 0;
  for (const SimResult& r : runs()) {
    for (const KeyFrame& k : r.keyframes) {
      INFO(r.scenario.name << " frame " << k.label);
      const DisplayList list = build_keyframe(r, k);
      const Item* ring = list.find("rose:ring");
      REQUIRE(ring);
      const Arc& rose = std::get<Arc>(ring->shape);
      // The rose's reach: its band and the ψ bar inside, the ticks and the ψd wedge outside.
      std::size_t last_rose = 0;
      double band = 0.0;
      for (std::size_t i = 0; i < list.items.size(); ++i) {
        if (list.items[i].role.rfind("rose:", 0) != 0) continue;
        last_rose = i;
        if (const auto* a = std::get_if<Arc>(&list.items[i].shape); a && a->stroke)
          band = std::max(band, a->stroke->width_mm);
      }
      for (std::size_t i = 0; i < list.items.size(); ++i) {
        const Item& item = list.items[i];
        if (item.role.rfind("target:", 0) != 0) continue;
        const std::string name = item.role.substr(7);
        const auto [near, far] = near_far(shape_bounds(item.shape, metrics), rose.centre);
        const Item* copy = list.find("target-over-rose:" + name);
        INFO(name << ": " << near << "–" << far << " mm from the own ship, rose radius "
                  << rose.radius_mm);
        // Clearly within the band's reach: drawn again, after every item of the rose.
        if (near < rose.radius_mm + band / 2 && far > rose.radius_mm - band / 2) {
          REQUIRE(copy);
          CHECK(copy - list.items.data() > static_cast<std::ptrdiff_t>(last_rose));
          CHECK(std::get<Symbol>(copy->shape).centre == std::get<Symbol>(item.shape).centre);
          ++redrawn;
        }
        // Clearly beyond it: drawn once.
        if (near > rose.radius_mm + 3 * band || far < rose.radius_mm - 2 * band) {
          CHECK_FALSE(copy);
          ++clear;
        }
      }
    }
  }
  // The set holds both kinds (scenario 1's frame (d) puts TS2 on the band).
  CHECK(redrawn >= 1);
  CHECK(clear >= 10);
}
