#pragma once
// COLREG encounter classification of one target from the own ship's view (docs/colreg.md):
// head-on, crossing (give way / stand on), overtaking (own ship overtaking / being overtaken).
// The type is fixed when a risk of collision first exists and held until the target is passed,
// so an EncounterTracker is fed one control instant at a time, while the run is sailed: by a
// policy, and by the compliance review (sim/colreg_monitor).

#include <Eigen/Core>
#include <optional>
#include <string_view>
#include <vector>

#include "vochart/avoidance/colreg_settings.hpp"
#include "vochart/geometry/cpa.hpp"

namespace vochart {

enum class EncounterType : unsigned char {
  None,               ///< no risk of collision (yet), the target is passed, or a static hazard
  HeadOn,             ///< HO: Rule 14, both alter to starboard
  CrossingGiveWay,    ///< CR-GW: the target crosses from starboard; Rules 15 and 16
  CrossingStandOn,    ///< CR-SO: the target crosses from port; Rule 17
  OvertakingGiveWay,  ///< OT-GW: the own ship overtakes; Rule 13
  OvertakenStandOn,   ///< OT-SO: the own ship is overtaken; Rule 17
};

/// "none", "HO", "CR-GW", "CR-SO", "OT-GW", "OT-SO".
std::string_view encounter_name(EncounterType type);
/// The type of a name as encounter_name writes it, or nothing.
std::optional<EncounterType> encounter_from_name(std::string_view name);
/// HO, CR-GW, CR-SO, OT-GW, OT-SO: every type but None, in that order.
std::vector<EncounterType> every_encounter_type();
/// Whether the own ship stands on (CR-SO, OT-SO): Rule 17 applies.
bool is_stand_on(EncounterType type);

/// What the classifier needs of one target at one instant (north/east metres, courses in deg).
struct EncounterObservation {
  Eigen::Vector2d own_position_m = Eigen::Vector2d::Zero();
  double own_course_deg = 0.0;  ///< ψ, the heading sailed now
  double own_speed_mps = 0.0;
  Eigen::Vector2d target_position_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d target_velocity_mps = Eigen::Vector2d::Zero();
  double target_course_deg = 0.0;  ///< the heading the target shows (its lights)
  double radius_m = 0.0;           ///< the target's safety radius R
  bool is_static = false;          ///< a hazard, not a vessel: never an encounter
};

/// The relative geometry the rules are written in.
struct EncounterGeometry {
  double range_m = 0.0;
  double relative_bearing_deg = 0.0;  ///< of the target from the own bow, (−180, 180], + starboard
  double aspect_deg = 0.0;  ///< of the own ship from the target's bow, (−180, 180], + starboard
  ClosestApproach cpa;      ///< for both ships' present velocities
};

EncounterGeometry encounter_geometry(const EncounterObservation& observation);

/// Rule 7 as named thresholds: DCPA < max(risk_dcpa_m, R), TCPA > 0, and TCPA ≤ risk_tcpa_s or
/// range ≤ risk_range_m.
bool risk_of_collision(const EncounterGeometry& geometry, double radius_m,
                       const ColregSettings& settings);

/// The type the geometry shows at this instant, whether or not a risk of collision exists:
/// overtaking first (Rule 13(a) overrides), then head-on, then crossing by side.
EncounterType classify_sector(const EncounterGeometry& geometry, const ColregSettings& settings);

/// What one update of a tracker found.
struct EncounterUpdate {
  EncounterType type = EncounterType::None;  ///< held after this instant
  bool fixed = false;                        ///< the type was fixed at this instant
  bool passed = false;                       ///< the pass was confirmed at this instant
  double passed_at_s = 0.0;  ///< when passed: the instant TCPA went ≤ 0 for good (the CPA)
  /// Range and CPA at this instant; the bearings only when `fixed` (NaN otherwise: they cost
  /// two atan2 per target and instant, and only the fixing instant needs them).
  EncounterGeometry geometry;
};

/// One target's encounter, followed instant by instant. None until a risk of collision first
/// exists; then the sector type at that instant, held whatever the geometry does (no flicker at
/// sector boundaries, none when the own ship's action removes the risk) until the target is
/// finally past and clear: TCPA ≤ 0 for passed_hold_s and the range at least
/// max(risk_dcpa_m, R). After a pass a new risk starts a new encounter.
class EncounterTracker {
 public:
  explicit EncounterTracker(const ColregSettings& settings) : settings_(settings) {}

  EncounterUpdate update(double t_s, const EncounterObservation& observation);
  /// The same, given the range and CPA of this observation as worked out already (a decision's
  /// assessment of the instant): they are not computed a second time.
  EncounterUpdate update(double t_s, const EncounterObservation& observation, double range_m,
                         const ClosestApproach& cpa);

  EncounterType type() const { return type_; }
  /// When the held type was fixed; nothing while no encounter is held.
  std::optional<double> fixed_at_s() const { return fixed_at_s_; }
  /// Since when TCPA has been ≤ 0 without a break while a type is held (its CPA is behind);
  /// nothing otherwise.
  std::optional<double> past_cpa_since_s() const { return past_cpa_since_s_; }

 private:
  ColregSettings settings_;
  EncounterType type_ = EncounterType::None;
  std::optional<double> fixed_at_s_;
  std::optional<double> past_cpa_since_s_;  // TCPA ≤ 0 since then, while a type is held
};

}  // namespace vochart
