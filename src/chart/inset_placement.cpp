// Where a panel's velocity inset covers nothing: the place along the chart's border whose box
// meets no ship, safety circle, course rose or chart furniture, and of those the one that covers
// the least of the cones, tracks and vectors.
#include <algorithm>
#include <cmath>
#include <limits>

#include "frame_parts.hpp"
#include "page_geometry.hpp"

namespace vochart::chart::detail {

namespace {

bool disc_meets(PointMm centre, double radius_mm, const RectMm& box) {
  const double dx = centre.x_mm - std::clamp(centre.x_mm, box.x_mm, box.right_mm());
  const double dy = centre.y_mm - std::clamp(centre.y_mm, box.y_mm, box.bottom_mm());
  return std::hypot(dx, dy) < radius_mm;
}

double polygon_area_mm2(const std::vector<PointMm>& p) {
  double twice = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const PointMm& a = p[k];
    const PointMm& b = p[(k + 1) % p.size()];
    twice += a.x_mm * b.y_mm - b.x_mm * a.y_mm;
  }
  return std::abs(twice) / 2;
}

double length_inside_mm(const std::vector<PointMm>& points, const RectMm& box) {
  double total = 0.0;
  for (const auto& piece : clip_polyline(points, box)) {
    for (std::size_t k = 0; k + 1 < piece.size(); ++k) total += distance_mm(piece[k], piece[k + 1]);
  }
  return total;
}

// Whether the inset at `box` would hide something a reader needs: a ship, a circle, the rose or
// the furniture.
bool hides_something(const FrameContext& c, const RectMm& box) {
  const ChartStyle& st = c.style;
  const double pad = st.gap_mm;
  for (const RectMm& b : c.labels.boxes()) {
    if (b.intersects(box)) return true;  // north arrow, scale bar, panel label
  }
  const PointMm own = c.page(c.own_position());
  const double rose_mm =
      st.rose_radius_mm + st.rose_band_mm + 2.4 * st.time_mark_mm + 1.5 * st.text_mm;
  if (disc_meets(own, std::max(rose_mm, st.own_ship_mm), box)) return true;
  for (std::size_t i = 0; i < c.now.targets.size(); ++i) {
    const PointMm at = c.page(c.now.targets[i].position_m);
    const double r_mm = c.result.scenario.targets[i].radius_m * c.view.mm_per_m();
    // The circle, the symbol and room for its label.
    if (disc_meets(at, std::max(r_mm, st.dangerous_target_mm) + pad, box)) return true;
  }
  for (const Item& item : c.out.items) {
    if (!item.role.starts_with(c.prefix)) continue;
    if (const auto* s = std::get_if<Symbol>(&item.shape); s && s->kind != SymbolKind::PastPosition)
      if (shape_bounds(*s, c.metrics).inflated(pad).intersects(box)) return true;
  }
  return false;
}

// How much of the cones, tracks and vectors the box would cover (mm² and mm).
double covered(const FrameContext& c, const RectMm& box) {
  double cost = 0.0;
  for (const Item& item : c.out.items) {
    if (!item.role.starts_with(c.prefix) || item.layer < Layer::Hazards ||
        item.layer > Layer::Rings)
      continue;
    const auto* path = std::get_if<Path>(&item.shape);
    if (!path) continue;
    if (path->fill && path->closed) {
      const auto inside = clip_polygon(path->points, box);
      if (!inside.empty()) cost += polygon_area_mm2(inside);
    }
    if (path->stroke) {
      std::vector<PointMm> pts = path->points;
      if (path->closed && !pts.empty()) pts.push_back(pts.front());
      // A ship's vector or heading line counts five times a track.
      const bool vector = item.layer == Layer::Targets || item.layer == Layer::OwnShip;
      cost += (vector ? 5.0 : 1.0) * length_inside_mm(pts, box);
    }
  }
  return cost;
}

}  // namespace

std::optional<RectMm> free_inset_box(const FrameContext& c, double side_mm) {
  const RectMm inner = c.view.area().inflated(-c.style.gap_mm);
  if (inner.width_mm < side_mm || inner.height_mm < side_mm) return std::nullopt;
  // Places along the border, nine per side; corners win ties, the bottom-right one first.
  constexpr int kSteps = 8;
  const double x_room = inner.width_mm - side_mm, y_room = inner.height_mm - side_mm;
  std::vector<PointMm> corners;  // top-left corners of the candidate boxes
  for (int k = kSteps; k >= 0; --k) {
    const double fx = x_room * k / kSteps, fy = y_room * k / kSteps;
    corners.push_back({inner.x_mm + fx, inner.y_mm + y_room});  // along the bottom
    corners.push_back({inner.x_mm + x_room, inner.y_mm + fy});  // along the right
    corners.push_back({inner.x_mm + fx, inner.y_mm});           // along the top
    corners.push_back({inner.x_mm, inner.y_mm + fy});           // along the left
  }
  std::optional<RectMm> best;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const PointMm& p : corners) {
    const RectMm box{p.x_mm, p.y_mm, side_mm, side_mm};
    if (hides_something(c, box)) continue;
    // Off a corner by a whole side costs as much as 1 mm of track under the box.
    const double off_corner =
        std::min(std::abs(p.x_mm - inner.x_mm), std::abs(x_room - (p.x_mm - inner.x_mm))) +
        std::min(std::abs(p.y_mm - inner.y_mm), std::abs(y_room - (p.y_mm - inner.y_mm)));
    const double cost = covered(c, box) + off_corner / side_mm;
    if (cost < best_cost - 1e-9) {
      best_cost = cost;
      best = box;
    }
  }
  return best;
}

}  // namespace vochart::chart::detail
