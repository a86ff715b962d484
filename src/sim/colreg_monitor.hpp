#pragma once
// The COLREG analysis of a run, fed one control instant at a time while the run is sailed (or
// over a recorded run): an EncounterTracker per target, and the evidence the rule checks read
// (colreg_evidence.hpp), gathered as it happens. It keeps no instants, so a run that records
// none (a sweep's) gets the same encounters and verdicts as one that records every one.
// Private to sim/.

#include <cmath>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "colreg_evidence.hpp"
#include "vochart/avoidance/encounter.hpp"
#include "vochart/sim/result.hpp"

namespace vochart::colreg_detail {

/// The own ship starts to act for a target at this instant (a new span of its
/// Decision::acts_for, as the ActionFor events are made), demanding this course.
struct ActionStart {
  std::size_t target = 0;
  double demanded_course_deg = 0.0;
};

/// What the classifier sees of target i at this instant.
EncounterObservation observation_of(const Scenario& scenario, const Instant& in, std::size_t i);

class ColregMonitor {
 public:
  explicit ColregMonitor(const Scenario& scenario);

  /// The next instant of the run, in time order; `closest`: per target, the closest distance
  /// over the integration to the next instant (empty: only the instants' ranges count).
  void observe(const Instant& in, std::span<const ActionStart> actions,
               std::span<const StepMinimum> closest);
  /// Appends the types held now to the record's per-instant types (for a recorded instant).
  void keep_held();
  /// Ends the run: the encounters still held end at its last instant; every rule is judged.
  ColregRecord finish();
  /// EncounterFixed and EncounterPassed, in the order found (not sorted by time).
  const std::vector<Event>& events() const { return events_; }

 private:
  // The own ship crossing the target's track ahead of it.
  struct Crossing {
    bool started = false;
    double lateral = 0.0, along = 0.0;
    std::optional<Extreme> best;
    void feed(const EncounterObservation& o, double t_s);
  };
  // What accumulates from an encounter's begin (the fix, or the first action before it).
  struct Running {
    double begin_s = 0.0;
    double reference_deg = 0.0;
    Extreme most_port;
    Extreme closest{INFINITY, 0.0};
    EncounterObservation at_closest;
    Crossing crossing;
    /// From this instant, the own ship on `course_deg`, the target as `o` sees it.
    static Running begin(double t_s, double course_deg, const EncounterObservation& o) {
      return {t_s, course_deg, {0.0, t_s}, {INFINITY, t_s}, o, {}};
    }
  };
  // The running values as they were at the CPA candidate (TCPA ≤ 0 since then).
  struct AtCpa {
    double t_s = 0.0;
    double range_m = 0.0;
    Extreme most_port;
    Extreme action_most_port;
  };
  struct Target {
    explicit Target(const ColregSettings& s) : tracker(s) {}
    EncounterTracker tracker;
    std::optional<ActionEvidence> action;  // the first since the last encounter ended
    bool window_open = false;              // action.apparent_change_deg still accumulates
    std::optional<Running> running;        // from the begin of the held or coming encounter
    std::optional<EncounterEpisode> held;  // the encounter held now
    double course_at_fix = 0.0;
    bool may_act_decided = false;
    std::optional<double> may_act_s;
    std::optional<AtCpa> at_cpa;
    std::vector<EpisodeEvidence> ended;
    std::optional<Crossing> after;  // the last ended encounter's, until the next fix
    TargetColreg record;
  };

  void observe_target(std::size_t i, const Instant& in, const EncounterObservation& o,
                      const ActionStart* action, const StepMinimum* closest);
  void end_episode(std::size_t i, double t_s, std::optional<double> passed_s);

  const Scenario& scenario_;
  std::vector<Target> targets_;
  std::vector<Event> events_;
  double last_t_s_ = 0.0;
};

}  // namespace vochart::colreg_detail
