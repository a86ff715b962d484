#pragma once
// Page-plane helpers for the builders: clipping to a rectangle (so that nothing leaves its panel),
// polyline thinning, arc sampling.

#include <vector>

#include "vochart/chart/display_list.hpp"

namespace vochart::chart::detail {

/// The parts of a polyline inside `rect` (Liang–Barsky per segment, joined where continuous).
std::vector<std::vector<PointMm>> clip_polyline(const std::vector<PointMm>& points,
                                                const RectMm& rect);
/// A polygon clipped to `rect` (Sutherland–Hodgman); empty when nothing is inside.
std::vector<PointMm> clip_polygon(const std::vector<PointMm>& polygon, const RectMm& rect);
/// Douglas–Peucker: drops points closer than `tolerance_mm` to the simplified line.
std::vector<PointMm> thin_polyline(const std::vector<PointMm>& points, double tolerance_mm);
/// Points on an arc, compass degrees, at most `step_deg` apart, both ends included.
std::vector<PointMm> arc_points(PointMm centre, double radius_mm, double from_deg, double sweep_deg,
                                double step_deg = 2.0);
double distance_mm(PointMm a, PointMm b);
/// The multiples of `step` in [lo, hi] (a grid's or an axis's ticks), counted by index so that
/// a huge offset cannot stall the loop; empty when more than `max_count` would be needed (such a
/// grid is a solid hatch) or the numbers are not finite.
std::vector<double> multiples_within(double lo, double hi, double step, int max_count);
/// A plot's axes: the left and bottom edges of `area`, one open polyline ("plot:axes").
void add_plot_axes(DisplayList& out, const RectMm& area, const StrokeStyle& axis);

}  // namespace vochart::chart::detail
