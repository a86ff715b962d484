#include "page_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace vochart::chart::detail {

double distance_mm(PointMm a, PointMm b) { return std::hypot(a.x_mm - b.x_mm, a.y_mm - b.y_mm); }

namespace {

// Liang–Barsky: the parameter range [t0, t1] of a→b inside rect, or false.
bool clip_segment(PointMm a, PointMm b, const RectMm& r, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const double dx = b.x_mm - a.x_mm, dy = b.y_mm - a.y_mm;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x_mm - r.x_mm, r.right_mm() - a.x_mm, a.y_mm - r.y_mm,
                       r.bottom_mm() - a.y_mm};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  return t0 <= t1;
}

PointMm lerp(PointMm a, PointMm b, double t) {
  return {a.x_mm + (b.x_mm - a.x_mm) * t, a.y_mm + (b.y_mm - a.y_mm) * t};
}

}  // namespace

std::vector<std::vector<PointMm>> clip_polyline(const std::vector<PointMm>& points,
                                                const RectMm& rect) {
  std::vector<std::vector<PointMm>> parts;
  bool open = false;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    double t0 = 0.0, t1 = 0.0;
    if (!clip_segment(points[i], points[i + 1], rect, t0, t1)) {
      open = false;
      continue;
    }
    if (!open || t0 > 0.0) {
      parts.push_back({lerp(points[i], points[i + 1], t0)});
    }
    parts.back().push_back(lerp(points[i], points[i + 1], t1));
    open = t1 >= 1.0;
  }
  std::erase_if(parts, [](const std::vector<PointMm>& p) { return p.size() < 2; });
  return parts;
}

std::vector<PointMm> clip_polygon(const std::vector<PointMm>& polygon, const RectMm& rect) {
  using Inside = std::function<bool(PointMm)>;
  using Cross = std::function<PointMm(PointMm, PointMm)>;
  auto clip_edge = [](const std::vector<PointMm>& in, const Inside& inside, const Cross& cross) {
    std::vector<PointMm> out;
    for (std::size_t i = 0; i < in.size(); ++i) {
      const PointMm cur = in[i], prev = in[(i + in.size() - 1) % in.size()];
      if (inside(cur)) {
        if (!inside(prev)) out.push_back(cross(prev, cur));
        out.push_back(cur);
      } else if (inside(prev)) {
        out.push_back(cross(prev, cur));
      }
    }
    return out;
  };
  auto at_x = [](double x) {
    return [x](PointMm a, PointMm b) { return lerp(a, b, (x - a.x_mm) / (b.x_mm - a.x_mm)); };
  };
  auto at_y = [](double y) {
    return [y](PointMm a, PointMm b) { return lerp(a, b, (y - a.y_mm) / (b.y_mm - a.y_mm)); };
  };
  std::vector<PointMm> p = polygon;
  const double x0 = rect.x_mm, x1 = rect.right_mm(), y0 = rect.y_mm, y1 = rect.bottom_mm();
  if (!p.empty())
    p = clip_edge(
        p, [x0](PointMm q) { return q.x_mm >= x0; }, at_x(x0));
  if (!p.empty())
    p = clip_edge(
        p, [x1](PointMm q) { return q.x_mm <= x1; }, at_x(x1));
  if (!p.empty())
    p = clip_edge(
        p, [y0](PointMm q) { return q.y_mm >= y0; }, at_y(y0));
  if (!p.empty())
    p = clip_edge(
        p, [y1](PointMm q) { return q.y_mm <= y1; }, at_y(y1));
  return p.size() >= 3 ? p : std::vector<PointMm>{};
}

std::vector<PointMm> thin_polyline(const std::vector<PointMm>& points, double tolerance_mm) {
  if (points.size() <= 2) return points;
  std::vector<bool> keep(points.size(), false);
  keep.front() = keep.back() = true;
  // Iterative Douglas–Peucker (tracks have thousands of points; no deep recursion).
  std::vector<std::pair<std::size_t, std::size_t>> stack{{0, points.size() - 1}};
  while (!stack.empty()) {
    const auto [first, last] = stack.back();
    stack.pop_back();
    const PointMm a = points[first], b = points[last];
    const double len = distance_mm(a, b);
    double worst = -1.0;
    std::size_t worst_at = first;
    for (std::size_t i = first + 1; i < last; ++i) {
      const PointMm p = points[i];
      const double d = len > 0.0 ? std::abs((b.x_mm - a.x_mm) * (a.y_mm - p.y_mm) -
                                            (a.x_mm - p.x_mm) * (b.y_mm - a.y_mm)) /
                                       len
                                 : distance_mm(a, p);
      if (d > worst) {
        worst = d;
        worst_at = i;
      }
    }
    if (worst > tolerance_mm) {
      keep[worst_at] = true;
      stack.push_back({first, worst_at});
      stack.push_back({worst_at, last});
    }
  }
  std::vector<PointMm> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (keep[i]) out.push_back(points[i]);
  }
  return out;
}

std::vector<PointMm> arc_points(PointMm centre, double radius_mm, double from_deg, double sweep_deg,
                                double step_deg) {
  // Bounded, and 1 for a NaN sweep (a float-to-int cast of NaN is undefined).
  const double steps = std::ceil(std::abs(sweep_deg) / step_deg);
  const int n = steps >= 1.0 ? static_cast<int>(std::min(steps, 3600.0)) : 1;
  std::vector<PointMm> out;
  out.reserve(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) {
    out.push_back(offset(centre, page_direction(from_deg + sweep_deg * k / n), radius_mm));
  }
  return out;
}

std::vector<double> multiples_within(double lo, double hi, double step, int max_count) {
  const double first = std::ceil(lo / step), last = std::floor(hi / step);
  const double count = last - first + 1.0;
  if (!std::isfinite(first) || !std::isfinite(last) || !(step > 0.0) || !(count >= 1.0) ||
      count > max_count) {
    return {};
  }
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < static_cast<int>(count); ++k) out.push_back((first + k) * step);
  return out;
}

void add_plot_axes(DisplayList& out, const RectMm& area, const StrokeStyle& axis) {
  out.add(Layer::Furniture, "plot:axes",
          Path{{{area.x_mm, area.y_mm},
                {area.x_mm, area.bottom_mm()},
                {area.right_mm(), area.bottom_mm()}},
               false,
               axis,
               std::nullopt});
}

}  // namespace vochart::chart::detail
