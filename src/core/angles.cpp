#include "vochart/core/angles.hpp"

#include <cmath>

namespace vochart {

double wrap_360(double deg) {
  // Most calls are a turn or two away from the range; fmod is for the rest.
  if (deg >= 0.0 && deg < 360.0) return deg;
  if (deg >= -360.0 && deg < 0.0) {
    const double w = deg + 360.0;
    return w >= 360.0 ? 0.0 : w;
  }
  if (deg >= 360.0 && deg < 720.0) return deg - 360.0;
  double w = std::fmod(deg, 360.0);
  if (w < 0.0) w += 360.0;
  // fmod of a tiny negative number plus 360 rounds to 360 itself.
  return w >= 360.0 ? 0.0 : w;
}

double wrap_180(double deg) {
  double w = wrap_360(deg);
  return w > 180.0 ? w - 360.0 : w;
}

Eigen::Vector2d course_vector(double course_deg) {
  const double rad = deg_to_rad(course_deg);
  return {std::cos(rad), std::sin(rad)};
}

Eigen::Vector2d velocity_vector(double speed_mps, double course_deg) {
  return speed_mps * course_vector(course_deg);
}

double bearing_deg(const Eigen::Vector2d& v) {
  if (v.x() == 0.0 && v.y() == 0.0) return 0.0;
  return wrap_360(rad_to_deg(std::atan2(v.y(), v.x())));
}

}  // namespace vochart
