// Chart furniture (north arrow, scale bar, panel label) in corners the ships leave free: on every
// shipped and generated run, in every key frame and every composite panel, no ship symbol, course
// rose or safety circle has its bounding box on a furniture item's.

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "support/chart_figures.hpp"
#include "vochart/chart/text_metrics.hpp"

using namespace vochart;
using namespace vochart::chart;

namespace {

// The role without its panel prefix ("a/rose:ring" → "rose:ring").
std::string base_role(const std::string& role, const std::string& prefix) {
  return role.starts_with(prefix) ? role.substr(prefix.size()) : std::string{};
}

bool is_furniture(const std::string& base) {
  return base.starts_with("north-arrow") || base.starts_with("scale-bar") || base == "panel-label";
}

bool is_ship_rose_or_circle(const Item& it, const std::string& base) {
  const bool ship =
      std::holds_alternative<Symbol>(it.shape) &&
      (base.starts_with("target:") || base.starts_with("hazard:") || base == "own-ship");
  return ship || base.starts_with("rose:") || base.starts_with("safety-circle:");
}

}  // namespace

TEST_CASE("no ship, course rose or safety circle lies on the north arrow, scale bar or panel label",
          "[chart][furniture]") {
  int panels = 0, checked = 0, moved = 0;
  for (const test::ChartFigure& fig : test::all_chart_figures()) {
    for (const auto& [prefix, frame] : fig.panels) {
      std::vector<std::pair<std::string, RectMm>> furniture, symbols;
      for (const Item& it : fig.list.items) {
        const std::string base = base_role(it.role, prefix);
        if (base.empty()) continue;
        const RectMm box = shape_bounds(it.shape, default_text_metrics());
        if (is_furniture(base)) furniture.emplace_back(base, box);
        if (is_ship_rose_or_circle(it, base)) symbols.emplace_back(base, box);
      }
      REQUIRE(furniture.size() >= 5);  // arrow and "N", bar segments and length, panel label
      for (const auto& [f_role, f_box] : furniture) {
        for (const auto& [s_role, s_box] : symbols) {
          INFO(fig.name << " " << prefix << ": '" << s_role << "' on '" << f_role << "'");
          CHECK_FALSE(s_box.intersects(f_box));
          ++checked;
        }
      }
      // Whether the arrow left its usual corner, top left.
      const Item* border = fig.list.find(prefix + "chart-border");
      const Item* arrow = fig.list.find(prefix + "north-arrow");
      REQUIRE(border != nullptr);
      REQUIRE(arrow != nullptr);
      const RectMm area = shape_bounds(border->shape, default_text_metrics());
      const PointMm at = shape_bounds(arrow->shape, default_text_metrics()).centre();
      if (at.x_mm > area.centre().x_mm || at.y_mm > area.centre().y_mm) ++moved;
      ++panels;
    }
  }
  CHECK(panels > 300);
  CHECK(checked > 10000);
  // The usual corners serve most panels; the test must also see the ones that moved.
  INFO("panels with the north arrow moved: " << moved);
  CHECK(moved > 0);
  CHECK(moved * 4 < panels);
}

TEST_CASE("freeing the furniture's corners does not shrink the encounter into the chart's middle",
          "[chart][furniture]") {
  // The ships of a composite's key frames, in panel fractions: fitted to the encounter, they span
  // much of the chart in one direction at least; zooming out by several times (as an unbounded
  // search for free corners once did) leaves them a small cluster in the middle.
  double least = 1.0;
  std::string least_name;
  for (const test::ChartFigure& fig : test::all_chart_figures()) {
    if (fig.panels.size() < 3) continue;  // a composite: the story's frames share one view
    double min_x = 1.0, max_x = 0.0, min_y = 1.0, max_y = 0.0;
    for (const auto& [prefix, frame] : fig.panels) {
      const Item* border = fig.list.find(prefix + "chart-border");
      REQUIRE(border);
      const auto& corners = std::get<Path>(border->shape).points;
      const RectMm area{corners[0].x_mm, corners[0].y_mm, corners[2].x_mm - corners[0].x_mm,
                        corners[2].y_mm - corners[0].y_mm};
      for (const Item& it : fig.list.items) {
        const std::string base = base_role(it.role, prefix);
        if (!std::holds_alternative<Symbol>(it.shape)) continue;
        if (!base.starts_with("target:") && base != "own-ship") continue;
        const PointMm at = std::get<Symbol>(it.shape).centre;
        const double fx = (at.x_mm - area.x_mm) / area.width_mm;
        const double fy = (at.y_mm - area.y_mm) / area.height_mm;
        min_x = std::min(min_x, fx), max_x = std::max(max_x, fx);
        min_y = std::min(min_y, fy), max_y = std::max(max_y, fy);
      }
    }
    const double span = std::max(max_x - min_x, max_y - min_y);
    if (span < least) least = span, least_name = fig.name;
  }
  INFO("least span " << least << " in " << least_name);
  CHECK(least >= 0.3);
}
