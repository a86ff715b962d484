// Hazards, safety circles, collision cones in position space and the course rose
// (docs/chart-conventions.md "What no standard covers": cones DNGHL while the course lies inside,
// CHGRF otherwise).
#include <algorithm>
#include <cmath>

#include "frame_parts.hpp"
#include "label_placer.hpp"
#include "page_geometry.hpp"
#include "vochart/core/angles.hpp"

namespace vochart::chart::detail {

namespace {

// A circle as an Arc when it fits the chart area, else as its clipped outline, so that nothing
// leaves the area even with a scenario's narrow `view`.
void add_circle(const FrameContext& c, Layer layer, const std::string& role, PointMm centre,
                double radius_mm, const StrokeStyle& s, const std::optional<FillStyle>& f) {
  const RectMm box{centre.x_mm - radius_mm, centre.y_mm - radius_mm, 2 * radius_mm, 2 * radius_mm};
  if (c.view.area().contains(box.inflated(s.width_mm / 2))) {
    c.add(layer, role, Arc{centre, radius_mm, 0.0, 360.0, false, s, f});
    return;
  }
  const std::vector<PointMm> ring = arc_points(centre, radius_mm, 0.0, 360.0, 1.0);
  if (f) {
    auto clipped = clip_polygon(ring, c.view.area());
    if (!clipped.empty()) c.add(layer, role, Path{std::move(clipped), true, std::nullopt, f});
  }
  c.add_clipped(layer, role, ring, s);
}

bool is_static(const FrameContext& c, std::size_t i) {
  return c.result.scenario.targets[i].is_static;
}

}  // namespace

void draw_hazards_and_circles(const FrameContext& c) {
  const ChartStyle& st = c.style;
  for (std::size_t i = 0; i < c.now.targets.size(); ++i) {
    const TargetState& t = c.now.targets[i];
    const PointMm at = c.page(t.position_m);
    const double r_mm = c.result.scenario.targets[i].radius_m * c.view.mm_per_m();
    const bool danger = c.threat(i) || is_static(c, i);
    add_circle(c, Layer::Hazards, "safety-circle:" + c.target_name(i), at, r_mm,
               stroke(danger ? st.danger : st.circle, st.thin_mm, st.dash_mm), std::nullopt);
    if (is_static(c, i) && c.view.area().contains(at)) {
      // A static target is a hazard: a danger highlight, DNGHL at transparency 3 with an outline.
      if (!c.on_chart(at)) continue;  // off the chart: its circle's arc only
      c.add(Layer::Hazards, "hazard-area:" + c.target_name(i),
            Arc{at, r_mm, 0.0, 360.0, false, std::nullopt, fill(st.danger, 3)});
      c.add(Layer::Hazards, "hazard:" + c.target_name(i),
            Symbol{SymbolKind::Hazard, at, 0.0, st.hazard_mm, stroke(st.danger, st.medium_mm),
                   fill(st.danger, 1)});
    }
  }
}

void draw_action_range(const FrameContext& c) {
  const std::optional<double>& range_m = c.now.decision.action_range_m;
  if (!range_m) return;
  const ChartStyle& st = c.style;
  // S-52 range rings: thin and dashed, in a neutral colour under the ships (longer dashes than a
  // safety circle's, so the two read apart).
  std::vector<double> dash = st.dash_mm;
  for (double& d : dash) d *= 2.0;
  add_circle(c, Layer::Hazards, "action-range", c.page(c.own_position()),
             *range_m * c.view.mm_per_m(), stroke(st.cone_clear, st.thin_mm, dash), std::nullopt);
}

std::string ignored_note(const TargetAssessment& a) {
  switch (a.ignored) {
    case Ignored::No:
      return {};
    case Ignored::BeyondActionRange:
      return "ignored: beyond action range";
    case Ignored::StandOn:
      return "ignored: standing on";
  }
  return {};
}

void draw_collision_cones(const FrameContext& c) {
  const ChartStyle& st = c.style;
  const Eigen::Vector2d own = c.own_position();
  const PointMm own_page = c.page(own);
  for (std::size_t i = 0; i < c.now.targets.size(); ++i) {
    const TargetAssessment& a = c.now.decision.targets[i];
    if (a.inside_radius || a.coincident) continue;  // no cone: the own ship is inside R
    // The cone the decision used (its axis and half angle), not one worked out again.
    const double d = a.range_m;
    const double radius_m = c.result.scenario.targets[i].radius_m;
    const double alpha_deg = a.cone_half_angle_deg;
    const double axis_deg = a.bearing_deg;
    const double tangent_mm =
        std::sqrt(std::max(0.0, d * d - radius_m * radius_m)) * c.view.mm_per_m();
    const PointMm centre = c.page(c.now.targets[i].position_m);
    // The cone up to the circle: own ship, right tangent point, the near arc, left tangent point.
    std::vector<PointMm> cone{own_page};
    for (const PointMm& q : arc_points(centre, radius_m * c.view.mm_per_m(),
                                       axis_deg + 90.0 + alpha_deg, 180.0 - 2.0 * alpha_deg, 3.0)) {
      cone.push_back(q);
    }
    const bool hot = c.threat(i);
    const std::string& token = hot ? st.cone_danger : st.cone_clear;
    if (c.ignored(i)) {
      // Ignored by the decision (beyond the action range, standing on): an outline, no fill, so
      // that a target the own ship does not act on never reads as a conflict.
      cone.push_back(own_page);
      c.add_clipped(Layer::Cones, "cone:" + c.target_name(i), cone,
                    stroke(st.cone_clear, st.thin_mm, st.dot_mm));
    } else if (auto clipped = clip_polygon(cone, c.view.area()); !clipped.empty()) {
      c.add(Layer::Cones, "cone:" + c.target_name(i),
            Path{std::move(clipped), true, std::nullopt, fill(token, hot ? 2 : 3)});
    }
    // The edge lines l(2i−1), l(2i+1), a little past the tangent points; dotted when ignored.
    const StrokeStyle edge = stroke(token, hot ? st.medium_mm : st.thin_mm,
                                    a.considered ? std::vector<double>{} : st.dot_mm);
    c.add_clipped(
        Layer::Cones, "cone-edge:" + c.target_name(i),
        {own_page, offset(own_page, page_direction(axis_deg - alpha_deg), tangent_mm * 1.08)},
        edge);
    c.add_clipped(
        Layer::Cones, "cone-edge:" + c.target_name(i),
        {own_page, offset(own_page, page_direction(axis_deg + alpha_deg), tangent_mm * 1.08)},
        edge);
  }
}

namespace {

// A target passing near R lies under the rose where the chart's scale makes R about the rose's
// radius (the closest approach in the chart of a long encounter): its symbol is drawn again over
// the rose, so that the frame of the pass shows the ship. The rose spans [inner, outer] mm from
// the own ship.
void redraw_targets_over_rose(const FrameContext& c, PointMm at, double inner, double outer) {
  const std::string symbol_role = c.prefix + "target:";
  const std::size_t count = c.out.items.size();
  for (std::size_t k = 0; k < count; ++k) {
    if (c.out.items[k].layer != Layer::Targets || c.out.items[k].role.rfind(symbol_role, 0) != 0)
      continue;
    const Item item = c.out.items[k];  // a copy: adding may move the items
    const RectMm box = shape_bounds(item.shape, c.metrics);
    const double far_x = std::max(std::abs(box.x_mm - at.x_mm), std::abs(box.right_mm() - at.x_mm));
    const double far_y =
        std::max(std::abs(box.y_mm - at.y_mm), std::abs(box.bottom_mm() - at.y_mm));
    if (distance_to_box_mm(at, box) > outer || std::hypot(far_x, far_y) < inner) continue;
    c.add(Layer::Rings, "target-over-rose:" + item.role.substr(symbol_role.size()), item.shape);
  }
}

}  // namespace

void draw_course_rose(const FrameContext& c) {
  const ChartStyle& st = c.style;
  const Decision& dec = c.now.decision;
  const PointMm at = c.page(c.own_position());
  const double r = st.rose_radius_mm;
  c.add(Layer::Rings, "rose:ring",
        Arc{at, r, 0.0, 360.0, false, stroke(st.circle, st.thin_mm * 0.75), std::nullopt});
  for (const CourseArc& arc : dec.forbidden.arcs()) {
    c.add(Layer::Rings, "rose:forbidden",
          Arc{at, r, arc.from_deg, arc.width_deg, false, stroke(st.danger, st.rose_band_mm),
              std::nullopt});
  }
  for (const CourseArc& arc : dec.admissible.arcs()) {
    c.add(Layer::Rings, "rose:admissible",
          Arc{at, r, arc.from_deg, arc.width_deg, false, stroke(st.admissible, st.rose_band_mm),
              std::nullopt});
  }
  const StrokeStyle tick = stroke(st.circle, st.thin_mm);
  for (int deg = 0; deg < 360; deg += 30) {
    const PointMm u = page_direction(deg);
    const double out = deg % 90 == 0 ? 1.6 : 0.9;
    c.add(Layer::Rings, "rose:tick",
          Path{{offset(at, u, r + st.rose_band_mm / 2),
                offset(at, u, r + st.rose_band_mm / 2 + out * st.time_mark_mm)},
               false,
               tick,
               std::nullopt});
  }
  // ψ: a bar across the band; ψd: a wedge outside the band pointing in.
  const PointMm u = page_direction(dec.course_deg);
  c.add(Layer::Rings, "rose:psi",
        Path{{offset(at, u, r - st.rose_band_mm), offset(at, u, r + st.rose_band_mm)},
             false,
             stroke(st.own, st.medium_mm),
             std::nullopt});
  const PointMm ud = page_direction(dec.demanded_course_deg);
  const PointMm side = page_direction(dec.demanded_course_deg + 90.0);
  const PointMm wedge_tip = offset(at, ud, r + st.rose_band_mm / 2);
  const PointMm wedge_back = offset(at, ud, r + st.rose_band_mm / 2 + 1.6 * st.time_mark_mm * 1.5);
  c.add(Layer::Rings, "rose:psi-d",
        Path{{wedge_tip, offset(wedge_back, side, st.time_mark_mm),
              offset(wedge_back, side, -st.time_mark_mm)},
             true,
             stroke(st.mariner, st.thin_mm),
             fill(st.mariner)});
  redraw_targets_over_rose(c, at, r - st.rose_band_mm,
                           r + st.rose_band_mm / 2 + 2.4 * st.time_mark_mm);
}

}  // namespace vochart::chart::detail
