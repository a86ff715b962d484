#pragma once
// What a run records: the state and decision at recorded control instants, so that a renderer
// can draw any of them later without re-running the physics, the events derived from them, and
// the outcome facts (sim/outcome.hpp).

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "vochart/avoidance/decision.hpp"
#include "vochart/core/huge_pages.hpp"
#include "vochart/model/ship_model.hpp"
#include "vochart/sim/colreg_record.hpp"
#include "vochart/sim/outcome.hpp"
#include "vochart/sim/scenario.hpp"

namespace vochart {

struct TargetState {
  Eigen::Vector2d position_m;
  Eigen::Vector2d velocity_mps;
  double course_deg = 0.0;  ///< course sailed (nominal plus held noise)
};

/// The world at one control instant, before the instant's rudder demand takes effect.
struct Instant {
  double t_s = 0.0;
  OwnShipState own;
  double demanded_rudder_deg = 0.0;
  double cross_track_m = 0.0;  ///< off the route's active leg, + to starboard
  std::vector<TargetState> targets;
  Decision decision;
};

using InstantHistory = std::vector<Instant, HugePageAllocator<Instant>>;

enum class EventKind {
  ManoeuvreStart,
  ManoeuvreEnd,
  ActionFor,  ///< a target starts to bind the demanded course (its widened arc holds ψ)
  ConflictStart,
  ConflictEnd,
  Cpa,
  ViolationStart,
  ViolationEnd,
  NoAdmissibleStart,
  NoAdmissibleEnd,
  NumericalFailure,
  EncounterFixed,   ///< a target's COLREG encounter type is fixed (risk of collision begins)
  EncounterPassed,  ///< the target is passed: the encounter ends
};

/// snake_case name used in events.json.
const char* event_kind_name(EventKind kind);

struct Event {
  double t_s = 0.0;
  EventKind kind = EventKind::ManoeuvreStart;
  std::optional<std::size_t> target;  ///< index into Scenario::targets
  double value = 0.0;                 ///< kind-specific: course (manoeuvre), distance (CPA)
  EncounterType encounter = EncounterType::None;  ///< EncounterFixed/Passed: the type
};

/// A debounced span of acting instants (|ψd − ψ| above the tolerance).
struct ManoeuvreEpisode {
  double start_s = 0.0;
  double end_s = 0.0;
  double course_start_deg = 0.0;
  double course_end_deg = 0.0;
  int turn = 0;                     ///< +1 starboard, −1 port, at the start
  std::vector<std::size_t> causes;  ///< the targets acted for at the start
};

/// Which moment of the story a key frame shows (docs/model.md §6).
enum class KeyFrameKind {
  Start,            ///< t = 0
  StartActing,      ///< t = 0, the first action begins within the minimum spacing
  FirstAction,      ///< the first avoidance action (the first manoeuvre starts)
  ClearOfFirst,     ///< past and clear of the first threat while another is still ahead
  ActionFor,        ///< a new target binds ψd
  ClosestApproach,  ///< a target's closest approach (the tightest first)
  EncounterBegins,  ///< risk of collision with a target begins (its COLREG type is fixed)
  AllClear,         ///< every target passed and opening
  EndOfRun,
  Explicit,  ///< a time the scenario gave
  Replay,    ///< a replay frame, no key frame
};

struct KeyFrame {
  char label = 'a';
  double t_s = 0.0;
  std::size_t instant = 0;  ///< index into SimResult::instants
  std::string reason;       ///< why this instant, in words (summary.json, captions)
  KeyFrameKind kind = KeyFrameKind::Explicit;
  std::optional<std::size_t> target;  ///< the target the reason names, if any
};

struct SimResult {
  Scenario scenario;
  /// Recorded control instants in time order: every one by default (t = k·Δc), else every
  /// SimOptions::record_interval_s; the last instant of the run is always among them (unless
  /// SimOptions::record_instants is false: then none is). Tens of megabytes for a long run,
  /// hence huge pages.
  InstantHistory instants;
  std::vector<Event> events;  ///< sorted by time
  std::vector<ManoeuvreEpisode> manoeuvres;
  std::vector<TargetOutcome> outcomes;  ///< per target
  RouteOutcome route;
  Verdict verdict;
  std::vector<KeyFrame> keyframes;
  ColregRecord colreg;  ///< encounters and rule checks per target (sim/colreg_review.hpp)

  /// Index of the recorded instant nearest t (clamped to the run).
  std::size_t instant_at(double t_s) const;
  /// The time the run reached: the duration, or the time of a numerical failure.
  double end_s() const;
  /// What end_s() returns when no instant was recorded (set by simulate()).
  double end_time_s = 0.0;
};

}  // namespace vochart
