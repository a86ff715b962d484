// The policy interface and the records a decision keeps of why it chose ψd, checked against an
// independent oracle: the straight-line collision test of the geometry layer, sampled over
// courses, on random multi-target geometries.
#include "vochart/avoidance/policy.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "vochart/core/angles.hpp"
#include "vochart/geometry/velocity_obstacle.hpp"

using namespace vochart;

namespace {

struct Situation {
  OwnView own;
  std::vector<TargetView> targets;
};

// n targets 1.5–12 km away, any bearing, course and speed up to 9 m/s, R 300–900 m.
Situation random_situation(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> range(1500.0, 12000.0), angle(0.0, 360.0), speed(0.0, 9.0),
      radius(300.0, 900.0);
  Situation s;
  s.own = {{0.0, 0.0}, angle(rng), 6.0, 0.0};
  s.own.reference_course_deg = wrap_360(s.own.course_deg + angle(rng) / 12.0 - 15.0);
  for (int i = 0; i < n; ++i) {
    s.targets.push_back({range(rng) * course_vector(angle(rng)),
                         velocity_vector(speed(rng), angle(rng)), radius(rng)});
  }
  return s;
}

// The oracle: does own course `course` lead into target t's circle (straight lines)?
bool collides(const Situation& s, std::size_t t, double course) {
  const TargetView& v = s.targets[t];
  const Obstacle o{v.position_m - s.own.position_m, v.velocity_mps, v.radius_m};
  return leads_to_collision(o, velocity_vector(s.own.speed_mps, course) - v.velocity_mps);
}

// Whether some course within `margin` of `course` collides with target t (sampled finely).
bool collides_within(const Situation& s, std::size_t t, double course, double margin) {
  for (double d = -margin; d <= margin + 1e-12; d += margin / 200.0) {
    if (collides(s, t, course + d)) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("ψd sits one margin beyond the recorded cone edge of the recorded target",
          "[avoidance][record]") {
  std::mt19937_64 rng(7);
  AvoidanceSettings settings;
  int edges = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Situation s = random_situation(rng, 1 + trial % 6);
    const Decision d = decide(settings, s.own, s.targets);
    if (d.reason != DecisionReason::ConeEdge) continue;
    REQUIRE(d.edge.has_value());
    ++edges;
    const ConeEdge& e = *d.edge;
    INFO("trial " << trial << " target " << e.target << " edge " << e.course_deg);
    // ψd is the edge plus the margin on the recorded side.
    REQUIRE(std::abs(wrap_180(d.demanded_course_deg -
                              (e.course_deg + e.side * settings.margin_deg))) < 1e-6);
    // The edge is a real edge of that target's cone: colliding just inside, free just outside.
    REQUIRE(collides(s, e.target, e.course_deg - e.side * 0.01));
    REQUIRE_FALSE(collides(s, e.target, e.course_deg + e.side * 0.01));
    // The reference was blocked: some target collides within a margin of it.
    bool blocked = false;
    for (std::size_t t = 0; t < s.targets.size() && !blocked; ++t)
      blocked = collides_within(s, t, d.reference_course_deg, settings.margin_deg);
    REQUIRE(blocked);
  }
  CHECK(edges > 300);
}

TEST_CASE("a free decision keeps the reference course and no target blocks it",
          "[avoidance][record]") {
  std::mt19937_64 rng(11);
  AvoidanceSettings settings;
  int free = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Situation s = random_situation(rng, 1 + trial % 4);
    const Decision d = decide(settings, s.own, s.targets);
    if (d.reason != DecisionReason::Free) continue;
    ++free;
    REQUIRE_FALSE(d.edge.has_value());
    REQUIRE(std::abs(wrap_180(d.demanded_course_deg - d.reference_course_deg)) < 1e-12);
    for (std::size_t t = 0; t < s.targets.size(); ++t) {
      // Sampling can miss a sliver the exact test sees, never the other way round.
      REQUIRE_FALSE(collides(s, t, d.reference_course_deg));
    }
  }
  CHECK(free > 300);
}

TEST_CASE("the targets acted for are exactly those whose widened cone holds the heading",
          "[avoidance][record]") {
  std::mt19937_64 rng(13);
  AvoidanceSettings settings;
  settings.margin_deg = 2.0;
  int acting = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Situation s = random_situation(rng, 1 + trial % 5);
    const Decision d = decide(settings, s.own, s.targets);
    REQUIRE(d.acting == (std::abs(wrap_180(d.demanded_course_deg - d.course_deg)) >
                         settings.action_tolerance_deg));
    if (!d.acting) {
      REQUIRE(d.acting_for.empty());
      continue;
    }
    ++acting;
    for (std::size_t t = 0; t < s.targets.size(); ++t) {
      // Sampled with a hair of slack at the widened edges.
      const bool inner = collides_within(s, t, d.course_deg, settings.margin_deg - 1e-3);
      const bool outer = collides_within(s, t, d.course_deg, settings.margin_deg + 1e-3);
      INFO("trial " << trial << " target " << t);
      if (inner) REQUIRE(d.acts_for(t));
      if (!outer) REQUIRE_FALSE(d.acts_for(t));
    }
  }
  CHECK(acting > 300);
}

TEST_CASE("targets beyond the action range are assessed but never acted for",
          "[avoidance][record]") {
  AvoidanceSettings settings;
  settings.action_range_m = 3000.0;
  const OwnView own{{0.0, 0.0}, 0.0, 6.0, 0.0};
  // Dead ahead on reciprocal courses: one inside the range, one beyond it.
  const std::vector<TargetView> near{{{2500.0, 0.0}, {-6.0, 0.0}, 500.0}};
  const std::vector<TargetView> far{{{5000.0, 0.0}, {-6.0, 0.0}, 500.0}};
  const Decision d_near = decide(settings, own, near);
  const Decision d_far = decide(settings, own, far);
  CHECK(d_near.reason == DecisionReason::ConeEdge);
  CHECK(d_near.acts_for(0));
  CHECK(d_far.targets[0].conflict);
  CHECK_FALSE(d_far.targets[0].considered);
  // The record says why, and the range it was measured against (the chart's range ring).
  CHECK(d_far.targets[0].ignored == Ignored::BeyondActionRange);
  CHECK(d_near.targets[0].ignored == Ignored::No);
  REQUIRE(d_far.action_range_m.has_value());
  CHECK(*d_far.action_range_m == 3000.0);
  CHECK_FALSE(decide(AvoidanceSettings{}, own, far).action_range_m.has_value());
  CHECK(d_far.reason == DecisionReason::Free);
  CHECK(d_far.acting_for.empty());
}

TEST_CASE("the recorded cone half angle is asin(R/d) outside R and zero inside",
          "[avoidance][record]") {
  const AvoidanceSettings settings;
  const OwnView own{{0.0, 0.0}, 0.0, 6.0, 0.0};
  for (double d : {600.0, 1000.0, 5000.0}) {
    const std::vector<TargetView> t{{{0.0, d}, {0.0, 0.0}, 500.0}};
    const Decision dec = decide(settings, own, t);
    CHECK_THAT(dec.targets[0].cone_half_angle_deg,
               Catch::Matchers::WithinAbs(rad_to_deg(std::asin(500.0 / d)), 1e-12));
    CHECK_THAT(dec.targets[0].bearing_deg, Catch::Matchers::WithinAbs(90.0, 1e-12));
  }
  const std::vector<TargetView> inside{{{0.0, 200.0}, {0.0, 0.0}, 500.0}};
  CHECK(decide(settings, own, inside).targets[0].cone_half_angle_deg == 0.0);
}

TEST_CASE("no admissible course is recorded as such", "[avoidance][record]") {
  AvoidanceSettings settings;
  const OwnView own{{0.0, 0.0}, 90.0, 6.0, 90.0};
  // A target overtaking from astern at three times our speed with a huge circle.
  const std::vector<TargetView> t{{{-3000.0, 0.0}, {18.0, 0.0}, 2900.0}};
  const Decision d = decide(settings, own, t);
  REQUIRE(d.admissible_empty);
  CHECK(d.reason == DecisionReason::NoAdmissible);
  CHECK_FALSE(d.edge.has_value());
}

TEST_CASE(
    "the nearest-current policy holds its set course when free, and follows the heading "
    "when read literally",
    "[avoidance][policy]") {
  AvoidanceSettings settings;
  const std::unique_ptr<Policy> set = make_policy(settings, {40.0});
  settings.reference = AvoidanceSettings::Reference::Current;
  const std::unique_ptr<Policy> current = make_policy(settings, {40.0});
  const std::vector<TargetView> none;
  for (double heading : {40.0, 45.0, 52.0}) {
    const OwnView own{{0.0, 0.0}, heading, 6.0, 999.0};  // the view's reference is ignored
    CHECK(set->decide(0.0, own, none).demanded_course_deg == 40.0);
    CHECK(current->decide(0.0, own, none).demanded_course_deg == heading);
  }
}

TEST_CASE("a policy's clone continues exactly where the original is", "[avoidance][policy]") {
  std::mt19937_64 rng(3);
  const AvoidanceSettings settings;
  const std::unique_ptr<Policy> policy = make_policy(settings, {0.0});
  const Situation first = random_situation(rng, 3);
  policy->decide(0.0, first.own, first.targets);
  const std::unique_ptr<Policy> copy = policy->clone();
  for (int k = 1; k < 50; ++k) {
    const Situation s = random_situation(rng, 3);
    const Decision a = policy->decide(k * 0.1, s.own, s.targets);
    const Decision b = copy->decide(k * 0.1, s.own, s.targets);
    REQUIRE(a.demanded_course_deg == b.demanded_course_deg);
    REQUIRE(a.reference_course_deg == b.reference_course_deg);
  }
}

TEST_CASE("policies are found by the names scenario files use", "[avoidance][policy]") {
  for (const std::string& name : policy_names()) {
    const std::optional<PolicyKind> kind = find_policy(name);
    REQUIRE(kind.has_value());
    CHECK(policy_name(*kind) == name);
  }
  CHECK(find_policy("nearest-current") == PolicyKind::NearestCurrent);
  CHECK_FALSE(find_policy("nearest").has_value());
  CHECK_FALSE(find_policy("").has_value());
}
