// The compliance review, rule by rule (docs/colreg.md). Each check reads the measurements of
// one encounter (colreg_evidence.hpp) and states its verdict with the deciding value, its
// threshold and a sentence; scores are 1 when a rule is fully met and fall linearly to 0.

#include <algorithm>
#include <cmath>

#include "colreg_evidence.hpp"

namespace vochart::colreg_detail {

namespace {

// One encounter under review: who, what was measured, and its place in the record.
struct View {
  const ColregSettings& settings;
  const std::string& name;
  double radius_m;
  const EpisodeEvidence& e;
  std::size_t index;
};

std::string at_time(double t_s) { return "at " + number_text(t_s) + " s"; }

std::string side_text(int turn) { return turn > 0 ? "starboard" : "port"; }

RuleCheck make(const View& v, const char* rule, bool pass, double score, double t_s, double value,
               double threshold, const char* unit, std::string text) {
  RuleCheck c;
  c.rule = rule;
  c.pass = pass;
  c.score = unit_score(score);
  c.t_s = t_s;
  c.value = value;
  c.threshold = threshold;
  c.unit = unit;
  c.text = std::move(text);
  c.episode = v.index;
  return c;
}

// Score of a turn to port of `port_deg` (negative) past the tolerance: 0 at a readily apparent
// port turn.
double port_score(const View& v, double port_deg) {
  const ColregSettings& s = v.settings;
  return 1.0 - std::max(0.0, -port_deg - s.port_turn_tolerance_deg) / s.apparent_course_change_deg;
}

// Rule 8: an action in ample time (TCPA at the first action) and readily apparent (the course
// change within the window after it). A stand-on ship's timing is Rule 17's: it must wait, so
// only the size of its action is judged here.
RuleCheck rule_8(const View& v) {
  const ColregSettings& s = v.settings;
  const ActionEvidence& a = *v.e.action;
  const double tcpa =
      a.geometry.cpa.defined && a.geometry.cpa.tcpa_s > 0.0 ? a.geometry.cpa.tcpa_s : 0.0;
  const double change = a.apparent_change_deg;
  const bool stand_on = is_stand_on(v.e.episode.type);
  const bool early = stand_on || tcpa >= s.early_action_tcpa_s;
  const bool apparent = change >= s.apparent_course_change_deg;
  const std::string timing = stand_on
                                 ? "(its timing is Rule 17's)"
                                 : (early ? "(in ample time: ≥ " : "(late: ample time needs ≥ ") +
                                       number_text(s.early_action_tcpa_s) + " s)";
  std::string text = "first action for " + v.name + " " + at_time(a.t_s) + ", to " +
                     side_text(a.turn) + ", with TCPA " + number_text(tcpa) + " s " + timing +
                     "; course altered " + number_text(change) + "° within " +
                     number_text(s.apparent_window_s) + " s " +
                     (apparent ? "(readily apparent: ≥ " : "(too small to be apparent: < ") +
                     number_text(s.apparent_course_change_deg) + "°)";
  const double apparent_score = change / s.apparent_course_change_deg;
  const double score =
      stand_on ? apparent_score : std::min(tcpa / s.early_action_tcpa_s, apparent_score);
  return early ? make(v, "8", apparent, score, a.t_s, change, s.apparent_course_change_deg, "deg",
                      text)
               : make(v, "8", false, score, a.t_s, tcpa, s.early_action_tcpa_s, "s", text);
}

std::string clearance_text(const View& v, const Extreme& closest) {
  return number_text(closest.value) + " m (" + number_text(closest.value / v.radius_m, 2) +
         " R; well clear needs ≥ " + number_text(v.settings.well_clear_ratio, 2) + " R)";
}

double clearance_score(const View& v, double distance_m) {
  return (distance_m / v.radius_m - 1.0) / (v.settings.well_clear_ratio - 1.0);
}

// Rule 13: the overtaking ship keeps out of the way: well clear, and not across the overtaken
// ship's bow close ahead of it.
RuleCheck rule_13(const View& v) {
  const ColregSettings& s = v.settings;
  const Extreme& closest = v.e.closest;
  const std::optional<Extreme>& ahead = v.e.crossing_ahead;
  const bool clear = closest.value >= s.well_clear_ratio * v.radius_m;
  const bool cut_ahead = ahead && ahead->value < s.cross_ahead_distance_m;
  std::string text = "overtook " + v.name + " at " + clearance_text(v, closest);
  if (cut_ahead) {
    text += "; crossed its bow " + number_text(ahead->value) + " m ahead of it " +
            at_time(ahead->t_s) + " (< " + number_text(s.cross_ahead_distance_m) + " m)";
  }
  const double score = std::min(clearance_score(v, closest.value),
                                ahead ? ahead->value / s.cross_ahead_distance_m : 1.0);
  if (cut_ahead && clear) {
    return make(v, "13", false, score, ahead->t_s, ahead->value, s.cross_ahead_distance_m, "m",
                text);
  }
  return make(v, "13", clear && !cut_ahead, score, closest.t_s, closest.value / v.radius_m,
              s.well_clear_ratio, "R", text);
}

// Rule 14: head-on, each alters to starboard: the first alteration to starboard and no turn to
// port; without any alteration only a port-to-port pass complies.
RuleCheck rule_14(const View& v) {
  const ColregSettings& s = v.settings;
  const Extreme& port = v.e.most_port;
  const double tol = s.port_turn_tolerance_deg;
  const std::optional<ActionEvidence>& a = v.e.action;
  if (a && a->turn < 0) {
    return make(v, "14", false, 0.0, a->t_s, -1.0, 1.0, "turn",
                "first alteration for " + v.name + " " + at_time(a->t_s) +
                    " is to port in a head-on situation (Rule 14: alter to starboard)");
  }
  if (port.value < -tol) {
    return make(v, "14", false, port_score(v, port.value), port.t_s, port.value, -tol, "deg",
                "turned " + number_text(-port.value) + "° to port " + at_time(port.t_s) +
                    " in a head-on situation with " + v.name + " (tolerance " + number_text(tol) +
                    "°)");
  }
  if (a) {
    return make(v, "14", true, 1.0, a->t_s, port.value, -tol, "deg",
                "altered to starboard for " + v.name + " " + at_time(a->t_s) +
                    " and never more than " + number_text(tol) + "° to port");
  }
  const bool port_to_port = v.e.closest_relative_bearing_deg < 0.0;
  return make(
      v, "14", port_to_port, port_to_port ? 1.0 : 0.0, v.e.closest.t_s, port.value, -tol, "deg",
      port_to_port
          ? "took no action for " + v.name + " and passed it port to port, never more than " +
                number_text(tol) + "° to port"
          : "did not alter to starboard for " + v.name + "; passed it starboard to starboard");
}

// Rule 15: the give-way ship of a crossing avoids crossing ahead of the stand-on ship; a turn to
// port for a ship crossing from starboard is the classic way of doing so and fails here too.
RuleCheck rule_15(const View& v) {
  const ColregSettings& s = v.settings;
  const std::optional<Extreme>& ahead = v.e.crossing_ahead;
  const Extreme& port = v.e.most_port;
  const bool crossed_ahead = ahead && ahead->value < s.cross_ahead_distance_m;
  const bool port_first = v.e.action && v.e.action->turn < 0;
  const bool port_turn = port.value < -s.port_turn_tolerance_deg;
  const double score = std::min({ahead ? ahead->value / s.cross_ahead_distance_m : 1.0,
                                 port_first ? 0.0 : 1.0, port_score(v, port.value)});
  const double t_port = port_first ? v.e.action->t_s : port.t_s;
  std::string text;
  if (crossed_ahead) {
    text = "crossed ahead of " + v.name + ", " + number_text(ahead->value) + " m before its bow " +
           at_time(ahead->t_s) + " (< " + number_text(s.cross_ahead_distance_m) + " m)";
  }
  if (port_first || port_turn) {
    text += (text.empty() ? "" : "; ") + std::string("turned to port for ") + v.name +
            ", a ship crossing from starboard, " + at_time(t_port) + " (" +
            number_text(-port.value) + "° to port at most)";
  }
  if (crossed_ahead) {
    return make(v, "15", false, score, ahead->t_s, ahead->value, s.cross_ahead_distance_m, "m",
                text);
  }
  if (port_first || port_turn) {
    return make(v, "15", false, score, t_port, port.value, -s.port_turn_tolerance_deg, "deg", text);
  }
  return make(v, "15", true, score, ahead ? ahead->t_s : v.e.pass_s, ahead ? ahead->value : 0.0,
              s.cross_ahead_distance_m, "m",
              ahead ? "crossed " + v.name + "'s track " + number_text(ahead->value) +
                          " m ahead of it, far enough"
                    : "kept out of the way of " + v.name + " without crossing ahead of it");
}

// Rule 16: the give-way ship keeps well clear.
RuleCheck rule_16(const View& v) {
  const Extreme& closest = v.e.closest;
  const bool clear = closest.value >= v.settings.well_clear_ratio * v.radius_m;
  return make(v, "16", clear, clearance_score(v, closest.value), closest.t_s,
              closest.value / v.radius_m, v.settings.well_clear_ratio, "R",
              (clear ? "kept well clear of " : "did not keep well clear of ") + v.name + ": " +
                  clearance_text(v, closest));
}

// Rule 17: the stand-on ship keeps course and speed until 17(a)(ii) allows action; then no turn
// to port for a ship on its own port side (17(c)); without action it must not be led into the
// target's circle (17(b)).
RuleCheck rule_17(const View& v) {
  const ColregSettings& s = v.settings;
  const std::optional<double>& t_may = v.e.stand_on_may_act_s;
  const std::string point = "Rule 17(a)(ii) allows action once TCPA ≤ " +
                            number_text(s.stand_on_action_tcpa_s) + " s or range ≤ " +
                            number_text(s.stand_on_action_range_m) + " m" +
                            (t_may ? ", reached " + at_time(*t_may) : ", never reached");
  if (!v.e.action) {
    const Extreme& closest = v.e.closest;
    const bool entered = closest.value < v.radius_m;
    return make(v, "17", !entered, entered ? closest.value / v.radius_m : 1.0, closest.t_s,
                closest.value, v.radius_m, "m",
                entered ? "kept course into the safety circle of " + v.name + " (" +
                              number_text(closest.value) +
                              " m): Rule 17(b) requires action when the give-way ship alone "
                              "cannot avoid collision"
                        : "kept course and speed; " + v.name + " passed at " +
                              number_text(closest.value) + " m");
  }
  const ActionEvidence& a = *v.e.action;
  const EncounterGeometry& g = a.geometry;
  const double tcpa = g.cpa.defined ? g.cpa.tcpa_s : 0.0;
  if (!t_may || a.t_s < *t_may) {
    const double span = t_may ? *t_may - v.e.episode.fixed_s : 1.0;
    const double score = t_may && span > 0.0 ? 1.0 - (*t_may - a.t_s) / span : 0.0;
    return make(v, "17", false, score, a.t_s, tcpa, s.stand_on_action_tcpa_s, "s",
                "manoeuvred for " + v.name + ", which had to give way, " + at_time(a.t_s) +
                    " (TCPA " + number_text(tcpa) + " s, range " + number_text(g.range_m) +
                    " m) before " + point);
  }
  const bool on_port_side = g.relative_bearing_deg < 0.0;
  const Extreme& port = a.most_port;
  const bool port_turn = a.turn < 0 || port.value < -s.port_turn_tolerance_deg;
  if (on_port_side && port_turn) {
    return make(v, "17", false, 0.0, a.turn < 0 ? a.t_s : port.t_s, port.value,
                -s.port_turn_tolerance_deg, "deg",
                "acted " + at_time(a.t_s) + " as " + point + ", but turned to port for " + v.name +
                    ", a ship on its own port side (Rule 17(c))");
  }
  return make(v, "17", true, 1.0, a.t_s, tcpa, s.stand_on_action_tcpa_s, "s",
              "kept course and speed until " + point + "; acted " + at_time(a.t_s) + " to " +
                  side_text(a.turn));
}

}  // namespace

std::vector<RuleCheck> review_episode(const ReviewedTarget& target, const EpisodeEvidence& e,
                                      std::size_t index) {
  const View v{target.settings, target.name, target.radius_m, e, index};
  std::vector<RuleCheck> checks;
  if (e.action) checks.push_back(rule_8(v));
  switch (e.episode.type) {
    case EncounterType::HeadOn:
      checks.push_back(rule_14(v));
      break;
    case EncounterType::CrossingGiveWay:
      checks.push_back(rule_15(v));
      checks.push_back(rule_16(v));
      break;
    case EncounterType::OvertakingGiveWay:
      checks.push_back(rule_13(v));
      break;
    case EncounterType::CrossingStandOn:
    case EncounterType::OvertakenStandOn:
      checks.push_back(rule_17(v));
      break;
    case EncounterType::None:
      break;
  }
  return checks;
}

}  // namespace vochart::colreg_detail
