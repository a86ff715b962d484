#pragma once
// The facts of a run's outcome, computed once by the simulator and read by every output: per
// target the closest distance (from the integration-step minimum), its ratio to R and the spans
// inside R; for the run the verdict, the tightest target and the route-keeping figures.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace vochart {

/// A span of time with the own ship inside a target's safety circle, at integration-step
/// resolution: inside at every step from start_s to end_s, both included.
struct ViolationSpan {
  double start_s = 0.0;  ///< the first step inside
  double end_s = 0.0;    ///< the last step inside
  double min_distance_m = 0.0;
};

/// The closest distance to a target over the integration steps of one control interval.
struct StepMinimum {
  double distance_m = 0.0;
  double t_s = 0.0;
};

struct TargetOutcome {
  double radius_m = 0.0;        ///< R
  double min_distance_m = 0.0;  ///< over every integration step
  double t_min_distance_s = 0.0;
  double closest_ratio = 0.0;  ///< min_distance_m / R
  bool violated = false;       ///< the distance fell below R
  std::vector<ViolationSpan> violations;
  std::optional<double> cpa_time_s;  ///< first passage of TCPA through zero
  std::optional<double> cpa_distance_m;
  std::optional<double> first_action_s;  ///< the first instant the own ship acted for it
};

/// How the own ship kept to its route (`own_ship.route`; the line of its initial course by
/// default), measured at every control instant against the leg being sailed.
struct RouteOutcome {
  double max_cross_track_m = 0.0;         ///< largest distance off the route line
  double final_cross_track_m = 0.0;       ///< at the end of the run, signed: + to starboard
  double max_course_deviation_deg = 0.0;  ///< largest |ψ − initial course|
};

enum class VerdictStatus {
  Pass,              ///< computed, every target outside R, an admissible course at every instant
  Fail,              ///< computed, and a circle was entered or no course was admissible
  NumericalFailure,  ///< the state became non-finite or ran away: nothing was certified
};

/// "pass", "fail", "numerical failure".
const char* verdict_status_name(VerdictStatus status);

struct NumericalFailure {
  double t_s = 0.0;
  std::string what;  ///< e.g. "own yaw rate 1.2e+05 deg/s beyond the model's bound of 910 deg/s"
};

struct Verdict {
  VerdictStatus status = VerdictStatus::Pass;
  std::vector<std::size_t> violated;    ///< targets whose circle was entered
  double no_admissible_s = 0.0;         ///< time with an empty admissible set (instants × Δc)
  std::optional<std::size_t> tightest;  ///< the target with the smallest closest_ratio
  std::optional<NumericalFailure> numerical_failure;

  bool pass() const { return status == VerdictStatus::Pass; }
};

}  // namespace vochart
