// The COLREG-aware policy over generated encounters of every type and mixed ones: the
// properties it is built for, checked on the recorded runs with oracles independent of the
// policy (distances from the simulator, turns from the headings, Rule 17's point recomputed from
// the recorded geometry) and with the compliance review.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "support/generated_encounters.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/core/units.hpp"
#include "vochart/sim/colreg_review.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;

namespace {

// Long enough after the last CPA for the own ship to regain its route.
constexpr double kReturnTimeS = 1500.0;

struct PolicyRun {
  GeneratedScenario generated;
  SimResult result;
};

const std::vector<PolicyRun>& colreg_runs() {
  static const std::vector<PolicyRun> runs = [] {
    std::vector<PolicyRun> out;
    test::GeneratedSetOptions options;
    options.per_type = 2;
    options.mixed = 3;
    for (GeneratedScenario& g : test::generated_encounters(options)) {
      g.scenario.avoidance.policy = PolicyKind::Colreg;
      g.scenario.duration_s += kReturnTimeS;
      SimResult r = simulate(g.scenario);
      out.push_back({std::move(g), std::move(r)});
    }
    return out;
  }();
  return runs;
}

const RuleCheck* find_check(const TargetColreg& tc, const std::string& rule) {
  for (const RuleCheck& c : tc.checks) {
    if (c.rule == rule) return &c;
  }
  return nullptr;
}

// The first action_for event of a target, as (instant index, turn: +1 starboard).
std::optional<std::pair<std::size_t, int>> first_action(const SimResult& r, std::size_t target) {
  for (const Event& e : r.events) {
    if (e.kind != EventKind::ActionFor || e.target != target) continue;
    const std::size_t k = r.instant_at(e.t_s);
    return std::make_pair(k, wrap_180(e.value - r.instants[k].own.course_deg) >= 0.0 ? 1 : -1);
  }
  return std::nullopt;
}

// Rule 17(a)(ii)'s point recomputed from the recorded instants: the first instant from the fix
// with TCPA ≤ stand_on_action_tcpa_s or range ≤ stand_on_action_range_m (the targets of the
// generator never manoeuvre, so the give-way ship is never acting).
std::optional<std::size_t> stand_on_point(const SimResult& r, std::size_t i,
                                          const EncounterEpisode& e) {
  const ColregSettings& s = r.scenario.colreg;
  for (std::size_t k = r.instant_at(e.fixed_s); k <= r.instant_at(e.end_s); ++k) {
    const Instant& in = r.instants[k];
    const Eigen::Vector2d p = in.targets[i].position_m - Eigen::Vector2d(in.own.x_m, in.own.y_m);
    const Eigen::Vector2d vr = velocity_vector(r.scenario.own_ship.speed_mps, in.own.course_deg) -
                               in.targets[i].velocity_mps;
    const double tcpa = p.dot(vr) / vr.squaredNorm();
    if ((tcpa > 0.0 && tcpa <= s.stand_on_action_tcpa_s) || p.norm() <= s.stand_on_action_range_m)
      return k;
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("the colreg policy keeps every generated target at least 1.1 R away",
          "[sim][colreg-policy][generated]") {
  for (const PolicyRun& run : colreg_runs()) {
    const SimResult& r = run.result;
    INFO(r.scenario.name);
    CHECK(r.verdict.pass());
    for (std::size_t i = 0; i < r.outcomes.size(); ++i) {
      INFO(r.scenario.targets[i].name);
      CHECK_FALSE(r.outcomes[i].violated);
      CHECK(r.outcomes[i].min_distance_m >= 1.1 * r.outcomes[i].radius_m);
    }
  }
}

TEST_CASE(
    "the colreg policy alters to starboard first for head-on and give-way crossers and passes "
    "rules 14, 15 and 16",
    "[sim][colreg-policy][generated]") {
  std::size_t judged = 0, acted = 0;
  for (const PolicyRun& run : colreg_runs()) {
    const SimResult& r = run.result;
    for (std::size_t i = 0; i < r.colreg.targets.size(); ++i) {
      const TargetColreg& tc = r.colreg.targets[i];
      const EncounterType type = tc.encounter();
      if (type != EncounterType::HeadOn && type != EncounterType::CrossingGiveWay) continue;
      INFO(r.scenario.name << " " << r.scenario.targets[i].name << " " << encounter_name(type));
      ++judged;
      if (const auto action = first_action(r, i)) {
        ++acted;
        CHECK(action->second == 1);
      }
      for (const char* rule : {"14", "15", "16"}) {
        if (const RuleCheck* c = find_check(tc, rule)) {
          INFO("rule " << rule << ": " << c->text);
          CHECK(c->pass);
        }
      }
      CHECK(find_check(tc, type == EncounterType::HeadOn ? "14" : "15") != nullptr);
    }
  }
  CHECK(judged >= 4);  // two of each type in the single-target set, more in the mixed ones
  CHECK(acted >= 4);   // generated on collision courses: every one needs an action
}

TEST_CASE("the colreg policy does not manoeuvre for a stand-on target before Rule 17 allows it",
          "[sim][colreg-policy][generated]") {
  std::size_t judged = 0;
  for (const PolicyRun& run : colreg_runs()) {
    const SimResult& r = run.result;
    for (std::size_t i = 0; i < r.colreg.targets.size(); ++i) {
      const TargetColreg& tc = r.colreg.targets[i];
      if (!is_stand_on(tc.encounter())) continue;
      INFO(r.scenario.name << " " << r.scenario.targets[i].name << " "
                           << encounter_name(tc.encounter()));
      ++judged;
      const std::optional<std::size_t> point = stand_on_point(r, i, tc.episodes.front());
      if (const auto action = first_action(r, i)) {
        REQUIRE(point.has_value());
        CHECK(action->first >= *point);
      }
      const RuleCheck* c = find_check(tc, "17");
      REQUIRE(c != nullptr);
      INFO(c->text);
      CHECK(c->pass);
    }
  }
  CHECK(judged >= 4);
}

TEST_CASE("the colreg policy's alterations are readily apparent (Rule 8)",
          "[sim][colreg-policy][generated]") {
  for (const PolicyRun& run : colreg_runs()) {
    const SimResult& r = run.result;
    for (std::size_t i = 0; i < r.colreg.targets.size(); ++i) {
      if (const RuleCheck* c = find_check(r.colreg.targets[i], "8")) {
        INFO(r.scenario.name << " " << r.scenario.targets[i].name << ": " << c->text);
        CHECK(c->pass);
      }
    }
  }
}

TEST_CASE("the colreg policy ends within 0.1 NM of its route once every target is passed",
          "[sim][colreg-policy][generated][route]") {
  const double within_m = 0.1 * kMetresPerNauticalMile;
  for (const PolicyRun& run : colreg_runs()) {
    const SimResult& r = run.result;
    INFO(r.scenario.name);
    CHECK(r.route.max_cross_track_m > 100.0);  // it did leave the route to avoid
    // The last instant an encounter the own ship acted in was held (one it stood on throughout
    // never took it off the route), from the recorded episodes and action events.
    std::size_t k_over = 0;
    for (std::size_t i = 0; i < r.colreg.targets.size(); ++i) {
      for (const EncounterEpisode& e : r.colreg.targets[i].episodes) {
        const bool acted = std::any_of(r.events.begin(), r.events.end(), [&](const Event& ev) {
          return ev.kind == EventKind::ActionFor && ev.target == i && ev.t_s >= e.fixed_s &&
                 ev.t_s <= e.end_s;
        });
        if (acted) k_over = std::max(k_over, r.instant_at(e.end_s));
      }
    }
    INFO("last encounter acted in held until " << r.instants[k_over].t_s << " s");
    // The run leaves time enough: more than a straight run at the route from where the own ship
    // was then, so that a failure below is the guidance's, not the duration's.
    const double left_s = r.instants.back().t_s - r.instants[k_over].t_s;
    REQUIRE(left_s * r.scenario.own_ship.speed_mps >
            std::abs(r.instants[k_over].cross_track_m) + within_m);
    CHECK(std::abs(r.route.final_cross_track_m) <= within_m);
    CHECK(std::abs(r.instants.back().cross_track_m - r.route.final_cross_track_m) < 1e-9);
  }
}

TEST_CASE("every colreg decision that acts for a target records the rule that bound the course",
          "[sim][colreg-policy][generated]") {
  for (const PolicyRun& run : colreg_runs()) {
    const SimResult& r = run.result;
    for (const Instant& in : r.instants) {
      if (in.decision.acting_for.empty()) continue;
      INFO(r.scenario.name << " at " << in.t_s << " s");
      CHECK(in.decision.rule != BindingRule::None);
    }
  }
}

TEST_CASE(
    "the colreg policy turns back once its last encounter is past its CPA and opening, without "
    "waiting for the range to reach 1 NM, and meets a ship it overtook no more",
    "[sim][colreg-policy][generated][route]") {
  std::size_t judged = 0, before_range = 0;
  for (const PolicyRun& run : colreg_runs()) {
    const SimResult& r = run.result;
    if (r.scenario.targets.size() != 1) continue;  // one encounter: its end is the manoeuvre's
    const TargetColreg& tc = r.colreg.targets[0];
    if (tc.episodes.empty() || !tc.episodes.front().passed_s || !first_action(r, 0)) continue;
    INFO(r.scenario.name << " " << encounter_name(tc.encounter()));
    ++judged;
    if (tc.encounter() == EncounterType::OvertakingGiveWay) CHECK(tc.episodes.size() == 1);
    // The return: the first decision after the CPA bound by no rule of the encounter (recorded
    // rule "safety": the route, or a cone kept clear of on the way back).
    const double cpa_s = *tc.episodes.front().passed_s;
    std::optional<std::size_t> k_return;
    for (std::size_t k = r.instant_at(cpa_s); k < r.instants.size(); ++k) {
      if (r.instants[k].decision.rule == BindingRule::Safety) {
        k_return = k;
        break;
      }
    }
    REQUIRE(k_return.has_value());
    const Instant& in = r.instants[*k_return];
    CHECK(in.t_s - cpa_s <= r.scenario.colreg.passed_hold_s + 1.0);
    const Eigen::Vector2d to_target =
        in.targets[0].position_m - Eigen::Vector2d(in.own.x_m, in.own.y_m);
    before_range += to_target.norm() < r.scenario.colreg.risk_dcpa_m;
  }
  CHECK(judged >= 6);
  CHECK(before_range >= 1);  // the old end of the manoeuvre, at 1 NM, would have come later
}
