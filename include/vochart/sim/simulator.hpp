#pragma once
// The simulator (MuJoCo's split): World is constant, built once from a scenario; SimState is what
// changes; step() is the only thing that advances time.

#include <memory>
#include <optional>
#include <vector>

#include "vochart/avoidance/policy.hpp"
#include "vochart/avoidance/route.hpp"
#include "vochart/model/autopilot.hpp"
#include "vochart/model/target_motion.hpp"
#include "vochart/sim/result.hpp"
#include "vochart/sim/scenario.hpp"

namespace vochart {

struct World {
  explicit World(Scenario scenario);
  Scenario scenario;
  int substeps_per_control = 10;    ///< Δc / h
  int controls_total = 15000;       ///< duration / Δc
  double yaw_rate_bound_dps = 0.0;  ///< beyond it the state ran away: |r| ≤ K·δmax physically
};

/// The policy of a run, copied with its state (so a run's state can be copied).
class PolicyHandle {
 public:
  explicit PolicyHandle(std::unique_ptr<Policy> policy) : policy_(std::move(policy)) {}
  PolicyHandle(const PolicyHandle& other) : policy_(other.policy_->clone()) {}
  PolicyHandle& operator=(const PolicyHandle& other) {
    if (this != &other) policy_ = other.policy_->clone();
    return *this;
  }
  PolicyHandle(PolicyHandle&&) noexcept = default;
  PolicyHandle& operator=(PolicyHandle&&) noexcept = default;
  ~PolicyHandle() = default;
  Policy& operator*() const { return *policy_; }
  Policy* operator->() const { return policy_.get(); }

 private:
  std::unique_ptr<Policy> policy_;
};

/// Running facts of the outcome, updated at every integration step (sim/outcome.hpp).
struct OutcomeTracker {
  explicit OutcomeTracker(const Scenario& scenario);
  std::vector<TargetOutcome> targets;
  std::vector<bool> inside;                ///< within R at the last step
  std::vector<StepMinimum> last_interval;  ///< per target, over the last control interval
  RouteFollower route_follower;            ///< the leg being sailed
  RouteOutcome route;
  double no_admissible_s = 0.0;
};

struct SimState {
  explicit SimState(const World& world);
  int control_index = 0;
  OwnShipState own;
  PolicyHandle policy;
  IncrementalPid autopilot;
  std::vector<TargetMotion> targets;
  OutcomeTracker outcome;
  std::optional<NumericalFailure> failure;  ///< set when the state became non-finite or ran away
  // A scratch buffer reused every control instant (no allocation in the loop).
  std::vector<TargetView> views;

  double t_s(const World& world) const { return control_index * world.scenario.control_period_s; }
};

/// One control instant: draws target noise, decides ψd, runs the autopilot, then integrates to
/// the next instant, updating the outcome facts; stops advancing (and sets state.failure) when
/// the state becomes non-finite or runs away. Returns the instant as it was before integration.
Instant step(const World& world, SimState& state);

struct SimOptions {
  /// Record an instant every this many seconds (a multiple of Δc); unset: every control instant.
  /// The outcome facts and the COLREG review are exact either way (they are worked out as the
  /// run is sailed); events and key frames use what is recorded.
  std::optional<double> record_interval_s;
  /// False: record no instant, so no events, manoeuvres or key frames either; the outcome
  /// facts, the verdict, the route figures and the COLREG review are still whole (a sweep's run).
  bool record_instants = true;
};

/// A whole run, with events, outcomes, verdict, COLREG review and key frames.
SimResult simulate(const Scenario& scenario, const SimOptions& options = {});

/// Whether `value` is a whole multiple of `unit` (to 1e-9 relative), e.g. Δc of h.
bool is_whole_multiple(double value, double unit);

}  // namespace vochart
