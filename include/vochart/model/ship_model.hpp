#pragma once
// The own ship (docs/model.md §3): 3-DOF kinematics at constant speed with zero drift, first-order
// Nomoto yaw T·ṙ + r = K·δ, steering gear δ̇ = (δd − δ)/τ with rudder limits. Degrees throughout:
// δ and ψ in deg, r in deg/s, K in 1/s, T and τ in s (the only reading under which the paper's
// gains give a stable loop).

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vochart {

struct ShipDynamics {
  double nomoto_gain_per_s = 26.0;                                         ///< K
  double nomoto_time_constant_s = 0.3;                                     ///< T
  double steering_time_constant_s = 2.5;                                   ///< τ
  double rudder_limit_deg = 35.0;                                          ///< |δ| and |δd| bound
  double rudder_rate_limit_dps = std::numeric_limits<double>::infinity();  ///< |δ̇| bound
};

/// Gains of the incremental PID autopilot (paper eq. 2), rudder degrees per course degree.
struct AutopilotGains {
  double kp = 2.1;
  double ki = 0.01;
  double kd = 0.9;
};

/// A named own-ship model: dynamics plus the autopilot tuned for them.
struct ShipModel {
  std::string preset;
  std::string description;
  ShipDynamics dynamics;
  AutopilotGains autopilot;
};

/// The preset of that name (`tian2015`), or nothing.
std::optional<ShipModel> find_ship_model(std::string_view preset);
std::vector<std::string> ship_model_names();

/// The continuous state of the own ship.
struct OwnShipState {
  double x_m = 0.0;           ///< north
  double y_m = 0.0;           ///< east
  double course_deg = 0.0;    ///< ψ, heading = course since β = 0
  double yaw_rate_dps = 0.0;  ///< r
  double rudder_deg = 0.0;    ///< δ, positive turns to starboard
};

/// Advances the state by `step_s` with one classical RK4 step, speed and demanded rudder held.
OwnShipState integrate_rk4(const OwnShipState& state, const ShipDynamics& dynamics,
                           double speed_mps, double demanded_rudder_deg, double step_s);

/// RK4 steps in a row at one speed and demanded rudder, taken one at a time: the same numbers as
/// repeated integrate_rk4 to rounding, with one cos/sin call for the whole run. A caller that
/// works on each position before the next step lets the processor overlap the two, as the
/// steps themselves form one long chain of dependent arithmetic.
class Rk4Run {
 public:
  Rk4Run(const OwnShipState& state, const ShipDynamics& dynamics, double speed_mps,
         double demanded_rudder_deg, double step_s);
  /// One step; the position (north, east) after it.
  Eigen::Vector2d step();
  /// The state after the steps taken.
  OwnShipState state() const;

  // The integrated state: the own ship's plus its heading as a unit vector (cos ψ, sin ψ),
  // which turns with ψ̇ like any other state.
  struct Integrated {
    double x, y, cos_course, sin_course, course, yaw_rate, rudder;
  };
  // The reciprocals of the time constants (a multiply instead of a division in every stage,
  // which sits on the stages' dependency chain) and the step fractions.
  struct Constants {
    double gain, inv_nomoto_s, inv_steering_s, rate_limit_dps, rudder_limit_deg, speed, demanded;
    double h, half_h, sixth_h;
  };

 private:
  Integrated s_;
  Constants k_;
};

}  // namespace vochart
