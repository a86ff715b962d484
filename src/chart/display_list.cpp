#include "vochart/chart/display_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vochart/core/angles.hpp"

namespace vochart::chart {

bool RectMm::contains(PointMm p, double tolerance_mm) const {
  return p.x_mm >= x_mm - tolerance_mm && p.x_mm <= right_mm() + tolerance_mm &&
         p.y_mm >= y_mm - tolerance_mm && p.y_mm <= bottom_mm() + tolerance_mm;
}

bool RectMm::contains(const RectMm& r, double tolerance_mm) const {
  return contains(PointMm{r.x_mm, r.y_mm}, tolerance_mm) &&
         contains(PointMm{r.right_mm(), r.bottom_mm()}, tolerance_mm);
}

bool RectMm::intersects(const RectMm& r) const {
  return x_mm < r.right_mm() && r.x_mm < right_mm() && y_mm < r.bottom_mm() && r.y_mm < bottom_mm();
}

RectMm RectMm::inflated(double d_mm) const {
  return {x_mm - d_mm, y_mm - d_mm, width_mm + 2 * d_mm, height_mm + 2 * d_mm};
}

RectMm points_bounds(const std::vector<PointMm>& points, double pad_mm) {
  if (points.empty()) return {};
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const PointMm& p : points) {
    x0 = std::min(x0, p.x_mm);
    y0 = std::min(y0, p.y_mm);
    x1 = std::max(x1, p.x_mm);
    y1 = std::max(y1, p.y_mm);
  }
  return RectMm{x0, y0, x1 - x0, y1 - y0}.inflated(pad_mm);
}

RectMm RectMm::united(const RectMm& r) const {
  const bool this_empty = width_mm == 0.0 && height_mm == 0.0 && x_mm == 0.0 && y_mm == 0.0;
  if (this_empty) return r;
  const double x0 = std::min(x_mm, r.x_mm);
  const double y0 = std::min(y_mm, r.y_mm);
  return {x0, y0, std::max(right_mm(), r.right_mm()) - x0,
          std::max(bottom_mm(), r.bottom_mm()) - y0};
}

void DisplayList::add(Layer layer, std::string role, Shape shape) {
  items.push_back(Item{layer, std::move(role), std::move(shape)});
}

void DisplayList::sort_by_layer() {
  std::stable_sort(items.begin(), items.end(),
                   [](const Item& a, const Item& b) { return a.layer < b.layer; });
}

const Item* DisplayList::find(const std::string& role) const {
  for (const Item& item : items) {
    if (item.role == role) return &item;
  }
  return nullptr;
}

std::vector<const Item*> DisplayList::find_all(const std::string& prefix) const {
  std::vector<const Item*> out;
  for (const Item& item : items) {
    if (item.role.starts_with(prefix)) out.push_back(&item);
  }
  return out;
}

PointMm page_direction(double course_deg) {
  const double c = deg_to_rad(course_deg);
  return {std::sin(c), -std::cos(c)};
}

PointMm offset(PointMm p, PointMm direction, double distance_mm) {
  return {p.x_mm + direction.x_mm * distance_mm, p.y_mm + direction.y_mm * distance_mm};
}

std::vector<Shape> expand_symbol(const Symbol& s) {
  std::vector<Shape> out;
  switch (s.kind) {
    case SymbolKind::OwnShip: {
      out.push_back(Arc{s.centre, s.size_mm / 2, 0.0, 360.0, false, s.stroke, s.fill});
      out.push_back(Arc{s.centre, s.size_mm / 4, 0.0, 360.0, false, s.stroke, std::nullopt});
      break;
    }
    case SymbolKind::Target: {
      // Height along the heading, base 2/3 of it (4 × 6 mm; 5 × 7.5 mm when dangerous),
      // reported position at the centre of the height.
      const PointMm ahead = page_direction(s.heading_deg);
      const PointMm beam = page_direction(s.heading_deg + 90.0);
      const PointMm apex = offset(s.centre, ahead, s.size_mm / 2);
      const PointMm back = offset(s.centre, ahead, -s.size_mm / 2);
      Path tri;
      tri.points = {apex, offset(back, beam, s.size_mm / 3), offset(back, beam, -s.size_mm / 3)};
      tri.closed = true;
      tri.stroke = s.stroke;
      tri.fill = s.fill;
      out.push_back(std::move(tri));
      break;
    }
    case SymbolKind::PastPosition:
      out.push_back(Arc{s.centre, s.size_mm / 2, 0.0, 360.0, false, std::nullopt,
                        s.fill.value_or(FillStyle{s.stroke.token, 1.0})});
      break;
    case SymbolKind::Hazard:
      out.push_back(Arc{s.centre, s.size_mm / 2, 0.0, 360.0, false, s.stroke, s.fill});
      break;
  }
  return out;
}

std::vector<std::string> tokens_of(const Item& item) {
  std::vector<std::string> out;
  auto add_stroke = [&](const std::optional<StrokeStyle>& st) {
    if (st) out.push_back(st->token);
  };
  auto add_fill = [&](const std::optional<FillStyle>& f) {
    if (f) out.push_back(f->token);
  };
  std::visit(
      [&](const auto& shape) {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, Text>) {
          out.push_back(shape.token);
          add_fill(shape.backing);
        } else if constexpr (std::is_same_v<T, Symbol>) {
          out.push_back(shape.stroke.token);
          add_fill(shape.fill);
        } else {
          add_stroke(shape.stroke);
          add_fill(shape.fill);
        }
      },
      item.shape);
  return out;
}

}  // namespace vochart::chart
