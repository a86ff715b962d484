// The COLREG-aware policy, decision by decision, on constructed encounters: the side it turns
// to, the size of the alteration, the rule it records, standing on, holding its course under
// noise (where the paper's policy follows the cone edge), and the route it steers back to.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <set>

#include "vochart/avoidance/policy.hpp"
#include "vochart/avoidance/route.hpp"
#include "vochart/core/angles.hpp"

using namespace vochart;

namespace {

constexpr double kSpeedMps = 6.0;

AvoidanceSettings colreg_settings() {
  AvoidanceSettings s;
  s.policy = PolicyKind::Colreg;
  return s;
}

// A target placed so that both ships reach the point `ahead_m` north of the own ship at once.
TargetView collision_course(double course_deg, double ahead_m, double speed_mps = kSpeedMps) {
  const double t_s = ahead_m / kSpeedMps;
  const Eigen::Vector2d meet(ahead_m, 0.0);
  TargetView t;
  t.velocity_mps = velocity_vector(speed_mps, course_deg);
  t.position_m = meet - t.velocity_mps * t_s;
  t.radius_m = 500.0;
  t.course_deg = course_deg;
  return t;
}

OwnView own_at(const Eigen::Vector2d& p, double course_deg) {
  return {p, course_deg, kSpeedMps, course_deg};
}

}  // namespace

TEST_CASE("the colreg policy is found by its name and listed", "[avoidance][colreg-policy]") {
  CHECK(find_policy("colreg") == PolicyKind::Colreg);
  CHECK(policy_name(PolicyKind::Colreg) == "colreg");
  CHECK(policy_names() == std::vector<std::string>{"nearest-current", "colreg"});
}

TEST_CASE(
    "for a head-on ship and a crosser from starboard the colreg policy alters to starboard by "
    "at least the minimum alteration and records the rule",
    "[avoidance][colreg-policy]") {
  struct Case {
    double target_course_deg;
    BindingRule rule;  // of the target's own constraints
  };
  for (const Case& c : {Case{180.0, BindingRule::Rule14}, Case{270.0, BindingRule::Rule15},
                        Case{240.0, BindingRule::Rule15}, Case{300.0, BindingRule::Rule15}}) {
    INFO("target course " << c.target_course_deg);
    const std::unique_ptr<Policy> policy = make_policy(colreg_settings(), PolicySetup(0.0));
    const std::vector<TargetView> targets{collision_course(c.target_course_deg, 4000.0)};
    const Decision d = policy->decide(0.0, own_at({0.0, 0.0}, 0.0), targets);
    const double alteration = wrap_180(d.demanded_course_deg - 0.0);
    CHECK(alteration >= colreg_settings().min_alteration_deg - 1e-9);
    CHECK(d.acting);
    CHECK(d.acting_for == std::vector<std::size_t>{0});
    CHECK((d.rule == c.rule || d.rule == BindingRule::Rule8));
    // The oracle: the demanded course passes the target with it on the own port side (behind a
    // crosser, port to port head-on) and outside the planning radius.
    const Eigen::Vector2d p = targets[0].position_m;
    const Eigen::Vector2d vr =
        velocity_vector(kSpeedMps, d.demanded_course_deg) - targets[0].velocity_mps;
    const double side = p.x() * vr.y() - p.y() * vr.x();  // > 0: vr to starboard of the sight line
    CHECK(side > 0.0);
    const ClosestApproach cpa = closest_approach(p, vr);
    CHECK(cpa.dcpa_m >= 500.0 * (1.0 + colreg_settings().clearance_buffer) - 1e-6);
  }
}

TEST_CASE("the colreg policy stands on for a crosser from port until Rule 17(a)(ii)'s point",
          "[avoidance][colreg-policy]") {
  const AvoidanceSettings settings = colreg_settings();
  const ColregSettings colreg;
  const std::unique_ptr<Policy> policy = make_policy(settings, PolicySetup(0.0));
  // Crossing from port (course 090), both at the origin after 8000 m / 6 m/s ≈ 1333 s.
  TargetView target = collision_course(90.0, 8000.0);
  Eigen::Vector2d own(0.0, 0.0);
  std::optional<double> first_act_s;
  double tcpa_at_act = 0.0, range_at_act = 0.0;
  std::size_t stood_on = 0, beyond = 0;
  for (int k = 0; k <= 1400 * 10 && !first_act_s; ++k) {
    const double t = k * 0.1;
    const std::vector<TargetView> targets{target};
    const Decision d = policy->decide(t, own_at(own, 0.0), targets);
    // Ignored first as too far for a risk of collision, then because the own ship stands on.
    if (!d.targets[0].considered) {
      const Ignored why = d.targets[0].ignored;
      if (why == Ignored::BeyondActionRange) {
        CHECK(stood_on == 0);
        CHECK(d.targets[0].range_m > colreg.risk_range_m);
        ++beyond;
      } else {
        CHECK(why == Ignored::StandOn);
        ++stood_on;
      }
    }
    if (d.acting) {
      first_act_s = t;
      tcpa_at_act = d.targets[0].cpa.tcpa_s;
      range_at_act = d.targets[0].range_m;
      CHECK((d.rule == BindingRule::Rule17 || d.rule == BindingRule::Rule8));
      CHECK(wrap_180(d.demanded_course_deg) >= settings.stand_on_alteration_deg - 1e-9);
    }
    own += velocity_vector(kSpeedMps, 0.0) * 0.1;  // stands on: keeps course and speed
    target.position_m += target.velocity_mps * 0.1;
  }
  REQUIRE(first_act_s.has_value());
  CHECK(beyond > 0);
  CHECK(stood_on > 0);
  CHECK((tcpa_at_act <= colreg.stand_on_action_tcpa_s + 0.2 ||
         range_at_act <= colreg.stand_on_action_range_m + 2.0));
  CHECK(tcpa_at_act >= colreg.stand_on_action_tcpa_s - 1.0);  // not a moment earlier
}

TEST_CASE(
    "under course noise the colreg policy alters once and holds, where the paper's policy makes "
    "a succession of small alterations along the cone edge",
    "[avoidance][colreg-policy]") {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.5);
  auto changes = [&](const AvoidanceSettings& settings) {
    const std::unique_ptr<Policy> policy = make_policy(settings, PolicySetup(0.0));
    TargetView target = collision_course(250.0, 5000.0);
    Eigen::Vector2d own(0.0, 0.0);
    double last = 0.0;
    int n = 0;
    for (int k = 0; k < 6000; ++k) {  // 600 s: up to and past the CPA
      TargetView seen = target;
      seen.course_deg = target.course_deg + noise(rng);
      seen.velocity_mps = velocity_vector(kSpeedMps, seen.course_deg);
      const std::vector<TargetView> targets{seen};
      const Decision d = policy->decide(k * 0.1, own_at(own, last), targets);
      if (k > 0 && std::abs(wrap_180(d.demanded_course_deg - last)) > 1e-9) ++n;
      last = d.demanded_course_deg;
      own += velocity_vector(kSpeedMps, last) * 0.1;  // the ship follows at once
      target.position_m += target.velocity_mps * 0.1;
    }
    return n;
  };
  const int colreg = changes(colreg_settings());
  const int paper = changes(AvoidanceSettings{});
  INFO("course changes: colreg " << colreg << ", paper " << paper);
  CHECK(colreg <= 2);     // the alteration, and at most one more as the cone grows
  CHECK(paper > colreg);  // the paper's follows the edge (6 changes with this seed)
}

TEST_CASE("the colreg policy keeps to its route when free and steers back to it by line of sight",
          "[avoidance][colreg-policy][route]") {
  PolicySetup setup(0.0);
  setup.route_m = {{10000.0, 0.0}, {10000.0, 10000.0}};
  const AvoidanceSettings settings = colreg_settings();
  const std::unique_ptr<Policy> policy = make_policy(settings, setup);
  const std::vector<TargetView> none;
  // On the first leg, 300 m to starboard of it: back to port by atan(300 / lookahead).
  Decision d = policy->decide(0.0, own_at({5000.0, 300.0}, 0.0), none);
  CHECK(d.reason == DecisionReason::Route);
  CHECK(d.demanded_course_deg ==
        Approx(wrap_360(-rad_to_deg(std::atan2(300.0, settings.route_lookahead_m)))));
  CHECK(d.acting_for.empty());
  // Past the first waypoint: the second leg, course 090, 200 m to port of it.
  d = policy->decide(0.1, own_at({10200.0, 3000.0}, 45.0), none);
  CHECK(d.demanded_course_deg ==
        Approx(90.0 + rad_to_deg(std::atan2(200.0, settings.route_lookahead_m))));
}

TEST_CASE("a route follower measures the cross-track error of the leg being sailed",
          "[avoidance][route]") {
  SECTION("the default route is the line of the initial course") {
    RouteFollower f(Route({100.0, 50.0}, 90.0, {}));
    CHECK(f.update({100.0, 5000.0}) == Approx(0.0).margin(1e-9));
    CHECK(f.update({-200.0, 5000.0}) == Approx(300.0));  // south of an eastbound line: starboard
    CHECK(f.update({400.0, -9000.0}) == Approx(-300.0));
    CHECK(f.los_course_deg(300.0) == Approx(135.0));
  }
  SECTION("legs advance past the perpendicular at their waypoint, never back") {
    RouteFollower f(Route({0.0, 0.0}, 0.0, {{1000.0, 0.0}, {1000.0, 1000.0}, {1000.0, 1000.0}}));
    CHECK(f.route().legs() == 2);  // the repeated waypoint adds no leg
    f.update({500.0, 20.0});
    CHECK(f.leg() == 0);
    CHECK(f.cross_track_m() == Approx(20.0));
    f.update({1001.0, 20.0});
    CHECK(f.leg() == 1);
    CHECK(f.cross_track_m() == Approx(-1.0));  // north of an eastbound leg: port
    f.update({0.0, 0.0});
    CHECK(f.leg() == 1);
  }
}

TEST_CASE("a colreg policy's clone continues exactly where the original is",
          "[avoidance][colreg-policy]") {
  const std::unique_ptr<Policy> policy = make_policy(colreg_settings(), PolicySetup(0.0));
  TargetView target = collision_course(200.0, 4000.0);
  Eigen::Vector2d own(0.0, 0.0);
  std::unique_ptr<Policy> copy;
  for (int k = 0; k < 2000; ++k) {
    if (k == 100) copy = policy->clone();
    const std::vector<TargetView> targets{target};
    const Decision a = policy->decide(k * 0.1, own_at(own, 0.0), targets);
    if (copy) {
      const Decision b = copy->decide(k * 0.1, own_at(own, 0.0), targets);
      REQUIRE(a.demanded_course_deg == b.demanded_course_deg);
      REQUIRE(a.acting_for == b.acting_for);
    }
    own += velocity_vector(kSpeedMps, a.demanded_course_deg) * 0.1;
    target.position_m += target.velocity_mps * 0.1;
  }
}
