#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <set>

#include "vochart/avoidance/encounter.hpp"
#include "vochart/core/angles.hpp"

using namespace vochart;

namespace {

// Straight motion of both ships from their starts, observed at time t.
struct StraightRun {
  Eigen::Vector2d own_start, target_start;
  double own_course, own_speed, target_course, target_speed;

  EncounterObservation at(double t, double course_noise_deg = 0.0) const {
    EncounterObservation o;
    o.own_course_deg = own_course;
    o.own_speed_mps = own_speed;
    o.own_position_m = own_start + t * velocity_vector(own_speed, own_course);
    o.target_position_m = target_start + t * velocity_vector(target_speed, target_course);
    o.target_course_deg = target_course + course_noise_deg;
    o.target_velocity_mps = velocity_vector(target_speed, o.target_course_deg);
    o.radius_m = 500.0;
    return o;
  }
};

// A target that overtakes the own ship from right on the edge of the overtaking sector: it
// closes from 112.5° off the own bow, so its bearing wanders across the sector boundary.
StraightRun boundary_overtaker() {
  const double own_speed = 5.0, target_speed = 9.0;
  const Eigen::Vector2d own_v = velocity_vector(own_speed, 0.0);
  const Eigen::Vector2d los = course_vector(112.5);
  const double b = own_v.dot(los);
  const double k = b + std::sqrt(b * b - own_speed * own_speed + target_speed * target_speed);
  const Eigen::Vector2d target_v = own_v - k * los;
  return {Eigen::Vector2d::Zero(),
          7000.0 * los + Eigen::Vector2d(0.0, 30.0),
          0.0,
          own_speed,
          bearing_deg(target_v),
          target_speed};
}

}  // namespace

TEST_CASE(
    "an encounter is fixed when risk first exists and held through noisy geometry at a "
    "sector boundary",
    "[colreg][tracker]") {
  const ColregSettings s;
  const StraightRun run = boundary_overtaker();
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0.0, 2.0);
  EncounterTracker tracker(s);
  std::set<EncounterType> sector_types, held_types;
  std::optional<EncounterType> fixed;
  std::optional<double> fixed_at;
  for (double t = 0.0; t <= 1500.0; t += 1.0) {
    EncounterObservation o = run.at(t, noise(rng));
    // The own heading jitters as a real one does; the geometry crosses the 112.5° boundary.
    o.own_course_deg += noise(rng);
    const EncounterUpdate u = tracker.update(t, o);
    const bool risk = risk_of_collision(u.geometry, o.radius_m, s);
    if (u.fixed) {
      REQUIRE_FALSE(fixed.has_value());
      REQUIRE(risk);
      fixed = u.type;
      fixed_at = t;
      REQUIRE(u.type == classify_sector(u.geometry, s));
    }
    if (!fixed) {
      REQUIRE(u.type == EncounterType::None);
      REQUIRE_FALSE(risk);
      continue;
    }
    if (u.type != EncounterType::None) {
      held_types.insert(u.type);
      sector_types.insert(classify_sector(u.geometry, s));
    }
  }
  REQUIRE(fixed.has_value());
  // The instantaneous sector flickers between overtaken and crossing; the held type does not.
  CHECK(sector_types.size() >= 2);
  CHECK(held_types == std::set<EncounterType>{*fixed});
  CHECK(*fixed_at > 0.0);
}

TEST_CASE(
    "a target is passed once its TCPA has stayed non-positive for the hold time and it "
    "is clear",
    "[colreg][tracker]") {
  ColregSettings s;
  s.passed_hold_s = 30.0;
  s.risk_dcpa_m = 400.0;  // clear beyond max(400 m, R = 500 m)
  // Head-on, 8 km apart, 12 m/s closing, 100 m off: risk at once, CPA at 666.7 s; 500 m apart
  // again 40.8 s later.
  const StraightRun run{{0.0, 0.0}, {8000.0, 100.0}, 0.0, 6.0, 180.0, 6.0};
  EncounterTracker tracker(s);
  std::optional<double> passed_at, confirmed_at;
  for (double t = 0.0; t <= 800.0; t += 1.0) {
    const EncounterUpdate u = tracker.update(t, run.at(t));
    if (t == 0.0) CHECK(u.fixed);
    if (u.passed) {
      passed_at = u.passed_at_s;
      confirmed_at = t;
    }
    if (!confirmed_at) CHECK(u.type == EncounterType::HeadOn);
    if (confirmed_at) CHECK(u.type == EncounterType::None);
  }
  REQUIRE(passed_at.has_value());
  CHECK(*passed_at == 667.0);  // the first instant past the CPA
  CHECK(*confirmed_at == 708.0);
  // With a longer hold the hold decides.
  s.passed_hold_s = 60.0;
  EncounterTracker slower(s);
  for (double t = 0.0; t <= 800.0; t += 1.0) {
    const EncounterUpdate u = slower.update(t, run.at(t));
    if (u.passed) CHECK(t == 727.0);
  }
}

TEST_CASE(
    "a brief opening does not end an encounter, and a new risk after a pass starts a new "
    "one",
    "[colreg][tracker]") {
  ColregSettings s;
  s.passed_hold_s = 30.0;
  EncounterTracker tracker(s);
  const StraightRun closing{{0.0, 0.0}, {6000.0, 0.0}, 0.0, 6.0, 180.0, 6.0};
  REQUIRE(tracker.update(0.0, closing.at(0.0)).fixed);
  // For 20 s the target appears to open (it is seen turned away), then closes again.
  EncounterObservation opening = closing.at(10.0);
  opening.target_velocity_mps = velocity_vector(6.0, 0.0);
  opening.own_speed_mps = 3.0;
  for (double t = 10.0; t < 30.0; t += 1.0) {
    CHECK(tracker.update(t, opening).type == EncounterType::HeadOn);
  }
  CHECK(tracker.update(30.0, closing.at(30.0)).type == EncounterType::HeadOn);
  CHECK(tracker.fixed_at_s() == 0.0);
  // Opening for good and 2 km off: passed 30 s later; then a crossing risk is a new encounter.
  opening.target_position_m = {2000.0, 0.0};
  for (double t = 40.0; t <= 70.0; t += 1.0) tracker.update(t, opening);
  CHECK(tracker.type() == EncounterType::None);
  const StraightRun crossing{{0.0, 0.0}, {0.0, 3000.0}, 0.0, 6.0, 270.0, 6.0};
  EncounterObservation o = crossing.at(0.0);
  o.target_position_m = {3000.0, 3000.0};
  const EncounterUpdate u = tracker.update(71.0, o);
  CHECK(u.fixed);
  CHECK(u.type == EncounterType::CrossingGiveWay);
}

TEST_CASE("the held type survives the own ship's avoiding turn", "[colreg][tracker]") {
  const ColregSettings s;
  EncounterTracker tracker(s);
  // A crosser from starboard: give way.
  const StraightRun run{{0.0, 0.0}, {4000.0, 4000.0}, 0.0, 6.0, 270.0, 6.0};
  REQUIRE(tracker.update(0.0, run.at(0.0)).type == EncounterType::CrossingGiveWay);
  // The own ship turns 90° to starboard: the target is now on its port bow and the risk is gone.
  for (double t = 1.0; t < 100.0; t += 1.0) {
    EncounterObservation o = run.at(t);
    o.own_course_deg = 90.0;
    REQUIRE(classify_sector(encounter_geometry(o), s) != EncounterType::CrossingGiveWay);
    REQUIRE(tracker.update(t, o).type == EncounterType::CrossingGiveWay);
  }
}

TEST_CASE("a static hazard is never an encounter", "[colreg][tracker]") {
  EncounterTracker tracker{ColregSettings{}};
  StraightRun run{{0.0, 0.0}, {2000.0, 0.0}, 0.0, 6.0, 0.0, 0.0};
  for (double t = 0.0; t < 400.0; t += 1.0) {
    EncounterObservation o = run.at(t);
    o.is_static = true;
    REQUIRE(tracker.update(t, o).type == EncounterType::None);
  }
}

TEST_CASE(
    "a tracker given the range and CPA of each observation follows the one that works them out",
    "[colreg][tracker]") {
  // Random straight encounters of every geometry, observed with course noise: the same updates,
  // fixes, passes and held types whichever way the range and CPA reach the tracker.
  const ColregSettings s;
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> course(0.0, 360.0), speed(2.0, 12.0), offset(-9000, 9000);
  std::normal_distribution<double> noise(0.0, 1.5);
  int fixes = 0, passes = 0;
  for (int run_index = 0; run_index < 150; ++run_index) {
    const StraightRun run{Eigen::Vector2d::Zero(),
                          {offset(rng), offset(rng)},
                          course(rng),
                          speed(rng),
                          course(rng),
                          speed(rng)};
    EncounterTracker computing(s), given(s);
    for (double t = 0.0; t <= 3600.0; t += 5.0) {
      const EncounterObservation o = run.at(t, noise(rng));
      const EncounterGeometry g = encounter_geometry(o);
      const EncounterUpdate a = computing.update(t, o);
      const EncounterUpdate b = given.update(t, o, g.range_m, g.cpa);
      REQUIRE(a.type == b.type);
      REQUIRE(a.fixed == b.fixed);
      REQUIRE(a.passed == b.passed);
      REQUIRE(a.passed_at_s == b.passed_at_s);
      REQUIRE(a.geometry.range_m == b.geometry.range_m);
      REQUIRE(a.geometry.cpa.tcpa_s == b.geometry.cpa.tcpa_s);
      REQUIRE(a.geometry.cpa.dcpa_m == b.geometry.cpa.dcpa_m);
      if (a.fixed) {
        REQUIRE(a.geometry.relative_bearing_deg == b.geometry.relative_bearing_deg);
        REQUIRE(a.geometry.aspect_deg == b.geometry.aspect_deg);
      }
      fixes += a.fixed;
      passes += a.passed;
    }
  }
  CHECK(fixes > 15);  // the sample holds encounters that begin and end
  CHECK(passes > 15);
}
