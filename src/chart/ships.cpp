// Past tracks, targets and the own ship (docs/chart-conventions.md "Symbols"), and the labels that
// name them.
#include <algorithm>
#include <cmath>

#include "frame_parts.hpp"
#include "page_geometry.hpp"
#include "vochart/core/angles.hpp"

namespace vochart::chart::detail {

namespace {

// Every instant one second apart (or every instant when Δc is longer), up to the frame.
std::size_t track_stride(const FrameContext& c) {
  return std::max<std::size_t>(
      1, static_cast<std::size_t>(std::lround(1.0 / c.result.scenario.control_period_s)));
}

template <typename Position>
void draw_track(const FrameContext& c, const std::string& role, const Position& position,
                const StrokeStyle& line, const std::string& dot_token) {
  const std::size_t stride = track_stride(c);
  std::vector<PointMm> points;
  for (std::size_t k = 0; k <= c.frame.instant; k += stride)
    points.push_back(c.page(position(c.result.instants[k])));
  points.push_back(c.page(position(c.now)));
  c.add_clipped(Layer::Tracks, role, thin_polyline(points, c.style.track_tolerance_mm), line);
  // Past positions: dots equally spaced in time.
  const double dt = c.style.past_dot_interval_s;
  for (double t = dt; t < c.now.t_s - 1e-9; t += dt) {
    const PointMm p = c.page(position(c.result.instants[c.result.instant_at(t)]));
    if (!c.view.area().contains(p)) continue;
    c.add(Layer::Tracks, role + ":dot",
          Symbol{SymbolKind::PastPosition, p, 0.0, c.style.past_dot_mm,
                 stroke(dot_token, c.style.thin_mm), fill(dot_token)});
  }
}

}  // namespace

void draw_tracks(const FrameContext& c) {
  const ChartStyle& st = c.style;
  draw_track(
      c, "track:own", [](const Instant& in) { return Eigen::Vector2d(in.own.x_m, in.own.y_m); },
      stroke(st.own_track, st.medium_mm), st.own_track);
  for (std::size_t i = 0; i < c.now.targets.size(); ++i) {
    if (c.result.scenario.targets[i].is_static) continue;
    draw_track(
        c, "track:" + c.target_name(i), [i](const Instant& in) { return in.targets[i].position_m; },
        stroke(st.target, st.thin_mm), st.target);
  }
}

void draw_targets(const FrameContext& c) {
  const ChartStyle& st = c.style;
  for (std::size_t i = 0; i < c.now.targets.size(); ++i) {
    if (c.result.scenario.targets[i].is_static) continue;
    const TargetState& t = c.now.targets[i];
    const PointMm at = c.page(t.position_m);
    if (!c.on_chart(at)) continue;  // a ship off the chart has no symbol (its track is clipped)
    const bool danger = c.threat(i);
    const std::string& token = danger ? st.danger : st.target;
    const double size = danger ? st.dangerous_target_mm : st.target_mm;
    const PointMm ahead = page_direction(t.course_deg);
    const std::string name = c.target_name(i);
    // COG/SOG vector, dashed, the same vector time as the own ship's.
    const double vector_mm = t.velocity_mps.norm() * st.vector_time_s * c.view.mm_per_m();
    c.add_clipped(Layer::Targets, "vector:" + name, {at, offset(at, ahead, vector_mm)},
                  stroke(token, danger ? st.bold_mm : st.medium_mm, st.vector_dash_mm));
    // Heading line: solid, twice the triangle length, from the apex.
    const PointMm apex = offset(at, ahead, size / 2);
    c.add_clipped(Layer::Targets, "heading:" + name, {apex, offset(apex, ahead, 2 * size)},
                  stroke(token, danger ? st.medium_mm : st.thin_mm));
    c.add(Layer::Targets, "target:" + name,
          Symbol{SymbolKind::Target, at, t.course_deg, size,
                 stroke(token, danger ? st.bold_mm : st.medium_mm), fill(token, 3)});
  }
}

void draw_own_ship(const FrameContext& c) {
  const ChartStyle& st = c.style;
  const PointMm at = c.page(c.own_position());
  if (!c.on_chart(at)) return;
  const double course = c.now.own.course_deg;
  const PointMm ahead = page_direction(course);
  const PointMm beam = page_direction(course + 90.0);
  const double speed = c.result.scenario.own_ship.speed_mps;
  const double per_minute_mm = speed * 60.0 * c.view.mm_per_m();
  const double vector_mm = speed * st.vector_time_s * c.view.mm_per_m();
  // Heading line solid and thinner than the vector, reaching past the vector's end.
  c.add_clipped(Layer::OwnShip, "own-heading",
                {at, offset(at, ahead, std::max(st.heading_line_mm, vector_mm * 1.2))},
                stroke(st.own, st.thin_mm));
  c.add_clipped(Layer::OwnShip, "own-beam",
                {offset(at, beam, -st.beam_line_mm / 2), offset(at, beam, st.beam_line_mm / 2)},
                stroke(st.own, st.thin_mm));
  c.add_clipped(Layer::OwnShip, "own-vector", {at, offset(at, ahead, vector_mm)},
                stroke(st.own, st.bold_mm, st.vector_dash_mm));
  // Time marks: a thin bar every minute, a thick one every six.
  for (int minute = 1; minute * 60.0 <= st.vector_time_s + 1e-9; ++minute) {
    const bool major = minute % 6 == 0;
    const PointMm m = offset(at, ahead, minute * per_minute_mm);
    const double half = major ? st.time_mark_major_mm : st.time_mark_mm;
    c.add_clipped(Layer::OwnShip, "own-vector:mark",
                  {offset(m, beam, -half), offset(m, beam, half)},
                  stroke(st.own, major ? st.bold_mm : st.thin_mm));
  }
  c.add(Layer::OwnShip, "own-ship",
        Symbol{SymbolKind::OwnShip, at, course, st.own_ship_mm, stroke(st.own, st.medium_mm),
               fill(st.sea, 1)});
}

namespace {

// Up to 36 points on the action-range ring inside the chart, the diagonals first (where the ring
// is least likely to run along a track).
std::vector<PointMm> ring_label_places(const FrameContext& c, double radius_mm) {
  std::vector<PointMm> out;
  const PointMm own = c.page(c.own_position());
  const RectMm inner = c.view.area().inflated(-2.0 * c.style.text_mm);
  // The four diagonals first, then each turned on by 10° steps: 36 places.
  for (int step = 0; step < 9; ++step) {
    for (int quadrant = 0; quadrant < 4; ++quadrant) {
      const double deg = 45.0 + 90.0 * quadrant + 10.0 * step;
      const PointMm p = offset(own, page_direction(deg), radius_mm);
      if (inner.contains(p)) out.push_back(p);
    }
  }
  return out;
}

// A placed label "label:<name>" and its leader line "leader:<name>", if it has one.
void add_label(const FrameContext& c, const std::string& name, const PlacedLabel& placed,
               const std::string& token) {
  if (placed.leader) {
    c.add(Layer::Rings, "leader:" + name,
          Path{{placed.leader->first, placed.leader->second},
               false,
               stroke(token, c.style.thin_mm * 0.75),
               std::nullopt});
  }
  c.add(Layer::Text, "label:" + name, placed.text);
}

// The rose's ψ and ψd labels, the lowest of the chart's labels (docs/chart-conventions.md
// "Labels"): each only where it is free, ψ first; the marks and the legend's "ψ course, ψd
// demand" still say which is which.
void draw_course_labels(const FrameContext& c, PointMm own) {
  const ChartStyle& st = c.style;
  const Decision& dec = c.now.decision;
  const double r = st.rose_radius_mm + st.rose_band_mm + 1.6 * st.time_mark_mm * 1.5;
  auto label = [&](const std::string& name, std::string s, double course_deg,
                   const std::string& token) {
    Text t = c.text(std::move(s));
    t.token = token;
    const PointMm at = offset(own, page_direction(course_deg), r);
    if (const std::optional<PlacedLabel> placed = c.labels.place_if_free(t, at, st.gap_mm))
      add_label(c, name, *placed, token);
  };
  const bool same = std::abs(wrap_180(dec.demanded_course_deg - dec.course_deg)) < 0.05;
  label("psi", same ? "ψ = ψd" : "ψ", dec.course_deg, st.own);
  if (!same) label("psi-d", "ψd", dec.demanded_course_deg, st.mariner);
}

}  // namespace

void draw_labels(const FrameContext& c) {
  // Keep labels off every symbol and line drawn in this panel so far (cone fills excepted); the
  // action-range ring once its own label sits on it.
  std::vector<PointMm> ring;  // the ring's outline, in pieces of two points
  for (const Item& item : c.out.items) {
    if (!item.role.starts_with(c.prefix) || item.layer < Layer::Hazards ||
        item.layer > Layer::Rings)
      continue;
    if (item.role == c.prefix + "action-range") {
      std::vector<PointMm> pts;
      if (const auto* arc = std::get_if<Arc>(&item.shape))
        pts = arc_points(arc->centre, arc->radius_mm, 0.0, 360.0, 2.0);
      if (const auto* path = std::get_if<Path>(&item.shape)) pts = path->points;
      for (std::size_t k = 0; k + 1 < pts.size(); ++k)
        ring.insert(ring.end(), {pts[k], pts[k + 1]});
      continue;
    }
    if (const auto* sym = std::get_if<Symbol>(&item.shape)) {
      const RectMm box = shape_bounds(*sym, c.metrics).inflated(0.3 * c.style.gap_mm);
      // A leader line may cross a track, so it may cross the track's dots too.
      if (sym->kind == SymbolKind::PastPosition)
        c.labels.block_mark(box);
      else
        c.labels.block(box);
      continue;
    }
    // Safety circles and cone edges (thin, and around or from a ship) may be crossed by a label
    // rather than have it moved away from its ship.
    const std::string base = item.role.substr(c.prefix.size());
    const bool soft = base.starts_with("safety-circle:") || base.starts_with("cone");
    if (const auto* path = std::get_if<Path>(&item.shape)) {
      if (path->fill && !path->stroke) continue;
      const double w = (path->stroke ? path->stroke->width_mm : 0.0) + 0.4 * c.style.gap_mm;
      for (std::size_t k = 0; k + 1 < path->points.size(); ++k)
        c.labels.block_segment(path->points[k], path->points[k + 1], w, soft);
    } else if (const auto* arc = std::get_if<Arc>(&item.shape)) {
      if (!arc->stroke) continue;
      const auto pts = arc_points(arc->centre, arc->radius_mm, arc->from_deg, arc->sweep_deg, 4.0);
      for (std::size_t k = 0; k + 1 < pts.size(); ++k)
        c.labels.block_segment(pts[k], pts[k + 1], arc->stroke->width_mm, soft);
    }
  }
  const ChartStyle& st = c.style;
  // The range ring's label: on the ring, backed so that the dashes stop at it.
  const std::optional<double>& range_m = c.now.decision.action_range_m;
  const double ring_mm = range_m ? *range_m * c.view.mm_per_m() : 0.0;
  if (range_m) {
    Text t = c.text(format_nm(*range_m));
    t.token = st.text_secondary;
    t.backing = FillStyle{st.sea, 1.0};
    const std::vector<PointMm> places = ring_label_places(c, ring_mm);
    if (auto placed = c.labels.place_on(t, places))
      c.add(Layer::Text, "label:action-range", *placed);
  }
  for (std::size_t k = 0; k + 1 < ring.size(); k += 2)
    c.labels.block_segment(ring[k], ring[k + 1], st.thin_mm, true);
  // Every ship on the chart is an anchor: a label is nearer its own ship than any other.
  const PointMm own = c.page(c.own_position());
  std::vector<bool> shown(c.now.targets.size());
  if (c.on_chart(own)) c.labels.add_anchor(own);
  for (std::size_t i = 0; i < c.now.targets.size(); ++i) {
    shown[i] = c.on_chart(c.page(c.now.targets[i].position_m));
    if (shown[i]) c.labels.add_anchor(c.page(c.now.targets[i].position_m));
  }
  auto label = [&](const std::string& name, std::string s, PointMm at, double clearance,
                   const std::string& token, bool bold) {
    Text t = c.text(std::move(s), 1.0, bold);
    t.token = token;
    add_label(c, name, c.labels.place_with_leader(t, at, clearance), token);
  };
  if (c.on_chart(own)) {
    // Outside the course rose, which is part of the own ship's display.
    const double rose_mm = st.rose_radius_mm + st.rose_band_mm / 2 + 1.6 * st.time_mark_mm;
    label("own", c.result.scenario.own_ship.name, own,
          std::max(st.own_ship_mm / 2, rose_mm) + st.gap_mm, st.own, true);
  }
  for (std::size_t i = 0; i < c.now.targets.size(); ++i) {
    if (!shown[i]) continue;  // no label for a ship off the chart
    const bool danger = c.threat(i);
    const bool hazard = c.result.scenario.targets[i].is_static;
    const double size = hazard ? st.hazard_mm : danger ? st.dangerous_target_mm : st.target_mm;
    label(c.target_name(i), c.target_name(i), c.page(c.now.targets[i].position_m),
          size / 2 + st.gap_mm, danger || hazard ? st.danger : st.target, danger);
  }
  if (c.on_chart(own)) draw_course_labels(c, own);
}

}  // namespace vochart::chart::detail
