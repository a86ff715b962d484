#pragma once
// World (metres, X north, Y east) to page (millimetres, x right, y down), north up.

#include <Eigen/Core>

#include "vochart/chart/display_list.hpp"

namespace vochart::chart {

/// An axis-aligned box of the world plane.
struct WorldBounds {
  double north_min_m = 0.0;
  double north_max_m = 0.0;
  double east_min_m = 0.0;
  double east_max_m = 0.0;
  bool empty = true;

  /// Grows the box to hold a circle of `radius_m` around `ne_m` (a point for radius 0).
  void include(const Eigen::Vector2d& ne_m, double radius_m = 0.0);
};

class Viewport {
 public:
  /// `area` on the page shows the world around (centre_north_m, centre_east_m) at `mm_per_m`.
  Viewport(RectMm area, double centre_north_m, double centre_east_m, double mm_per_m);

  /// The largest scale at which `bounds` fits `area` with `margin_mm` on every side, centred.
  static Viewport fit(const WorldBounds& bounds, RectMm area, double margin_mm);
  /// A view `width_m` wide centred on a point (a scenario's `view` block).
  static Viewport centred(RectMm area, double centre_north_m, double centre_east_m, double width_m);

  PointMm to_page(const Eigen::Vector2d& ne_m) const;
  Eigen::Vector2d to_world(PointMm p) const;
  double mm_per_m() const { return mm_per_m_; }
  const RectMm& area() const { return area_; }
  /// The part of the world the area shows.
  WorldBounds visible() const;

 private:
  RectMm area_;
  double centre_north_m_;
  double centre_east_m_;
  double mm_per_m_;
};

}  // namespace vochart::chart
