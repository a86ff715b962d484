#include "vochart/model/ship_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "vochart/core/angles.hpp"

namespace vochart {

namespace {

const std::array<ShipModel, 2>& presets() {
  static const std::array<ShipModel, 2> all{{
      {"tian2015",
       "Tian et al. (ICTIS 2015): K = 26 1/s, T = 0.3 s, steering gear tau = 2.5 s, "
       "rudder +/-35 deg, PID 2.1/0.01/0.9",
       ShipDynamics{26.0, 0.3, 2.5, 35.0, std::numeric_limits<double>::infinity()},
       AutopilotGains{2.1, 0.01, 0.9}},
      {"merchant",
       "a slow-turning merchant ship: K = 0.05 1/s, T = 20 s, steering gear tau = 2.5 s, "
       "rudder +/-35 deg at 2.3 deg/s, PID 2.0/0.001/40 (our tuning)",
       ShipDynamics{0.05, 20.0, 2.5, 35.0, 2.3},
       AutopilotGains{2.0, 0.001, 40.0}},
  }};
  return all;
}

struct Rates {
  double x, y, course, yaw_rate, rudder;
};

Rates rates(const OwnShipState& s, const ShipDynamics& d, double speed, double demanded_rudder) {
  const double course_rad = deg_to_rad(s.course_deg);
  const double rudder_rate = std::clamp((demanded_rudder - s.rudder_deg) / d.steering_time_constant_s,
                                        -d.rudder_rate_limit_dps, d.rudder_rate_limit_dps);
  return {speed * std::cos(course_rad), speed * std::sin(course_rad), s.yaw_rate_dps,
          (d.nomoto_gain_per_s * s.rudder_deg - s.yaw_rate_dps) / d.nomoto_time_constant_s,
          rudder_rate};
}

OwnShipState advanced(const OwnShipState& s, const Rates& r, double h) {
  return {s.x_m + h * r.x, s.y_m + h * r.y, s.course_deg + h * r.course,
          s.yaw_rate_dps + h * r.yaw_rate, s.rudder_deg + h * r.rudder};
}

}  // namespace

std::optional<ShipModel> find_ship_model(std::string_view preset) {
  for (const ShipModel& m : presets()) {
    if (m.preset == preset) return m;
  }
  return std::nullopt;
}

std::vector<std::string> ship_model_names() {
  std::vector<std::string> names;
  for (const ShipModel& m : presets()) names.push_back(m.preset);
  return names;
}

OwnShipState integrate_rk4(const OwnShipState& state, const ShipDynamics& dynamics,
                           double speed_mps, double demanded_rudder_deg, double step_s) {
  const double h = step_s;
  const Rates k1 = rates(state, dynamics, speed_mps, demanded_rudder_deg);
  const Rates k2 = rates(advanced(state, k1, h / 2), dynamics, speed_mps, demanded_rudder_deg);
  const Rates k3 = rates(advanced(state, k2, h / 2), dynamics, speed_mps, demanded_rudder_deg);
  const Rates k4 = rates(advanced(state, k3, h), dynamics, speed_mps, demanded_rudder_deg);
  const Rates sum{(k1.x + 2 * k2.x + 2 * k3.x + k4.x) / 6,
                  (k1.y + 2 * k2.y + 2 * k3.y + k4.y) / 6,
                  (k1.course + 2 * k2.course + 2 * k3.course + k4.course) / 6,
                  (k1.yaw_rate + 2 * k2.yaw_rate + 2 * k3.yaw_rate + k4.yaw_rate) / 6,
                  (k1.rudder + 2 * k2.rudder + 2 * k3.rudder + k4.rudder) / 6};
  OwnShipState next = advanced(state, sum, h);
  next.course_deg = wrap_360(next.course_deg);
  next.rudder_deg = std::clamp(next.rudder_deg, -dynamics.rudder_limit_deg, dynamics.rudder_limit_deg);
  return next;
}

}  // namespace vochart
