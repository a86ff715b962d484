#include "label_placer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "page_geometry.hpp"

namespace vochart::chart::detail {

double distance_to_box_mm(PointMm p, const RectMm& box) {
  return distance_mm(p, nearest_on_box(p, box));
}

PointMm nearest_on_box(PointMm p, const RectMm& box) {
  return {std::clamp(p.x_mm, box.x_mm, box.right_mm()),
          std::clamp(p.y_mm, box.y_mm, box.bottom_mm())};
}

void LabelPlacer::block_segment(PointMm a, PointMm b, double width_mm, bool soft) {
  const double len = distance_mm(a, b);
  if (!std::isfinite(len)) return;  // a NaN or infinite segment blocks nothing (and casts UB)
  // A box every 2 mm, at most 2000 (4 m of page: past any chart).
  const int n = std::max(1, static_cast<int>(std::min(std::ceil(len / 2.0), 2000.0)));
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    const PointMm p{a.x_mm + (b.x_mm - a.x_mm) * t, a.y_mm + (b.y_mm - a.y_mm) * t};
    (soft ? soft_ : boxes_)
        .push_back({p.x_mm - width_mm / 2, p.y_mm - width_mm / 2, width_mm, width_mm});
  }
}

double LabelPlacer::soft_overlap_mm2(const RectMm& box) const {
  double total = 0.0;
  for (const RectMm& b : soft_) {
    const double w = std::min(box.right_mm(), b.right_mm()) - std::max(box.x_mm, b.x_mm);
    const double h = std::min(box.bottom_mm(), b.bottom_mm()) - std::max(box.y_mm, b.y_mm);
    if (w > 0.0 && h > 0.0) total += w * h;
  }
  return total;
}

double LabelPlacer::overlap_mm2(const RectMm& box) const {
  double total = 0.0;
  for (const RectMm& b : boxes_) {
    const double w = std::min(box.right_mm(), b.right_mm()) - std::max(box.x_mm, b.x_mm);
    const double h = std::min(box.bottom_mm(), b.bottom_mm()) - std::max(box.y_mm, b.y_mm);
    if (w > 0.0 && h > 0.0) total += w * h;
  }
  if (!area_.contains(box)) total += 1e6;  // outside the area is worse than any overlap
  return total;
}

bool LabelPlacer::nearer_another(const RectMm& box, PointMm at) const {
  const double own = distance_to_box_mm(at, box);
  for (const PointMm& q : anchors_) {
    if (distance_mm(q, at) < 1e-6) continue;  // the anchor named
    if (distance_to_box_mm(q, box) < own) return true;
  }
  return false;
}

bool LabelPlacer::crosses_solid(PointMm a, PointMm b, PointMm named) const {
  for (const RectMm& box : solid_) {
    if (box.contains(named)) continue;  // the symbol of what is named: the leader starts on it
    if (!clip_polyline({a, b}, box).empty()) return true;
  }
  return !area_.contains(a) || !area_.contains(b);
}

PlacedLabel LabelPlacer::place_with_leader(const Text& text, PointMm at, double gap_mm) {
  return keep(place_near(text, at, gap_mm, true));
}

std::optional<PlacedLabel> LabelPlacer::place_if_free(const Text& text, PointMm at, double gap_mm) {
  PlacedLabel placed = place_near(text, at, gap_mm, true);
  if (!placed.free) return std::nullopt;
  return keep(placed);
}

const PlacedLabel& LabelPlacer::keep(const PlacedLabel& placed) {
  keep(text_box(placed.text, metrics_));
  if (placed.leader) block_segment(placed.leader->first, placed.leader->second, 0.4);
  return placed;
}

PlacedLabel LabelPlacer::place_near(const Text& text, PointMm at, double gap_mm, bool leaders) {
  struct Candidate {
    Anchor align;
    double dx, dy;
  };
  // Right first (the usual ECDIS label side), then above, below, left and the diagonals.
  static constexpr std::array<Candidate, 8> kAround{{{Anchor::Left, 1, 0},
                                                     {Anchor::BottomLeft, 0.7, -0.7},
                                                     {Anchor::TopLeft, 0.7, 0.7},
                                                     {Anchor::Bottom, 0, -1},
                                                     {Anchor::Top, 0, 1},
                                                     {Anchor::Right, -1, 0},
                                                     {Anchor::BottomRight, -0.7, -0.7},
                                                     {Anchor::TopRight, -0.7, 0.7}}};
  PlacedLabel best{text, std::nullopt};
  double best_cost = std::numeric_limits<double>::infinity();
  auto try_at = [&](const Candidate& c, double r, bool leader) {
    Text t = text;
    t.align = c.align;
    const double len = std::hypot(c.dx, c.dy);
    t.anchor = {at.x_mm + c.dx / len * r, at.y_mm + c.dy / len * r};
    const RectMm box = text_box(t, metrics_);
    double cost = overlap_mm2(box);
    std::optional<std::pair<PointMm, PointMm>> line;
    if (leader) {
      // From the edge of what is named to the nearest point of the label.
      const PointMm end = nearest_on_box(at, box);
      const double d = distance_mm(at, end);
      if (d <= gap_mm) return false;
      const PointMm start{at.x_mm + (end.x_mm - at.x_mm) / d * gap_mm,
                          at.y_mm + (end.y_mm - at.y_mm) / d * gap_mm};
      line = std::make_pair(start, end);
      if (crosses_solid(
              start, offset(end, {(at.x_mm - end.x_mm) / d, (at.y_mm - end.y_mm) / d}, 0.05), at))
        cost += 1e3;
    } else if (nearer_another(box, at)) {
      cost += 1e3;  // it would read as the label of something else
    }
    const bool free = cost == 0.0;
    if (!free) cost += 1e4;  // any free place beats every covered one
    // Ties: fewer soft lines crossed, then (with a leader) nearer.
    cost += 1e-4 * std::min(soft_overlap_mm2(box), 1e3) + (leader ? 1e-3 * r : 0.0);
    if (cost < best_cost) {
      best_cost = cost;
      best = {t, line};
    }
    return free;
  };
  // Near places first, each ring half the font size out; then with a leader, farther each time.
  bool done = false;
  const std::vector<double> near =
      leaders ? std::vector<double>{0.0, 0.5} : std::vector<double>{0.0, 0.5, 1.2, 2.2, 3.5};
  for (double extra : near) {
    for (const Candidate& c : kAround)
      done = try_at(c, gap_mm + extra * text.size_mm, false) || done;
    if (done) break;  // the free place of this ring that crosses the fewest soft lines
  }
  if (!done && leaders) {
    std::array<Candidate, 24> around{};
    for (std::size_t k = 0; k < around.size(); ++k) {
      const double a = static_cast<double>(k) * 2.0 * std::numbers::pi / 24.0;
      const double dx = std::cos(a), dy = -std::sin(a);
      // The anchor of the text on the side that faces what it names.
      const Anchor align = dx > 0.38    ? (dy < -0.38  ? Anchor::BottomLeft
                                           : dy > 0.38 ? Anchor::TopLeft
                                                       : Anchor::Left)
                           : dx < -0.38 ? (dy < -0.38  ? Anchor::BottomRight
                                           : dy > 0.38 ? Anchor::TopRight
                                                       : Anchor::Right)
                                        : (dy < 0 ? Anchor::Bottom : Anchor::Top);
      around[k] = {align, dx, dy};
    }
    for (double extra : {1.3, 1.7, 2.2, 2.7, 3.3, 4.0, 4.8, 5.8, 6.8, 8.0, 9.0, 10.5, 12.0}) {
      bool found = false;
      for (const Candidate& c : around)
        found = try_at(c, gap_mm + extra * text.size_mm, true) || found;
      if (found) break;  // free at this ring: the best of them
    }
  }
  best.free = best_cost < 1e4;
  return best;
}

std::optional<Text> LabelPlacer::place_on(const Text& text, std::span<const PointMm> candidates) {
  for (const PointMm& p : candidates) {
    Text t = text;
    t.anchor = p;
    t.align = Anchor::Centre;
    // A little room around it, so that it does not take the place a ship's label wants.
    if (overlap_mm2(text_box(t, metrics_).inflated(0.3 * text.size_mm)) == 0.0) {
      keep(text_box(t, metrics_));
      return t;
    }
  }
  return std::nullopt;
}

const Text& LabelPlacer::fixed(const Text& text) {
  keep(text_box(text, metrics_));
  return text;
}

}  // namespace vochart::chart::detail
