#pragma once
// Whether the own ship's course loop can work at all at the chosen steps: the Nomoto yaw and the
// steering gear integrated by RK4 at step h, closed by the incremental PID every control period
// Δc = n·h. Both maps are linear while the rudder stays inside its limits, so small deviations
// grow or die by the eigenvalues of one control period's map (its spectral radius ρ: stable
// when ρ < 1). The paper's gains are stable up to Δc = 0.27 s at h = 0.01 s and diverge at 1 s
// (docs/scenario-format.md, "Limits").

#include "vochart/model/ship_model.hpp"

namespace vochart {

/// ρ of one RK4 step of the yaw-rate and rudder lags with the rudder demand held (the heading
/// integrator excluded: it neither grows nor decays). Above 1 the integration itself diverges,
/// whatever the autopilot does (h too long for T or τ).
double rk4_lag_spectral_radius(const ShipDynamics& dynamics, double step_s);

/// ρ of the closed course loop over one control period of `steps_per_control` RK4 steps of
/// `step_s`. Linearised: the rudder and rudder-rate limits are taken as inactive. Infinity when
/// the numbers overflow.
double closed_loop_spectral_radius(const ShipModel& model, double step_s, int steps_per_control);

/// The largest n ≤ `max_steps` such that every control period of 1…n steps gives a stable
/// closed loop; 0 when even one step does not.
int largest_stable_steps_per_control(const ShipModel& model, double step_s, int max_steps);

/// The smallest n in (steps, max_steps] whose control period of n steps gives a stable closed
/// loop, 0 when there is none: a loop unstable at short periods (the derivative term acting on
/// one step's change) may settle at longer ones.
int smallest_stable_steps_above(const ShipModel& model, double step_s, int steps, int max_steps);

}  // namespace vochart
