#include "vochart/report/narrative.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "vochart/core/angles.hpp"

namespace vochart::report {

namespace {

const std::string& name_of(const SimResult& r, std::size_t target) {
  return r.scenario.targets[target].name;
}

std::string names(const SimResult& r, const std::vector<std::size_t>& targets) {
  std::string out;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (i > 0) out += i + 1 == targets.size() ? " and " : ", ";
    out += name_of(r, targets[i]);
  }
  return out;
}

// The closest distance to a target by time t: the least of its CPAs passed so far (the run's
// closest may come later, when the own ship closes it again on the way back to its route).
std::optional<double> closest_by(const SimResult& r, std::size_t target, double t_s) {
  std::optional<double> closest;
  for (const Event& e : r.events) {
    if (e.kind == EventKind::Cpa && e.target == target && e.t_s <= t_s)
      closest = std::min(closest.value_or(e.value), e.value);
  }
  return closest;
}

std::string closest_list(const SimResult& r) {
  std::string out;
  for (std::size_t i = 0; i < r.outcomes.size(); ++i) {
    out += fmt::format("{}{} {:.0f} m", i == 0 ? "" : ", ", name_of(r, i),
                       r.outcomes[i].min_distance_m);
  }
  return out;
}

}  // namespace

std::string course_text(double course_deg) {
  const double c = std::round(wrap_360(course_deg) * 10.0) / 10.0;
  return fmt::format("{:05.1f}°", c >= 360.0 ? 0.0 : c);
}

std::string keyframe_caption(const SimResult& r, const KeyFrame& k) {
  const Instant& in = r.instants[k.instant];
  std::string head = fmt::format("({}) t = {}: ", k.label, time_text(k.t_s));
  const std::vector<std::size_t>& acting = in.decision.acting_for;
  const std::string acting_text =
      acting.empty() ? "" : fmt::format("; acting for {}", names(r, acting));

  const std::string target = k.target ? name_of(r, *k.target) : "";
  const std::string start_text = fmt::format(
      "the ships start on their given courses and speeds; own ship {} at {:.1f} kn",
      course_text(in.own.course_deg), r.scenario.own_ship.speed_mps / (1852.0 / 3600.0));
  const auto first_action = [&] {
    const ManoeuvreEpisode& m = r.manoeuvres.front();
    const Decision& d = r.instants[r.instant_at(m.start_s)].decision;
    return fmt::format("alter course to {} for {} (ψd {})", m.turn > 0 ? "starboard" : "port",
                       m.causes.empty() ? target : names(r, m.causes),
                       course_text(d.demanded_course_deg));
  };
  switch (k.kind) {
    case KeyFrameKind::Start:
      return head + start_text;
    case KeyFrameKind::StartActing:
      if (r.manoeuvres.empty()) break;
      return head + start_text +
             (r.manoeuvres.front().start_s <= k.t_s
                  ? "; the own ship starts at once to "
                  : fmt::format("; from t = {} the own ship starts to ",
                                time_text(r.manoeuvres.front().start_s))) +
             first_action();
    case KeyFrameKind::FirstAction:
      if (r.manoeuvres.empty()) break;
      return head + "the own ship starts to " + first_action();
    case KeyFrameKind::ClearOfFirst: {
      std::string text = head + "the own ship is clear of " + target;
      if (k.target) {
        const double passed = in.decision.targets[*k.target].range_m;
        text +=
            fmt::format(" (closest {:.0f} m)", closest_by(r, *k.target, k.t_s).value_or(passed));
      }
      return text + (acting.empty() ? "" : fmt::format(" and still acts for {}", names(r, acting)));
    }
    case KeyFrameKind::ActionFor:
      return head +
             fmt::format("{} now binds the own ship's course (ψd {})", target,
                         course_text(in.decision.demanded_course_deg)) +
             acting_text;
    case KeyFrameKind::ClosestApproach:
      if (!k.target) break;
      return head +
             fmt::format("closest approach of {}, {:.0f} m ({:.2f} R)", target,
                         r.outcomes[*k.target].min_distance_m,
                         r.outcomes[*k.target].closest_ratio) +
             (r.manoeuvres.empty() ? "; the own ship never had to act" : acting_text);
    case KeyFrameKind::EncounterBegins:
      for (const Event& e : r.events) {
        if (e.kind != EventKind::EncounterFixed || e.target != k.target ||
            r.instant_at(e.t_s) != k.instant)
          continue;
        return fmt::format("{}risk of collision with {} begins: {}, {:.0f} m off{}", head, target,
                           encounter_name(e.encounter), e.value, acting_text);
      }
      break;
    case KeyFrameKind::AllClear:
      return head + "the own ship is clear of all targets; closest " + closest_list(r);
    case KeyFrameKind::EndOfRun:
      return head + "end of the run; closest " + closest_list(r) + acting_text;
    case KeyFrameKind::Explicit:
    case KeyFrameKind::Replay:
      break;
  }
  return head +
         fmt::format("own ship on {}, ψd {}", course_text(in.own.course_deg),
                     course_text(in.decision.demanded_course_deg)) +
         acting_text;
}

std::vector<TimelineEntry> timeline(const SimResult& r) {
  std::vector<TimelineEntry> out;
  for (const Event& e : r.events) {
    const std::string target = e.target ? name_of(r, *e.target) : "";
    std::string text;
    switch (e.kind) {
      case EventKind::ManoeuvreStart:
        text = fmt::format("the own ship starts to alter course (ψd {})", course_text(e.value));
        for (const ManoeuvreEpisode& m : r.manoeuvres) {
          if (m.start_s == e.t_s) {
            text = fmt::format("the own ship starts to alter course to {} (ψd {})",
                               m.turn > 0 ? "starboard" : "port", course_text(e.value));
          }
        }
        break;
      case EventKind::ActionFor:
        text = fmt::format("acts for {} (ψd {})", target, course_text(e.value));
        break;
      case EventKind::ManoeuvreEnd:
        text = fmt::format("steadies on {}", course_text(e.value));
        break;
      case EventKind::ConflictStart:
        text = target + " on a collision course (own velocity inside its VO)";
        break;
      case EventKind::ConflictEnd:
        text = target + " no longer on a collision course";
        break;
      case EventKind::Cpa:
        text = fmt::format("passes {} at its CPA, {:.0f} m", target, e.value);
        break;
      case EventKind::ViolationStart:
        text = fmt::format("inside the safety circle of {} (R = {:.0f} m)", target,
                           r.scenario.targets[*e.target].radius_m);
        break;
      case EventKind::ViolationEnd:
        text = "leaves the safety circle of " + target;
        break;
      case EventKind::NoAdmissibleStart:
        text = "no admissible course: steers for the largest least DCPA";
        break;
      case EventKind::NoAdmissibleEnd:
        text = "an admissible course exists again";
        break;
      case EventKind::NumericalFailure:
        text = "numerical failure: " + (r.verdict.numerical_failure
                                            ? r.verdict.numerical_failure->what
                                            : std::string("the state ran away"));
        break;
      case EventKind::EncounterFixed:
        text = fmt::format("risk of collision with {}: {} ({:.0f} m)", target,
                           encounter_name(e.encounter), e.value);
        break;
      case EventKind::EncounterPassed:
        text = fmt::format("{} passed ({}, {:.0f} m at its CPA)", target,
                           encounter_name(e.encounter), e.value);
        break;
    }
    out.push_back({e.t_s, event_kind_name(e.kind), std::move(text)});
  }
  return out;
}

std::string verdict_text(const SimResult& r) {
  const Verdict& v = r.verdict;
  std::string text = verdict_status_name(v.status);
  if (v.numerical_failure) {
    return text + fmt::format(": the run stopped at {}: {}; nothing was certified",
                              time_text(v.numerical_failure->t_s), v.numerical_failure->what);
  }
  if (!v.tightest) return text + ": no targets";
  const std::size_t closest = *v.tightest;
  const std::string closest_text =
      fmt::format("closest {} {:.0f} m (R {:.0f} m)", name_of(r, closest),
                  r.outcomes[closest].min_distance_m, r.outcomes[closest].radius_m);
  if (v.pass()) return text + ": every target passed outside its safety circle; " + closest_text;
  text += ": ";
  if (!v.violated.empty()) text += "inside the safety circle of " + names(r, v.violated) + "; ";
  if (v.no_admissible_s > 0.0)
    text += "no admissible course for " + time_text(v.no_admissible_s) + "; ";
  return text + closest_text;
}

}  // namespace vochart::report
