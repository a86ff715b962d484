#include "vochart/geometry/course_set.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "vochart/core/angles.hpp"
#include "vochart/core/check.hpp"

namespace vochart {

namespace {

struct Interval {
  double lo;
  double hi;
};

// Unrolls arcs onto [0, 360] as linear intervals; an arc crossing 360 becomes two.
std::vector<Interval> unroll(const std::vector<CourseArc>& arcs) {
  std::vector<Interval> out;
  for (const CourseArc& a : arcs) {
    if (a.width_deg >= 360.0) return {{0.0, 360.0}};
    const double from = wrap_360(a.from_deg);
    const double end = from + a.width_deg;
    if (end <= 360.0) {
      out.push_back({from, end});
    } else {
      out.push_back({from, 360.0});
      out.push_back({0.0, end - 360.0});
    }
  }
  return out;
}

}  // namespace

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

CourseSet CourseSet::from_arcs(const std::vector<CourseArc>& arcs) {
  for (const CourseArc& a : arcs) {
    VOCHART_CHECK(std::isfinite(a.from_deg) && a.width_deg >= 0.0,
                  "arc from " + std::to_string(a.from_deg) + " width " + std::to_string(a.width_deg));
  }
  return normalised(arcs);
}

CourseSet CourseSet::normalised(std::vector<CourseArc> arcs) {
  std::vector<Interval> iv = unroll(arcs);
  if (iv.empty()) return CourseSet();
  std::sort(iv.begin(), iv.end(), [](const Interval& a, const Interval& b) {
    return a.lo < b.lo || (a.lo == b.lo && a.hi > b.hi);
  });
  std::vector<Interval> merged{iv.front()};
  for (std::size_t i = 1; i < iv.size(); ++i) {
    if (iv[i].lo <= merged.back().hi) {
      merged.back().hi = std::max(merged.back().hi, iv[i].hi);
    } else {
      merged.push_back(iv[i]);
    }
  }
  if (merged.size() == 1 && merged[0].lo <= 0.0 && merged[0].hi >= 360.0) return full();
  // An interval ending at 360 and one starting at 0 are one arc across north.
  bool join = merged.size() > 1 && merged.front().lo <= 0.0 && merged.back().hi >= 360.0;
  std::vector<CourseArc> out;
  for (std::size_t i = join ? 1 : 0; i < merged.size(); ++i) {
    const bool last = i + 1 == merged.size();
    double width = merged[i].hi - merged[i].lo;
    if (join && last) width += merged.front().hi;
    out.push_back({merged[i].lo >= 360.0 ? 0.0 : merged[i].lo, width});
  }
  std::sort(out.begin(), out.end(),
            [](const CourseArc& a, const CourseArc& b) { return a.from_deg < b.from_deg; });
  return CourseSet(std::move(out));
}

bool CourseSet::is_full() const { return arcs_.size() == 1 && arcs_[0].width_deg >= 360.0; }

bool CourseSet::contains(double course_deg) const {
  return std::any_of(arcs_.begin(), arcs_.end(),
                     [&](const CourseArc& a) { return a.contains(course_deg); });
}

double CourseSet::measure_deg() const {
  double sum = 0.0;
  for (const CourseArc& a : arcs_) sum += a.width_deg;
  return std::min(sum, 360.0);
}

CourseSet CourseSet::united(const CourseSet& other) const {
  std::vector<CourseArc> all = arcs_;
  all.insert(all.end(), other.arcs_.begin(), other.arcs_.end());
  return normalised(std::move(all));
}

CourseSet CourseSet::complement() const {
  if (arcs_.empty()) return full();
  if (is_full()) return CourseSet();
  std::vector<CourseArc> gaps;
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
  std::vector<CourseArc> wide;
  for (const CourseArc& a : arcs_) {
    wide.push_back({wrap_360(a.from_deg - margin_deg), std::min(360.0, a.width_deg + 2 * margin_deg)});
  }
  return normalised(std::move(wide));
}

std::optional<double> nearest_admissible(const CourseSet& forbidden, double reference_deg,
                                         double margin_deg) {
  const CourseSet blocked = forbidden.expanded(margin_deg);
  if (blocked.is_full()) return std::nullopt;
  const double ref = wrap_360(reference_deg);
  for (const CourseArc& a : blocked.arcs()) {
    if (!a.contains(ref)) continue;
    const double to_port = wrap_360(ref - a.from_deg);           // back to the arc's start
    const double to_starboard = a.width_deg - to_port;            // on to the arc's end
    return to_starboard <= to_port ? a.to_deg() : a.from_deg;
  }
  return ref;
}

}  // namespace vochart
