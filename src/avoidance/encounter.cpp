#include "vochart/avoidance/encounter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "vochart/core/angles.hpp"

namespace vochart {

namespace {

constexpr std::array<std::pair<EncounterType, std::string_view>, 6> kNames{{
    {EncounterType::None, "none"},
    {EncounterType::HeadOn, "HO"},
    {EncounterType::CrossingGiveWay, "CR-GW"},
    {EncounterType::CrossingStandOn, "CR-SO"},
    {EncounterType::OvertakingGiveWay, "OT-GW"},
    {EncounterType::OvertakenStandOn, "OT-SO"},
}};

// More than `abaft_deg` abaft the beam: |relative bearing| ≥ 90° + abaft (Rule 13(b)).
bool abaft_the_beam(double relative_bearing_deg, double abaft_deg) {
  return std::abs(relative_bearing_deg) >= 90.0 + abaft_deg;
}

}  // namespace

std::string_view encounter_name(EncounterType type) {
  for (const auto& [t, name] : kNames) {
    if (t == type) return name;
  }
  return "none";
}

std::optional<EncounterType> encounter_from_name(std::string_view name) {
  for (const auto& [t, n] : kNames) {
    if (n == name) return t;
  }
  return std::nullopt;
}

std::vector<EncounterType> every_encounter_type() {
  std::vector<EncounterType> out;
  for (const auto& entry : kNames) {
    if (entry.first != EncounterType::None) out.push_back(entry.first);
  }
  return out;
}

bool is_stand_on(EncounterType type) {
  return type == EncounterType::CrossingStandOn || type == EncounterType::OvertakenStandOn;
}

namespace {

// Range and CPA only: what the tracker needs at every instant. The bearings (two atan2) are
// needed only when a type is fixed.
EncounterGeometry range_and_cpa(const EncounterObservation& o) {
  const Eigen::Vector2d to_target = o.target_position_m - o.own_position_m;
  EncounterGeometry g;
  g.range_m = to_target.norm();
  g.relative_bearing_deg = g.aspect_deg = std::numeric_limits<double>::quiet_NaN();
  g.cpa = closest_approach(
      to_target, velocity_vector(o.own_speed_mps, o.own_course_deg) - o.target_velocity_mps);
  return g;
}

void add_bearings(const EncounterObservation& o, EncounterGeometry& g) {
  const Eigen::Vector2d to_target = o.target_position_m - o.own_position_m;
  g.relative_bearing_deg = wrap_180(bearing_deg(to_target) - o.own_course_deg);
  g.aspect_deg = wrap_180(bearing_deg(-to_target) - o.target_course_deg);
}

}  // namespace

EncounterGeometry encounter_geometry(const EncounterObservation& o) {
  EncounterGeometry g = range_and_cpa(o);
  add_bearings(o, g);
  return g;
}

bool risk_of_collision(const EncounterGeometry& g, double radius_m, const ColregSettings& s) {
  if (!g.cpa.defined || !(g.cpa.tcpa_s > 0.0)) return false;
  if (!(g.cpa.dcpa_m < std::max(s.risk_dcpa_m, radius_m))) return false;
  return g.cpa.tcpa_s <= s.risk_tcpa_s || g.range_m <= s.risk_range_m;
}

EncounterType classify_sector(const EncounterGeometry& g, const ColregSettings& s) {
  // Rule 13(a): overtaking applies notwithstanding the head-on and crossing rules.
  if (abaft_the_beam(g.aspect_deg, s.overtaking_abaft_beam_deg))
    return EncounterType::OvertakingGiveWay;
  if (abaft_the_beam(g.relative_bearing_deg, s.overtaking_abaft_beam_deg))
    return EncounterType::OvertakenStandOn;
  // Rule 14(b): each sees the other ahead or nearly ahead (masthead lights in line).
  if (std::abs(g.relative_bearing_deg) <= s.head_on_sector_deg &&
      std::abs(g.aspect_deg) <= s.head_on_sector_deg) {
    return EncounterType::HeadOn;
  }
  // Rule 15: the ship that has the other on her own starboard side keeps out of the way; dead
  // ahead counts as starboard, the side that keeps clear when in doubt.
  return g.relative_bearing_deg >= 0.0 ? EncounterType::CrossingGiveWay
                                       : EncounterType::CrossingStandOn;
}

EncounterUpdate EncounterTracker::update(double t_s, const EncounterObservation& observation) {
  const EncounterGeometry g = range_and_cpa(observation);
  return update(t_s, observation, g.range_m, g.cpa);
}

EncounterUpdate EncounterTracker::update(double t_s, const EncounterObservation& observation,
                                         double range_m, const ClosestApproach& cpa) {
  EncounterUpdate u;
  u.geometry.range_m = range_m;
  u.geometry.relative_bearing_deg = u.geometry.aspect_deg =
      std::numeric_limits<double>::quiet_NaN();
  u.geometry.cpa = cpa;
  if (observation.is_static) return u;
  EncounterGeometry& g = u.geometry;
  if (type_ == EncounterType::None) {
    if (risk_of_collision(g, observation.radius_m, settings_)) {
      add_bearings(observation, g);
      type_ = classify_sector(g, settings_);
      fixed_at_s_ = t_s;
      past_cpa_since_s_.reset();
      u.fixed = true;
    }
  } else if (g.cpa.defined && g.cpa.tcpa_s <= 0.0) {
    if (!past_cpa_since_s_) past_cpa_since_s_ = t_s;
    // Finally past and clear (Rule 13(d)): opening for the hold time and beyond the risk range.
    const double clear_m = std::max(settings_.risk_dcpa_m, observation.radius_m);
    if (t_s - *past_cpa_since_s_ >= settings_.passed_hold_s && g.range_m >= clear_m) {
      u.passed = true;
      u.passed_at_s = *past_cpa_since_s_;
      type_ = EncounterType::None;
      fixed_at_s_.reset();
      past_cpa_since_s_.reset();
    }
  } else {
    past_cpa_since_s_.reset();  // TCPA positive again: not past yet
  }
  u.type = type_;
  return u;
}

}  // namespace vochart
