#include "vochart/model/loop_stability.hpp"

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <limits>

#include "vochart/model/autopilot.hpp"

namespace vochart {

namespace {

using Matrix3 = Eigen::Matrix3d;
using Vector3 = Eigen::Vector3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One RK4 step as an affine map x' = M·x + g·δd of x = (ψ, r, δ), read off the simulator's own
// integrator by finite differences (exact to rounding: the step is linear inside the rudder
// limits), so the loop analysed is the loop that runs. Linearised about a heading of 180° so
// that no perturbation wraps.
struct StepMap {
  Matrix3 m;
  Vector3 g;
};

Vector3 as_vector(const OwnShipState& s) { return {s.course_deg, s.yaw_rate_dps, s.rudder_deg}; }

StepMap rk4_step_map(const ShipDynamics& d, double step_s) {
  constexpr double kEpsilon = 1e-4;
  constexpr double kSpeedMps = 5.0;  // any: speed moves the ship, not its heading
  OwnShipState base;
  base.course_deg = 180.0;
  const Vector3 f0 = as_vector(integrate_rk4(base, d, kSpeedMps, 0.0, step_s));
  StepMap map;
  for (int j = 0; j < 3; ++j) {
    OwnShipState s = base;
    (j == 0 ? s.course_deg : j == 1 ? s.yaw_rate_dps : s.rudder_deg) += kEpsilon;
    map.m.col(j) = (as_vector(integrate_rk4(s, d, kSpeedMps, 0.0, step_s)) - f0) / kEpsilon;
  }
  map.g = (as_vector(integrate_rk4(base, d, kSpeedMps, kEpsilon, step_s)) - f0) / kEpsilon;
  return map;
}

// The PID's increments δd[k] = δ[k−1] + c0·e[k] + c1·e[k−1] + c2·e[k−2], read through its
// public update() by feeding it unit errors (no clamp, rudder 0).
std::array<double, 3> pid_increments(const AutopilotGains& gains) {
  auto respond = [&](double e2, double e1, double e0) {
    IncrementalPid pid(gains, kInfinity);
    pid.update(e2, 0.0, 0.0);
    pid.update(e1, 0.0, 0.0);
    return pid.update(e0, 0.0, 0.0);
  };
  return {respond(0.0, 0.0, 1.0), respond(0.0, 1.0, 0.0), respond(1.0, 0.0, 0.0)};
}

template <class M>
double spectral_radius(const M& a) {
  if (!a.allFinite()) return kInfinity;
  Eigen::EigenSolver<M> solver(a, false);
  if (solver.info() != Eigen::Success) return kInfinity;
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

// The closed loop over one control period: z = (ψ, r, δ, e[k−1], e[k−2], δ[k−1]) with the
// demanded course as the origin, so e[k] = −ψ[k].
double closed_loop_radius(const Matrix3& phi, const Vector3& gamma,
                          const std::array<double, 3>& c) {
  Eigen::Matrix<double, 1, 6> u;  // δd as a function of z
  u << -c[0], 0.0, 0.0, c[1], c[2], 1.0;
  Matrix6 a = Matrix6::Zero();
  a.block<3, 3>(0, 0) = phi;
  a.block<3, 6>(0, 0) += gamma * u;
  a(3, 0) = -1.0;  // e[k−1]' = e[k]
  a(4, 3) = 1.0;   // e[k−2]' = e[k−1]
  a(5, 2) = 1.0;   // δ[k−1]' = δ[k]
  return spectral_radius(a);
}

}  // namespace

double rk4_lag_spectral_radius(const ShipDynamics& dynamics, double step_s) {
  // (r, δ) do not depend on ψ: the map is block triangular and their block holds the lags.
  const Eigen::Matrix2d lags = rk4_step_map(dynamics, step_s).m.block<2, 2>(1, 1);
  return spectral_radius(lags);
}

double closed_loop_spectral_radius(const ShipModel& model, double step_s, int steps_per_control) {
  const StepMap step = rk4_step_map(model.dynamics, step_s);
  Matrix3 phi = Matrix3::Identity();
  Vector3 gamma = Vector3::Zero();
  for (int k = 0; k < steps_per_control; ++k) {
    gamma = step.m * gamma + step.g;
    phi = step.m * phi;
    if (!phi.allFinite() || !gamma.allFinite()) return kInfinity;
  }
  return closed_loop_radius(phi, gamma, pid_increments(model.autopilot));
}

namespace {

// Calls visit(n, ρ) for n = 1 … max_steps, ρ the closed loop's spectral radius at a control
// period of n steps, until visit returns false; returns that n (max_steps + 1 when it never did).
template <class Visit>
int walk_control_periods(const ShipModel& model, double step_s, int max_steps, Visit visit) {
  const StepMap step = rk4_step_map(model.dynamics, step_s);
  const std::array<double, 3> c = pid_increments(model.autopilot);
  Matrix3 phi = Matrix3::Identity();
  Vector3 gamma = Vector3::Zero();
  for (int n = 1; n <= max_steps; ++n) {
    gamma = step.m * gamma + step.g;
    phi = step.m * phi;
    if (!visit(n, closed_loop_radius(phi, gamma, c))) return n;
  }
  return max_steps + 1;
}

}  // namespace

int largest_stable_steps_per_control(const ShipModel& model, double step_s, int max_steps) {
  return walk_control_periods(model, step_s, max_steps,
                              [](int, double radius) { return radius < 1.0; }) -
         1;
}

int smallest_stable_steps_above(const ShipModel& model, double step_s, int steps, int max_steps) {
  int found = 0;
  walk_control_periods(model, step_s, max_steps, [&](int n, double radius) {
    if (n > steps && radius < 1.0) found = n;
    // Once the numbers overflow they stay so: no longer period is stable either.
    return found == 0 && std::isfinite(radius);
  });
  return found;
}

}  // namespace vochart
