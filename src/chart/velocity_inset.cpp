// The velocity-space inset (the paper's Fig. 1 and 2): own-speed circle, each target's velocity
// obstacle as a cone with its apex at the target's velocity, current and demanded velocities,
// forbidden and admissible arcs on the own-speed circle. North up, like the chart.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "frame_parts.hpp"
#include "page_geometry.hpp"
#include "vochart/core/angles.hpp"

namespace vochart::chart::detail {

namespace {

void arrow(const FrameContext& c, const std::string& role, PointMm from, PointMm to,
           const StrokeStyle& s) {
  const double len = distance_mm(from, to);
  if (len <= 0.0) return;
  const PointMm u{(to.x_mm - from.x_mm) / len, (to.y_mm - from.y_mm) / len};
  const PointMm n{-u.y_mm, u.x_mm};
  const double head = std::min(len * 0.4, 3.2 * s.width_mm + 1.0 * c.style.time_mark_mm);
  const PointMm back = offset(to, u, -head);
  c.add(Layer::FurnitureContent, role, Path{{from, back}, false, s, std::nullopt});
  c.add(Layer::FurnitureContent, role + ":head",
        Path{{to, offset(back, n, head * 0.45), offset(back, n, -head * 0.45)},
             true,
             std::nullopt,
             fill(s.token)});
}

}  // namespace

std::string velocity_inset_title(const TextMetrics& metrics, double size_mm, double width_mm) {
  const std::string full = "VELOCITY SPACE";
  return metrics.width_mm(full, size_mm, true) <= width_mm ? full : "VELOCITY";
}

void draw_velocity_inset(const FrameContext& c, const RectMm& box) {
  const ChartStyle& st = c.style;
  const Decision& dec = c.now.decision;
  const std::vector<PointMm> frame{{box.x_mm, box.y_mm},
                                   {box.right_mm(), box.y_mm},
                                   {box.right_mm(), box.bottom_mm()},
                                   {box.x_mm, box.bottom_mm()}};
  c.add(Layer::Furniture, "inset", Path{frame, true, stroke(st.border, st.thin_mm), fill(st.page)});
  LabelPlacer labels(box.inflated(-st.gap_mm / 2), c.metrics);

  // The full title where it fits the inset, else the short one (docs/chart-conventions.md).
  Text title =
      c.text(velocity_inset_title(c.metrics, st.text_mm, box.width_mm - 2 * st.gap_mm), 1.0, true);
  title.anchor = {box.x_mm + st.gap_mm, box.y_mm + st.gap_mm};
  title.align = Anchor::TopLeft;
  c.add(Layer::Text, "inset:title", labels.fixed(title));
  const double title_h = (kAscentEm + kDescentEm) * title.size_mm + st.gap_mm;
  const RectMm plot{box.x_mm + st.gap_mm, box.y_mm + title_h + st.gap_mm,
                    box.width_mm - 2 * st.gap_mm, box.height_mm - title_h - 2 * st.gap_mm};

  const double own_speed = c.result.scenario.own_ship.speed_mps;
  double v_max = own_speed;
  for (const TargetState& t : c.now.targets) v_max = std::max(v_max, t.velocity_mps.norm());
  const double mm_per_mps =
      std::min(plot.width_mm, plot.height_mm) / 2 / (1.2 * std::max(v_max, 0.1));
  const PointMm origin = plot.centre();
  auto to_page = [&](const Eigen::Vector2d& v) {
    return PointMm{origin.x_mm + v.y() * mm_per_mps, origin.y_mm - v.x() * mm_per_mps};
  };

  const StrokeStyle axis = stroke(st.neutral, st.thin_mm * 0.75, st.dot_mm);
  c.add(
      Layer::FurnitureContent, "inset:axis",
      Path{{{plot.x_mm, origin.y_mm}, {plot.right_mm(), origin.y_mm}}, false, axis, std::nullopt});
  c.add(
      Layer::FurnitureContent, "inset:axis",
      Path{{{origin.x_mm, plot.y_mm}, {origin.x_mm, plot.bottom_mm()}}, false, axis, std::nullopt});

  const Eigen::Vector2d own{c.now.own.x_m, c.now.own.y_m};
  for (std::size_t i = 0; i < c.now.targets.size(); ++i) {
    const TargetAssessment& a = dec.targets[i];
    const TargetState& t = c.now.targets[i];
    const std::string name = c.target_name(i);
    const PointMm apex = to_page(t.velocity_mps);
    if (!a.inside_radius && !a.coincident) {
      // The cone the decision used (its axis and half angle), not one worked out again.
      const double alpha = a.cone_half_angle_deg;
      const double axis_deg = a.bearing_deg;
      const double reach = 3.0 * (plot.width_mm + plot.height_mm);
      const PointMm l = offset(apex, page_direction(axis_deg - alpha), reach);
      const PointMm r = offset(apex, page_direction(axis_deg + alpha), reach);
      const std::string& token = c.threat(i) ? st.cone_danger : st.cone_clear;
      auto cone = clip_polygon({apex, l, r}, plot);
      // An ignored target's obstacle: its edges only (as on the chart).
      if (!cone.empty() && !c.ignored(i))
        c.add(Layer::FurnitureContent, "inset:vo:" + name,
              Path{std::move(cone), true, std::nullopt, fill(token, 3)});
      const StrokeStyle edge =
          stroke(token, st.thin_mm, a.considered ? std::vector<double>{} : st.dot_mm);
      for (const PointMm& end : {l, r}) {
        for (auto& piece : clip_polyline({apex, end}, plot)) {
          c.add(Layer::FurnitureContent, "inset:vo-edge:" + name,
                Path{std::move(piece), false, edge, std::nullopt});
        }
      }
    }
    if (plot.contains(apex)) {
      c.add(Layer::FurnitureContent, "inset:target-velocity:" + name,
            Symbol{SymbolKind::PastPosition, apex, 0.0, st.past_dot_mm * 1.6,
                   stroke(st.target, st.thin_mm), fill(st.target)});
      labels.block(RectMm{apex.x_mm - st.past_dot_mm, apex.y_mm - st.past_dot_mm,
                          2 * st.past_dot_mm, 2 * st.past_dot_mm});
    }
  }

  const double r_mm = own_speed * mm_per_mps;
  c.add(Layer::FurnitureContent, "inset:own-speed",
        Arc{origin, r_mm, 0.0, 360.0, false, stroke(st.own, st.thin_mm), std::nullopt});
  const double band = st.rose_band_mm * 0.7;
  for (const CourseArc& arc : dec.forbidden.arcs()) {
    c.add(Layer::FurnitureContent, "inset:forbidden",
          Arc{origin, r_mm, arc.from_deg, arc.width_deg, false, stroke(st.danger, band),
              std::nullopt});
  }
  for (const CourseArc& arc : dec.admissible.arcs()) {
    c.add(Layer::FurnitureContent, "inset:admissible",
          Arc{origin, r_mm, arc.from_deg, arc.width_deg, false, stroke(st.admissible, band),
              std::nullopt});
  }
  arrow(c, "inset:demanded", origin, to_page(velocity_vector(own_speed, dec.demanded_course_deg)),
        stroke(st.mariner, st.medium_mm));
  arrow(c, "inset:velocity", origin, to_page(velocity_vector(own_speed, dec.course_deg)),
        stroke(st.own, st.medium_mm));
  c.add(Layer::FurnitureContent, "inset:origin",
        Symbol{SymbolKind::PastPosition, origin, 0.0, st.past_dot_mm, stroke(st.own, st.thin_mm),
               fill(st.own)});

  // Labels last, clear of the arrows and the circle; they may cross the thin cone edges and
  // axes (as on the chart) rather than be left out where the cones fill a small inset.
  for (const Item& item : c.out.items) {
    if (!item.role.starts_with(c.prefix + "inset:")) continue;
    if (const auto* path = std::get_if<Path>(&item.shape); path && path->stroke) {
      const std::string base = item.role.substr(c.prefix.size());
      const bool soft = base.starts_with("inset:vo-edge:") || base == "inset:axis";
      for (std::size_t k = 0; k + 1 < path->points.size(); ++k)
        labels.block_segment(path->points[k], path->points[k + 1], path->stroke->width_mm + 0.5,
                             soft);
    }
  }
  // The own-speed circle: labels keep off it, leaders may cross it (to a dot inside it).
  for (const PointMm& q : arc_points(origin, r_mm, 0.0, 360.0, 6.0))
    labels.block_mark({q.x_mm - band, q.y_mm - band, 2 * band, 2 * band});
  // Targets whose dots lie closer than a line of text share one label "TS2, TS3": two labels
  // would have no room between them.
  const double share_mm = st.text_mm;
  // Each label nearer its own dot than any other (or joined to it by a leader).
  for (std::size_t i = 0; i < c.now.targets.size(); ++i) {
    const PointMm apex = to_page(c.now.targets[i].velocity_mps);
    if (plot.contains(apex) && !c.result.scenario.targets[i].is_static) labels.add_anchor(apex);
  }
  std::vector<PointMm> labelled;
  for (std::size_t i = 0; i < c.now.targets.size(); ++i) {
    const PointMm apex = to_page(c.now.targets[i].velocity_mps);
    if (!plot.contains(apex) || c.result.scenario.targets[i].is_static) continue;
    bool shared = false;
    for (const PointMm& q : labelled) shared = shared || distance_mm(q, apex) < share_mm;
    if (shared) continue;
    labelled.push_back(apex);
    std::string names = c.target_name(i);
    bool any_threat = c.threat(i);
    for (std::size_t j = i + 1; j < c.now.targets.size(); ++j) {
      const PointMm other = to_page(c.now.targets[j].velocity_mps);
      if (c.result.scenario.targets[j].is_static || !plot.contains(other) ||
          distance_mm(other, apex) >= share_mm)
        continue;
      names += ", " + c.target_name(j);
      any_threat = any_threat || c.threat(j);
    }
    Text t = c.text(names);
    t.token = any_threat ? st.danger : st.target;
    const PlacedLabel placed = labels.place_with_leader(t, apex, st.past_dot_mm + st.gap_mm * 0.5);
    // A small inset may have no room: the dot unlabelled beats a label over another's.
    if (!placed.free) continue;
    if (placed.leader) {
      c.add(Layer::FurnitureContent, "inset:leader:" + c.target_name(i),
            Path{{placed.leader->first, placed.leader->second},
                 false,
                 stroke(t.token, st.thin_mm * 0.75),
                 std::nullopt});
    }
    c.add(Layer::Text, "inset:label:" + c.target_name(i), placed.text);
  }
  Text sog = c.text("|V| = " + format_speed(own_speed));
  sog.token = st.text_secondary;
  sog.anchor = {box.x_mm + st.gap_mm, box.bottom_mm() - st.gap_mm};
  sog.align = Anchor::BottomLeft;
  const RectMm sog_box = text_box(sog, c.metrics);
  // Only where nothing crosses it, cone edges included: the inset can do without it.
  bool free = true;
  for (const RectMm& b : labels.boxes()) free = free && !b.intersects(sog_box);
  for (const Item& item : c.out.items) {
    const auto* path = std::get_if<Path>(&item.shape);
    if (free && path && path->stroke && item.role.starts_with(c.prefix + "inset:"))
      free = clip_polyline(path->points, sog_box).empty();
  }
  if (free) c.add(Layer::Text, "inset:speed-label", labels.fixed(sog));
}

}  // namespace vochart::chart::detail
