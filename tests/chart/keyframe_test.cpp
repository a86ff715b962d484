#include <catch2/catch.hpp>
#include <cmath>

#include "support/display_list.hpp"
#include "support/runs.hpp"
#include "vochart/chart/composite.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/chart/plots.hpp"
#include "vochart/core/angles.hpp"

using namespace vochart;
using namespace vochart::chart;
using Catch::Matchers::WithinAbs;

namespace {

struct Figure {
  std::string name;
  DisplayList list;
};

// Every figure `vochart render` draws for a run, in the three size presets.
std::vector<Figure> all_figures(const SimResult& run) {
  std::vector<Figure> out;
  for (const KeyFrame& f : run.keyframes)
    out.push_back({std::string("frame-") + f.label, build_keyframe(run, f)});
  for (const char* size : {"single", "double", "slide"}) {
    const FigurePreset preset = figure_preset(size);
    out.push_back({std::string("composite-") + size, build_composite(run, run.keyframes, preset)});
    for (PlotKind kind : all_plot_kinds()) {
      out.push_back({std::string("plot-") + plot_kind_name(kind) + "-" + size,
                     build_plot(run, kind, preset, run.keyframes)});
    }
  }
  return out;
}

double course_of(PointMm from, PointMm to) {
  return wrap_360(rad_to_deg(std::atan2(to.x_mm - from.x_mm, from.y_mm - to.y_mm)));
}

}  // namespace

TEST_CASE("every primitive of every figure lies inside its page", "[chart][layout]") {
  for (int scenario : {1, 2}) {
    for (const Figure& fig : all_figures(test::paper_run(scenario))) {
      REQUIRE(!fig.list.items.empty());
      for (const Item& item : fig.list.items) {
        INFO("scenario " << scenario << " " << fig.name << " " << item.role);
        CHECK(fig.list.page().contains(shape_bounds(item.shape, default_text_metrics()), 1e-6));
      }
    }
  }
}

TEST_CASE("labels overlap neither each other nor any symbol in the paper's scenarios",
          "[chart][legibility]") {
  const TextMetrics& m = default_text_metrics();
  for (int scenario : {1, 2}) {
    for (const Figure& fig : all_figures(test::paper_run(scenario))) {
      std::vector<std::pair<std::string, RectMm>> texts, symbols;
      for (const Item& item : fig.list.items) {
        if (std::holds_alternative<Text>(item.shape))
          texts.emplace_back(item.role, shape_bounds(item.shape, m));
        if (std::holds_alternative<Symbol>(item.shape))
          symbols.emplace_back(item.role, shape_bounds(item.shape, m));
      }
      REQUIRE(texts.size() > 5);
      for (std::size_t a = 0; a < texts.size(); ++a) {
        for (std::size_t b = a + 1; b < texts.size(); ++b) {
          INFO("scenario " << scenario << " " << fig.name << ": '" << texts[a].first << "' and '"
                           << texts[b].first << "'");
          CHECK_FALSE(texts[a].second.intersects(texts[b].second));
        }
        for (const auto& [role, box] : symbols) {
          INFO("scenario " << scenario << " " << fig.name << ": '" << texts[a].first
                           << "' over symbol '" << role << "'");
          CHECK_FALSE(texts[a].second.intersects(box));
        }
      }
    }
  }
}

TEST_CASE("items are drawn in ECDIS layer order, own ship above the targets", "[chart][layout]") {
  const SimResult& run = test::paper_run(1);
  const DisplayList list = build_keyframe(run, run.keyframes.at(1));
  REQUIRE(list.items.front().role == "sea");
  std::ptrdiff_t own = -1, last_target = -1, first_track = -1, last_cone = -1;
  for (std::size_t k = 0; k < list.items.size(); ++k) {
    if (k > 0) CHECK(list.items[k - 1].layer <= list.items[k].layer);
    const std::string& r = list.items[k].role;
    if (r == "own-ship") own = static_cast<std::ptrdiff_t>(k);
    if (r.starts_with("target:")) last_target = static_cast<std::ptrdiff_t>(k);
    if (r.starts_with("track:") && first_track < 0) first_track = static_cast<std::ptrdiff_t>(k);
    if (r.starts_with("cone:")) last_cone = static_cast<std::ptrdiff_t>(k);
  }
  REQUIRE(own >= 0);
  REQUIRE(last_target >= 0);
  CHECK(own > last_target);
  CHECK(last_cone < first_track);
}

TEST_CASE("collision-cone lines run from the own ship tangent to each safety circle",
          "[chart][cones]") {
  for (int scenario : {1, 2}) {
    const SimResult& run = test::paper_run(scenario);
    for (const KeyFrame& f : run.keyframes) {
      const DisplayList list = build_keyframe(run, f);
      const PointMm own = test::shapes_of<Symbol>(list, "own-ship").at(0)->centre;
      for (const TargetSpec& t : run.scenario.targets) {
        const auto circles = test::shapes_of<Arc>(list, "safety-circle:" + t.name);
        const auto edges = test::shapes_of<Path>(list, "cone-edge:" + t.name);
        if (circles.empty() || edges.empty()) continue;
        REQUIRE(edges.size() == 2);
        const Arc& circle = *circles[0];
        for (const Path* edge : edges) {
          const PointMm a = edge->points.front(), b = edge->points.back();
          CHECK_THAT(a.x_mm, WithinAbs(own.x_mm, 1e-9));
          CHECK_THAT(a.y_mm, WithinAbs(own.y_mm, 1e-9));
          const double len = std::hypot(b.x_mm - a.x_mm, b.y_mm - a.y_mm);
          const double dist = std::abs((b.x_mm - a.x_mm) * (a.y_mm - circle.centre.y_mm) -
                                       (a.x_mm - circle.centre.x_mm) * (b.y_mm - a.y_mm)) /
                              len;
          INFO("scenario " << scenario << " frame " << f.label << " " << t.name);
          CHECK_THAT(dist, WithinAbs(circle.radius_mm, 1e-6 * circle.radius_mm));
        }
      }
    }
  }
}

TEST_CASE(
    "the velocity inset's cones cross the own-speed circle exactly at the recorded colliding arcs",
    "[chart][inset]") {
  int checked = 0;
  for (int scenario : {1, 2}) {
    const SimResult& run = test::paper_run(scenario);
    for (const KeyFrame& f : run.keyframes) {
      const DisplayList list = build_keyframe(run, f);
      const Arc& circle = *test::shapes_of<Arc>(list, "inset:own-speed").at(0);
      const Decision& dec = run.instants[f.instant].decision;
      for (std::size_t i = 0; i < dec.targets.size(); ++i) {
        const std::string& name = run.scenario.targets[i].name;
        std::vector<double> crossings;
        for (const Path* edge : test::shapes_of<Path>(list, "inset:vo-edge:" + name)) {
          const PointMm a = edge->points.front(), b = edge->points.back();
          const double dx = b.x_mm - a.x_mm, dy = b.y_mm - a.y_mm;
          const double fx = a.x_mm - circle.centre.x_mm, fy = a.y_mm - circle.centre.y_mm;
          const double qa = dx * dx + dy * dy, qb = 2 * (fx * dx + fy * dy),
                       qc = fx * fx + fy * fy - circle.radius_mm * circle.radius_mm;
          const double disc = qb * qb - 4 * qa * qc;
          if (disc < 0) continue;
          for (double s : {-1.0, 1.0}) {
            const double t = (-qb + s * std::sqrt(disc)) / (2 * qa);
            if (t >= 0.0 && t <= 1.0)
              crossings.push_back(course_of(circle.centre, {a.x_mm + t * dx, a.y_mm + t * dy}));
          }
        }
        std::vector<double> ends;
        for (const CourseArc& arc : dec.targets[i].colliding.arcs()) {
          if (arc.width_deg >= 360.0) continue;
          ends.push_back(arc.from_deg);
          ends.push_back(arc.to_deg());
        }
        INFO("scenario " << scenario << " frame " << f.label << " " << name);
        REQUIRE(crossings.size() == ends.size());
        for (double e : ends) {
          double best = 360.0;
          for (double c : crossings) best = std::min(best, std::abs(wrap_180(c - e)));
          CHECK(best < 0.01);
          ++checked;
        }
      }
    }
  }
  CHECK(checked >= 8);
}

TEST_CASE("targets in conflict that the decision considers are red and larger, the others ARPAT",
          "[chart][symbols]") {
  const ChartStyle style;
  int dangerous = 0, safe = 0;
  for (int scenario : {1, 2}) {
    const SimResult& run = test::paper_run(scenario);
    for (const KeyFrame& f : run.keyframes) {
      const DisplayList list = build_keyframe(run, f);
      const Instant& in = run.instants[f.instant];
      for (std::size_t i = 0; i < in.targets.size(); ++i) {
        if (run.scenario.targets[i].is_static) continue;
        const std::string& name = run.scenario.targets[i].name;
        const Symbol& s = *test::shapes_of<Symbol>(list, "target:" + name).at(0);
        const TargetAssessment& a = in.decision.targets[i];
        const bool conflict = a.conflict && a.considered;
        INFO("scenario " << scenario << " frame " << f.label << " " << name);
        CHECK(s.stroke.token == (conflict ? "DNGHL" : "ARPAT"));
        CHECK(s.size_mm == (conflict ? style.dangerous_target_mm : style.target_mm));
        const auto cone = test::shapes_of<Path>(list, "cone:" + name);
        // An ignored target's cone is an outline (truthful_frames_test checks those).
        if (!cone.empty() && a.considered)
          CHECK(cone[0]->fill->token == (conflict ? "CONED" : "CONEC"));
        (conflict ? dangerous : safe) += 1;
      }
    }
  }
  CHECK(dangerous > 0);
  CHECK(safe > 0);
}

TEST_CASE("static targets are drawn as hazards with a danger highlight", "[chart][symbols]") {
  const SimResult& run = test::paper_run(2);
  const DisplayList list = build_keyframe(run, run.keyframes.at(0));
  for (const TargetSpec& t : run.scenario.targets) {
    if (!t.is_static) continue;
    const auto hazard = test::shapes_of<Symbol>(list, "hazard:" + t.name);
    REQUIRE(hazard.size() == 1);
    CHECK(hazard[0]->stroke.token == "DNGHL");
    const Arc& area = *test::shapes_of<Arc>(list, "hazard-area:" + t.name).at(0);
    CHECK(area.fill->token == "DNGHL");
    CHECK_THAT(area.fill->opacity, WithinAbs(0.25, 1e-12));  // S-52 transparency 3
    CHECK(test::shapes_of<Symbol>(list, "target:" + t.name).empty());
  }
}

TEST_CASE("the data box shows the decision's figures for the frame", "[chart][data-box]") {
  const SimResult& run = test::paper_run(1);
  const KeyFrame& f = run.keyframes.at(1);
  const DisplayList list = build_keyframe(run, f);
  const Decision& dec = run.instants[f.instant].decision;
  const auto psi_d = test::shapes_of<Text>(list, "data:demand:a-value");
  REQUIRE(psi_d.size() == 1);
  char expected[32];
  std::snprintf(expected, sizeof expected, "%05.1f°", wrap_360(dec.demanded_course_deg));
  CHECK(psi_d[0]->text == expected);
  const auto rng = test::shapes_of<Text>(list, "data:TS1:b-value");
  REQUIRE(rng.size() == 1);
  std::snprintf(expected, sizeof expected, "%.2f NM", dec.targets[0].range_m / 1852.0);
  CHECK(rng[0]->text == expected);
}
