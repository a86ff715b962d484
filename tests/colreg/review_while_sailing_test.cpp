// The COLREG review is worked out while a run is sailed, so what a run records does not change
// it: a run that records no instant (a sweep's) gets the encounters and verdicts of one that
// records every instant, and of the review of its recorded instants afterwards.

#include <catch2/catch.hpp>

#include "support/generated_encounters.hpp"
#include "vochart/sim/colreg_review.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;

namespace {

void check_same_episodes(const TargetColreg& a, const TargetColreg& b) {
  REQUIRE(a.episodes.size() == b.episodes.size());
  for (std::size_t e = 0; e < a.episodes.size(); ++e) {
    CHECK(a.episodes[e].type == b.episodes[e].type);
    CHECK(a.episodes[e].fixed_s == b.episodes[e].fixed_s);
    CHECK(a.episodes[e].passed_s == b.episodes[e].passed_s);
    CHECK(a.episodes[e].end_s == b.episodes[e].end_s);
  }
  CHECK(a.first_action.has_value() == b.first_action.has_value());
  if (a.first_action && b.first_action) {
    CHECK(a.first_action->t_s == b.first_action->t_s);
    CHECK(a.first_action->turn == b.first_action->turn);
  }
}

// Every field of every check, exactly.
void check_same_review(const ColregRecord& a, const ColregRecord& b) {
  REQUIRE(a.targets.size() == b.targets.size());
  for (std::size_t i = 0; i < a.targets.size(); ++i) {
    INFO("target " << i);
    check_same_episodes(a.targets[i], b.targets[i]);
    REQUIRE(a.targets[i].checks.size() == b.targets[i].checks.size());
    for (std::size_t c = 0; c < a.targets[i].checks.size(); ++c) {
      const RuleCheck& x = a.targets[i].checks[c];
      const RuleCheck& y = b.targets[i].checks[c];
      INFO("rule " << x.rule << ": " << x.text);
      CHECK(x.rule == y.rule);
      CHECK(x.pass == y.pass);
      CHECK(x.score == y.score);
      CHECK(x.t_s == y.t_s);
      CHECK(x.value == y.value);
      CHECK(x.text == y.text);
      CHECK(x.episode == y.episode);
    }
  }
}

std::vector<Event> encounter_events(const SimResult& r) {
  std::vector<Event> out;
  for (const Event& e : r.events) {
    if (e.kind == EventKind::EncounterFixed || e.kind == EventKind::EncounterPassed)
      out.push_back(e);
  }
  return out;
}

// Generated encounters of every type and mixed ones, under both policies.
std::vector<Scenario> scenarios() {
  std::vector<Scenario> out;
  for (const GeneratedScenario& g : test::generated_encounters()) {
    for (const PolicyKind policy : {PolicyKind::NearestCurrent, PolicyKind::Colreg}) {
      Scenario s = g.scenario;
      s.avoidance.policy = policy;
      out.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace

TEST_CASE("a run that records no instant gets the review of one that records every instant",
          "[colreg][review][sweep]") {
  std::size_t checks = 0, failures = 0;
  for (const Scenario& s : scenarios()) {
    INFO(s.name << " under " << (s.avoidance.policy == PolicyKind::Colreg ? "colreg" : "paper"));
    const SimResult full = simulate(s);
    SimOptions none;
    none.record_instants = false;
    const SimResult bare = simulate(s, none);
    CHECK(bare.instants.empty());
    CHECK(bare.events.empty());
    CHECK(bare.end_s() == full.end_s());
    check_same_review(bare.colreg, full.colreg);
    for (const TargetColreg& t : bare.colreg.targets) CHECK(t.held.empty());
    SimOptions sparse;
    sparse.record_interval_s = 10.0;
    const SimResult some = simulate(s, sparse);
    check_same_review(some.colreg, full.colreg);
    for (const TargetColreg& t : some.colreg.targets) CHECK(t.held.size() == some.instants.size());
    // The encounter events come from every control instant, whatever is recorded.
    const std::vector<Event> a = encounter_events(some), b = encounter_events(full);
    REQUIRE(a.size() == b.size());
    for (std::size_t e = 0; e < a.size(); ++e) {
      CHECK(a[e].t_s == b[e].t_s);
      CHECK(a[e].kind == b[e].kind);
      CHECK(a[e].target == b[e].target);
      CHECK(a[e].value == b[e].value);
    }
    checks += full.colreg.checks();
    failures += full.colreg.failures();
  }
  // The set exercises the review: rules judged, passed and failed.
  CHECK(checks > 20);
  CHECK(failures > 0);
  CHECK(failures < checks);
}

TEST_CASE("the review while sailing equals the review of the recorded instants afterwards",
          "[colreg][review]") {
  for (const Scenario& s : scenarios()) {
    INFO(s.name << " under " << (s.avoidance.policy == PolicyKind::Colreg ? "colreg" : "paper"));
    const SimResult sailed = simulate(s);
    // Afterwards: the recorded instants, the actions where the ActionFor events put them, and
    // the instants' ranges only (not the integration steps between them).
    SimResult recorded = sailed;
    recorded.colreg = {};
    std::erase_if(recorded.events, [](const Event& e) {
      return e.kind == EventKind::EncounterFixed || e.kind == EventKind::EncounterPassed;
    });
    derive_colreg(recorded);
    REQUIRE(recorded.colreg.targets.size() == sailed.colreg.targets.size());
    CHECK(encounter_events(recorded).size() == encounter_events(sailed).size());
    for (std::size_t i = 0; i < sailed.colreg.targets.size(); ++i) {
      const TargetColreg& a = sailed.colreg.targets[i];
      const TargetColreg& b = recorded.colreg.targets[i];
      check_same_episodes(a, b);
      CHECK(a.held == b.held);
      REQUIRE(a.checks.size() == b.checks.size());
      for (std::size_t c = 0; c < a.checks.size(); ++c) {
        INFO("rule " << a.checks[c].rule << ": " << a.checks[c].text);
        CHECK(a.checks[c].rule == b.checks[c].rule);
        CHECK(a.checks[c].pass == b.checks[c].pass);
        // A distance from the integration steps is at most one control interval's closing
        // below the instants' (both ships at most 2·15 m/s apart per second).
        if (a.checks[c].unit == "R" || a.checks[c].unit == "m") {
          CHECK(a.checks[c].value <= b.checks[c].value + 1e-9);
          CHECK(b.checks[c].value - a.checks[c].value <=
                30.0 * s.control_period_s /
                    (a.checks[c].unit == "R" ? s.targets[i].radius_m : 1.0));
        } else {
          CHECK(a.checks[c].value == b.checks[c].value);
        }
      }
    }
  }
}
