#include "vochart/model/ship_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "vochart/core/angles.hpp"

namespace vochart {

namespace {

const std::array<ShipModel, 1>& presets() {
  // Only the paper's ship so far: the incremental PID of eq. (2), fed back the actual rudder,
  // is tuned for its fast yaw (T = 0.3 s); a slow merchant ship needs another autopilot.
  static const std::array<ShipModel, 1> all{{
      {"tian2015",
       "Tian et al. (ICTIS 2015): K = 26 1/s, T = 0.3 s, steering gear tau = 2.5 s, "
       "rudder +/-35 deg, PID 2.1/0.01/0.9",
       ShipDynamics{26.0, 0.3, 2.5, 35.0, std::numeric_limits<double>::infinity()},
       AutopilotGains{2.1, 0.01, 0.9}},
  }};
  return all;
}

using Integrated = Rk4Run::Integrated;
using StepConstants = Rk4Run::Constants;

StepConstants step_constants(const ShipDynamics& d, double speed_mps, double demanded_rudder_deg,
                             double step_s) {
  return {d.nomoto_gain_per_s,
          1.0 / d.nomoto_time_constant_s,
          1.0 / d.steering_time_constant_s,
          d.rudder_rate_limit_dps,
          d.rudder_limit_deg,
          speed_mps,
          demanded_rudder_deg,
          step_s,
          step_s / 2,
          step_s / 6};
}

Integrated rates(const Integrated& s, const StepConstants& k) {
  const double turn_rad_s = deg_to_rad(s.yaw_rate);
  const double rudder_rate =
      std::clamp((k.demanded - s.rudder) * k.inv_steering_s, -k.rate_limit_dps, k.rate_limit_dps);
  return {k.speed * s.cos_course,
          k.speed * s.sin_course,
          -s.sin_course * turn_rad_s,
          s.cos_course * turn_rad_s,
          s.yaw_rate,
          (k.gain * s.rudder - s.yaw_rate) * k.inv_nomoto_s,
          rudder_rate};
}

Integrated advanced(const Integrated& s, const Integrated& r, double h) {
  return {s.x + h * r.x,
          s.y + h * r.y,
          s.cos_course + h * r.cos_course,
          s.sin_course + h * r.sin_course,
          s.course + h * r.course,
          s.yaw_rate + h * r.yaw_rate,
          s.rudder + h * r.rudder};
}

Integrated rk4_step(const Integrated& s, const StepConstants& k) {
  const Integrated k1 = rates(s, k);
  const Integrated k2 = rates(advanced(s, k1, k.half_h), k);
  const Integrated k3 = rates(advanced(s, k2, k.half_h), k);
  const Integrated k4 = rates(advanced(s, k3, k.h), k);
  auto sum = [](double a, double b, double c, double e) { return a + 2 * (b + c) + e; };
  const Integrated weighted{sum(k1.x, k2.x, k3.x, k4.x),
                            sum(k1.y, k2.y, k3.y, k4.y),
                            sum(k1.cos_course, k2.cos_course, k3.cos_course, k4.cos_course),
                            sum(k1.sin_course, k2.sin_course, k3.sin_course, k4.sin_course),
                            sum(k1.course, k2.course, k3.course, k4.course),
                            sum(k1.yaw_rate, k2.yaw_rate, k3.yaw_rate, k4.yaw_rate),
                            sum(k1.rudder, k2.rudder, k3.rudder, k4.rudder)};
  Integrated next = advanced(s, weighted, k.sixth_h);
  next.rudder = std::clamp(next.rudder, -k.rudder_limit_deg, k.rudder_limit_deg);
  return next;
}

// The heading vector is set afresh from ψ at the start of every run of steps, so it cannot drift.
Integrated integrated(const OwnShipState& s) {
  const double rad = deg_to_rad(s.course_deg);
  return {s.x_m, s.y_m, std::cos(rad), std::sin(rad), s.course_deg, s.yaw_rate_dps, s.rudder_deg};
}

OwnShipState own_state(const Integrated& s) {
  return {s.x, s.y, wrap_360(s.course), s.yaw_rate, s.rudder};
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
  return own_state(rk4_step(integrated(state),
                            step_constants(dynamics, speed_mps, demanded_rudder_deg, step_s)));
}

Rk4Run::Rk4Run(const OwnShipState& state, const ShipDynamics& dynamics, double speed_mps,
               double demanded_rudder_deg, double step_s)
    : s_(integrated(state)), k_(step_constants(dynamics, speed_mps, demanded_rudder_deg, step_s)) {}

Eigen::Vector2d Rk4Run::step() {
  s_ = rk4_step(s_, k_);
  return {s_.x, s_.y};
}

OwnShipState Rk4Run::state() const { return own_state(s_); }

}  // namespace vochart
