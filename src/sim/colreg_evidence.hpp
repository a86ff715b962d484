#pragma once
// The measurements the rule checks read, taken on one encounter of one target while the run is
// sailed (colreg_monitor.hpp): the first action for the target, course deviations, the closest
// distance, crossing the target's track ahead of it, Rule 17's point of action. Private to sim/.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "vochart/avoidance/colreg_settings.hpp"
#include "vochart/sim/colreg_record.hpp"

namespace vochart::colreg_detail {

/// x with `decimals` digits, no locale ("243", "1.10").
std::string number_text(double x, int decimals = 0);

/// clamp(x, 0, 1).
double unit_score(double x);

/// A value and the time it occurs.
struct Extreme {
  double value = 0.0;
  double t_s = 0.0;
};

/// The first action for the target since its previous encounter ended, up to this one's CPA:
/// a policy may act before the risk criteria hold, and that action is the one the target sees.
struct ActionEvidence {
  double t_s = 0.0;
  int turn = 0;                ///< +1 starboard, −1 port: the demanded course against the heading
  double course_deg = 0.0;     ///< the own course then
  EncounterGeometry geometry;  ///< then, with bearings
  /// The largest |ψ − course_deg| from the action until apparent_window_s after it (or the
  /// encounter's end): how readily apparent the alteration was.
  double apparent_change_deg = 0.0;
  /// The smallest wrap_180(ψ − course_deg) from the action to the CPA: negative is to port.
  Extreme most_port;
};

struct EpisodeEvidence {
  EncounterEpisode episode;
  double begin_s = 0.0;               ///< the fix, or the first action when earlier
  double pass_s = 0.0;                ///< the CPA passage, or the last instant held
  double reference_course_deg = 0.0;  ///< the own course at begin_s
  std::optional<ActionEvidence> action;
  /// The smallest wrap_180(ψ − reference_course_deg) from begin_s to the CPA.
  Extreme most_port;
  /// The closest distance from begin_s to the encounter's end, from the simulator's integration
  /// steps where it gives them, else at the instants.
  Extreme closest;
  double closest_relative_bearing_deg = 0.0;  ///< of the target at the instant nearest it
  /// The own ship crossing the target's track ahead of it from begin_s until the next encounter
  /// with the target (or the end of the run: an overtaking ship keeps clear until finally past
  /// and clear): the least distance ahead of the target at which it crossed.
  std::optional<Extreme> crossing_ahead;
  /// Rule 17(a)(ii): the first instant the stand-on ship may act — the give-way ship has not
  /// altered course and is close in time or range; nothing when it never came or the give-way
  /// ship acted first.
  std::optional<double> stand_on_may_act_s;
};

}  // namespace vochart::colreg_detail

namespace vochart::colreg_detail {

/// Who the checks are about.
struct ReviewedTarget {
  const ColregSettings& settings;
  const std::string& name;
  double radius_m = 0.0;
};

/// Judges every rule that applies to one encounter (colreg_review.cpp); `index` is its place in
/// TargetColreg::episodes.
std::vector<RuleCheck> review_episode(const ReviewedTarget& target, const EpisodeEvidence& e,
                                      std::size_t index);

}  // namespace vochart::colreg_detail
