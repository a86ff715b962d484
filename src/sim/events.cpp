#include "vochart/sim/events.hpp"

#include <algorithm>

#include "episode_spans.hpp"
#include "vochart/core/angles.hpp"

namespace vochart {

namespace {

using sim_detail::Span;
using sim_detail::Spans;

// What one pass over the recorded instants finds, for the events made from it after.
struct Episodes {
  Spans manoeuvres, no_admissible;
  std::vector<Spans> conflicts, actions;
  std::vector<std::vector<std::size_t>> cpas;  // the instants where each target's TCPA turned ≤ 0

  Episodes(std::size_t targets, double gap_s)
      : manoeuvres(gap_s),
        no_admissible(gap_s),
        conflicts(targets, Spans(gap_s)),
        actions(targets, Spans(gap_s)),
        cpas(targets) {}
};

// One pass, not one per flag and target: a 75-minute run records 45 000 instants, each with its
// own decision on the heap.
Episodes find_episodes(const SimResult& r) {
  const std::size_t targets = r.scenario.targets.size();
  const double gap = r.scenario.episode_gap_s;
  Episodes e(targets, gap);
  std::vector<std::optional<double>> last_cpa_s(targets);
  for (std::size_t k = 0; k < r.instants.size(); ++k) {
    const Instant& in = r.instants[k];
    const Decision& d = in.decision;
    if (d.acting) e.manoeuvres.add(k, in.t_s);
    if (d.admissible_empty) e.no_admissible.add(k, in.t_s);
    for (std::size_t i = 0; i < targets; ++i) {
      if (d.targets[i].conflict) e.conflicts[i].add(k, in.t_s);
      if (d.acts_for(i)) e.actions[i].add(k, in.t_s);
      if (k == 0) continue;
      const ClosestApproach& before = r.instants[k - 1].decision.targets[i].cpa;
      const ClosestApproach& now = d.targets[i].cpa;
      if (!(before.defined && now.defined && before.tcpa_s > 0.0 && now.tcpa_s <= 0.0)) continue;
      if (last_cpa_s[i] && in.t_s - *last_cpa_s[i] <= gap) continue;
      e.cpas[i].push_back(k);
      last_cpa_s[i] = in.t_s;
    }
  }
  return e;
}

void add_span_events(SimResult& r, const std::vector<Span>& spans, EventKind start, EventKind end,
                     std::optional<std::size_t> target) {
  for (const Span& s : spans) {
    r.events.push_back({r.instants[s.first].t_s, start, target, 0.0});
    // A span still open at the end of the run has no end event.
    if (s.last + 1 < r.instants.size()) {
      r.events.push_back({r.instants[s.last + 1].t_s, end, target, 0.0});
    }
  }
}

void derive_manoeuvres(SimResult& r, const std::vector<Span>& spans) {
  for (const Span& s : spans) {
    const Decision& first = r.instants[s.first].decision;
    ManoeuvreEpisode ep;
    ep.start_s = r.instants[s.first].t_s;
    ep.end_s = r.instants[s.last].t_s;
    ep.course_start_deg = first.course_deg;
    ep.course_end_deg = r.instants[std::min(s.last + 1, r.instants.size() - 1)].decision.course_deg;
    ep.turn = wrap_180(first.demanded_course_deg - first.course_deg) >= 0.0 ? 1 : -1;
    ep.causes = first.acting_for;
    r.events.push_back(
        {ep.start_s, EventKind::ManoeuvreStart, std::nullopt, first.demanded_course_deg});
    if (s.last + 1 < r.instants.size()) {
      r.events.push_back(
          {r.instants[s.last + 1].t_s, EventKind::ManoeuvreEnd, std::nullopt, ep.course_end_deg});
    }
    r.manoeuvres.push_back(std::move(ep));
  }
}

void derive_target_events(SimResult& r, std::size_t i, const Episodes& e) {
  const Scenario& sc = r.scenario;
  const double gap = sc.episode_gap_s;
  add_span_events(r, e.conflicts[i].spans(), EventKind::ConflictStart, EventKind::ConflictEnd, i);
  // Violations from the integration-step spans the simulator recorded, merged across short gaps.
  const std::vector<ViolationSpan>& spans = r.outcomes[i].violations;
  for (std::size_t s = 0; s < spans.size();) {
    std::size_t last = s;
    while (last + 1 < spans.size() && spans[last + 1].start_s - spans[last].end_s <= gap) ++last;
    r.events.push_back({spans[s].start_s, EventKind::ViolationStart, i, 0.0});
    if (spans[last].end_s < r.end_s()) {
      r.events.push_back({spans[last].end_s + sc.step_s, EventKind::ViolationEnd, i, 0.0});
    }
    s = last + 1;
  }
  for (const Span& s : e.actions[i].spans()) {
    r.events.push_back({r.instants[s.first].t_s, EventKind::ActionFor, i,
                        r.instants[s.first].decision.demanded_course_deg});
  }
  for (std::size_t k : e.cpas[i]) {
    const double t = r.instants[k].t_s;
    const double range = r.instants[k].decision.targets[i].range_m;
    r.events.push_back({t, EventKind::Cpa, i, range});
    if (!r.outcomes[i].cpa_time_s) {
      r.outcomes[i].cpa_time_s = t;
      r.outcomes[i].cpa_distance_m = range;
    }
  }
}

}  // namespace

const char* event_kind_name(EventKind kind) {
  switch (kind) {
    case EventKind::ManoeuvreStart:
      return "manoeuvre_start";
    case EventKind::ManoeuvreEnd:
      return "manoeuvre_end";
    case EventKind::ActionFor:
      return "action_for";
    case EventKind::ConflictStart:
      return "conflict_start";
    case EventKind::ConflictEnd:
      return "conflict_end";
    case EventKind::Cpa:
      return "cpa";
    case EventKind::ViolationStart:
      return "violation_start";
    case EventKind::ViolationEnd:
      return "violation_end";
    case EventKind::NoAdmissibleStart:
      return "no_admissible_start";
    case EventKind::NoAdmissibleEnd:
      return "no_admissible_end";
    case EventKind::NumericalFailure:
      return "numerical_failure";
    case EventKind::EncounterFixed:
      return "encounter";
    case EventKind::EncounterPassed:
      return "encounter_passed";
  }
  return "unknown";
}

void derive_events(SimResult& r) {
  if (r.instants.empty()) return;
  const Episodes e = find_episodes(r);
  derive_manoeuvres(r, e.manoeuvres.spans());
  for (std::size_t i = 0; i < r.scenario.targets.size(); ++i) derive_target_events(r, i, e);
  add_span_events(r, e.no_admissible.spans(), EventKind::NoAdmissibleStart,
                  EventKind::NoAdmissibleEnd, std::nullopt);
  if (r.verdict.numerical_failure) {
    r.events.push_back(
        {r.verdict.numerical_failure->t_s, EventKind::NumericalFailure, std::nullopt, 0.0});
  }
  std::stable_sort(r.events.begin(), r.events.end(),
                   [](const Event& a, const Event& b) { return a.t_s < b.t_s; });
}

}  // namespace vochart
