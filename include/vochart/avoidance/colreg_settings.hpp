#pragma once
// The named thresholds of COLREG encounter classification and of the compliance review. One
// struct, read from a scenario's `colreg:` block, so that the compliance review and a policy that
// acts on the rules use the same numbers. docs/colreg.md gives the source of every default.

#include <array>

namespace vochart {

struct ColregSettings {
  // --- Classification (Rules 7, 13, 14, 15) ---
  /// Rule 13(b): a ship coming up from more than this abaft the other's beam is overtaking; the
  /// overtaking sector is relative bearing 90° + this … 270° − this (112.5°–247.5°).
  double overtaking_abaft_beam_deg = 22.5;
  /// Rule 14: head-on when each ship sees the other within ± this of dead ahead (the target's
  /// relative bearing from the own ship and the own ship's from the target).
  double head_on_sector_deg = 6.0;
  /// Rule 7: risk of collision needs DCPA below max(this, the target's R) …
  double risk_dcpa_m = 1852.0;
  /// … a future CPA (TCPA > 0), and TCPA at most this …
  double risk_tcpa_s = 720.0;
  /// … or the range at most this (slow encounters, e.g. overtaking, have long TCPAs).
  double risk_range_m = 5556.0;
  /// The target is finally past and clear once its TCPA has stayed ≤ 0 for this long and its
  /// range is at least max(risk_dcpa_m, R); the encounter type is held until then.
  double passed_hold_s = 30.0;

  // --- Review: Rule 8 (action to avoid collision) ---
  /// Rule 8(a), ample time: TCPA at the first action for the target at least this.
  double early_action_tcpa_s = 300.0;
  /// Rule 8(b), readily apparent: course altered by at least this …
  double apparent_course_change_deg = 30.0;
  /// … within this time from the first action (a succession of small alterations is not).
  double apparent_window_s = 120.0;

  // --- Review: Rules 13–17 ---
  /// Rules 13 and 16, keep well clear: closest distance at least this × R.
  double well_clear_ratio = 1.1;
  /// Rules 13 and 15: crossing the other ship's track less than this far ahead of it is
  /// crossing ahead.
  double cross_ahead_distance_m = 926.0;
  /// Rules 14, 15 and 17(c): the own course more than this to port of its course when the
  /// encounter began is a turn to port (autopilot overshoot stays below it).
  double port_turn_tolerance_deg = 5.0;
  /// Rule 17(a)(ii): the stand-on ship may act once the give-way ship is clearly not acting:
  /// TCPA at most this …
  double stand_on_action_tcpa_s = 240.0;
  /// … or range at most this, while the give-way ship has not altered course.
  double stand_on_action_range_m = 1852.0;
  /// Rule 17(a)(ii): the give-way ship counts as acting once its course changed by this.
  double give_way_action_deg = 10.0;

  bool operator==(const ColregSettings&) const = default;
};

/// Every threshold with its key in the `colreg:` block, in the order of the block.
struct ColregParameter {
  const char* key;
  double ColregSettings::*member;
};

inline constexpr std::array<ColregParameter, 15> kColregParameters{{
    {"overtaking_abaft_beam_deg", &ColregSettings::overtaking_abaft_beam_deg},
    {"head_on_sector_deg", &ColregSettings::head_on_sector_deg},
    {"risk_dcpa_m", &ColregSettings::risk_dcpa_m},
    {"risk_tcpa_s", &ColregSettings::risk_tcpa_s},
    {"risk_range_m", &ColregSettings::risk_range_m},
    {"passed_hold_s", &ColregSettings::passed_hold_s},
    {"early_action_tcpa_s", &ColregSettings::early_action_tcpa_s},
    {"apparent_course_change_deg", &ColregSettings::apparent_course_change_deg},
    {"apparent_window_s", &ColregSettings::apparent_window_s},
    {"well_clear_ratio", &ColregSettings::well_clear_ratio},
    {"cross_ahead_distance_m", &ColregSettings::cross_ahead_distance_m},
    {"port_turn_tolerance_deg", &ColregSettings::port_turn_tolerance_deg},
    {"stand_on_action_tcpa_s", &ColregSettings::stand_on_action_tcpa_s},
    {"stand_on_action_range_m", &ColregSettings::stand_on_action_range_m},
    {"give_way_action_deg", &ColregSettings::give_way_action_deg},
}};

}  // namespace vochart
