#include "vochart/geometry/course_set.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "vochart/core/angles.hpp"
#include "vochart/core/check.hpp"

namespace vochart {

double CourseArc::to_deg() const { return wrap_360(from_deg + width_deg); }

bool CourseArc::contains(double course_deg) const {
  if (width_deg >= 360.0) return true;
  return wrap_360(course_deg - from_deg) <= width_deg;
}

CourseSet CourseSet::full() { return CourseSet({{0.0, 360.0}}); }

CourseSet CourseSet::arc(double from_deg, double to_deg) {
  const double from = wrap_360(from_deg);
  return normalised({{from, wrap_360(to_deg - from)}});
}

CourseSet CourseSet::from_arcs(std::span<const CourseArc> arcs) {
  for (const CourseArc& a : arcs) {
    VOCHART_CHECK(
        std::isfinite(a.from_deg) && a.width_deg >= 0.0,
        "arc from " + std::to_string(a.from_deg) + " width " + std::to_string(a.width_deg));
  }
  return normalised(ArcList(arcs));
}

CourseSet CourseSet::normalised(ArcList arcs) {
  // In place, no allocation beyond ArcList's: wrap the starts, sort, merge along the circle, then
  // let the last arc, which may run past 360, swallow the first ones it reaches.
  for (CourseArc& a : arcs) {
    if (a.width_deg >= 360.0) return full();
    a.from_deg = wrap_360(a.from_deg);
  }
  if (arcs.size() <= 1) return CourseSet(std::move(arcs));
  std::sort(arcs.begin(), arcs.end(),
            [](const CourseArc& a, const CourseArc& b) { return a.from_deg < b.from_deg; });
  std::size_t n = 0;  // arcs[0, n] merged so far
  for (std::size_t i = 1; i < arcs.size(); ++i) {
    const double end = arcs[n].from_deg + arcs[n].width_deg;
    if (arcs[i].from_deg <= end) {
      arcs[n].width_deg = std::max(end, arcs[i].from_deg + arcs[i].width_deg) - arcs[n].from_deg;
    } else {
      arcs[++n] = arcs[i];
    }
  }
  arcs.truncate(n + 1);
  std::size_t first = 0;
  CourseArc& last = arcs.back();
  while (first + 1 < arcs.size() &&
         arcs[first].from_deg + 360.0 <= last.from_deg + last.width_deg) {
    const double end = std::max(last.from_deg + last.width_deg,
                                arcs[first].from_deg + arcs[first].width_deg + 360.0);
    last.width_deg = end - last.from_deg;
    ++first;
  }
  if (last.width_deg >= 360.0) return full();
  arcs.drop_front(first);
  return CourseSet(std::move(arcs));
}

bool CourseSet::is_full() const { return arcs_.size() == 1 && arcs_[0].width_deg >= 360.0; }

bool CourseSet::contains(double course_deg) const {
  return std::any_of(arcs_.begin(), arcs_.end(),
                     [&](const CourseArc& a) { return a.contains(course_deg); });
}

bool CourseSet::contains_within(double course_deg, double margin_deg) const {
  return std::any_of(arcs_.begin(), arcs_.end(), [&](const CourseArc& a) {
    return a.width_deg + 2 * margin_deg >= 360.0 ||
           wrap_360(course_deg - a.from_deg + margin_deg) <= a.width_deg + 2 * margin_deg;
  });
}

double CourseSet::measure_deg() const {
  double sum = 0.0;
  for (const CourseArc& a : arcs_) sum += a.width_deg;
  return std::min(sum, 360.0);
}

CourseSet CourseSet::united(const CourseSet& other) const {
  ArcList all = arcs_;
  all.append(other.arcs_);
  return normalised(std::move(all));
}

CourseSet CourseSet::complement() const {
  if (arcs_.empty()) return full();
  if (is_full()) return CourseSet();
  ArcList gaps;
  for (std::size_t i = 0; i < arcs_.size(); ++i) {
    const CourseArc& a = arcs_[i];
    const CourseArc& next = arcs_[(i + 1) % arcs_.size()];
    const double gap_from = a.to_deg();
    double gap = wrap_360(next.from_deg - gap_from);
    if (arcs_.size() == 1) gap = 360.0 - a.width_deg;
    gaps.push_back({gap_from, gap});
  }
  return normalised(std::move(gaps));
}

CourseSet CourseSet::expanded(double margin_deg) const {
  VOCHART_CHECK(margin_deg >= 0.0, "margin " + std::to_string(margin_deg));
  if (margin_deg == 0.0 || is_full()) return *this;
  ArcList wide;
  for (const CourseArc& a : arcs_) {
    wide.push_back(
        {wrap_360(a.from_deg - margin_deg), std::min(360.0, a.width_deg + 2 * margin_deg)});
  }
  return normalised(std::move(wide));
}

std::optional<double> nearest_admissible(const CourseSet& forbidden, double reference_deg,
                                         double margin_deg) {
  return nearest_outside(forbidden.expanded(margin_deg), reference_deg);
}

std::optional<double> nearest_outside(const CourseSet& blocked, double reference_deg) {
  if (blocked.is_full()) return std::nullopt;
  const double ref = wrap_360(reference_deg);
  for (const CourseArc& a : blocked.arcs()) {
    if (!a.contains(ref)) continue;
    const double to_port = wrap_360(ref - a.from_deg);  // back to the arc's start
    const double to_starboard = a.width_deg - to_port;  // on to the arc's end
    return to_starboard <= to_port ? a.to_deg() : a.from_deg;
  }
  return ref;
}

}  // namespace vochart
