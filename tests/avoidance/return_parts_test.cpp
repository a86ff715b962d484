// The colreg policy's return to its route, piece by piece, against brute-force oracles: the
// courses a return may not take (sampled with the tracker's own risk test and the sign of TCPA)
// and how far a turn may go before it sweeps a blocked course (sampled along the turn).
#include "return_parts.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "vochart/avoidance/encounter.hpp"
#include "vochart/core/angles.hpp"

using namespace vochart;
using return_detail::free_turn;
using return_detail::no_return_courses;

namespace {

struct RandomCase {
  TargetView target;
  OwnView own;
};

RandomCase random_case(std::mt19937& rng) {
  std::uniform_real_distribution<double> range(300.0, 12000.0), angle(0.0, 360.0), speed(0.0, 9.0);
  RandomCase c;
  c.own.position_m = Eigen::Vector2d(100.0, -50.0);
  c.own.speed_mps = 6.17;
  c.own.course_deg = angle(rng);
  c.target.position_m = c.own.position_m + range(rng) * course_vector(angle(rng));
  c.target.course_deg = angle(rng);
  c.target.velocity_mps = velocity_vector(speed(rng), c.target.course_deg);
  c.target.radius_m = 500.0;
  return c;
}

// The tracker's geometry for the own ship on `course_deg`.
EncounterGeometry geometry_on(const RandomCase& c, double course_deg) {
  return encounter_geometry({c.own.position_m, course_deg, c.own.speed_mps, c.target.position_m,
                             c.target.velocity_mps, c.target.course_deg, c.target.radius_m, false});
}

// Whether the course is within `tol_deg` of an end of one of the set's arcs (sampling there
// cannot tell in from out).
bool near_an_end(const CourseSet& set, double course_deg, double tol_deg) {
  for (const CourseArc& arc : set.arcs()) {
    if (std::abs(wrap_180(course_deg - arc.from_deg)) < tol_deg ||
        std::abs(wrap_180(course_deg - arc.to_deg())) < tol_deg)
      return true;
  }
  return false;
}

}  // namespace

TEST_CASE(
    "a passed ship forbids the return the courses the tracker would see a new risk on, with 5 % "
    "to spare on the DCPA",
    "[avoidance][colreg-policy][return]") {
  std::mt19937 rng(7);
  const ColregSettings s;
  ColregSettings spare = s;  // the oracle: the tracker's own test with the wider DCPA limit
  spare.risk_dcpa_m *= return_detail::kBeyondRisk;
  std::size_t risky = 0, checked = 0;
  for (int n = 0; n < 400; ++n) {
    const RandomCase c = random_case(rng);
    const CourseSet forbidden =
        no_return_courses(c.target, c.own, s, false, s.risk_range_m, s.risk_tcpa_s);
    for (double course = 0.0; course < 360.0; course += 1.0) {
      if (near_an_end(forbidden, course, 1e-6)) continue;
      const EncounterGeometry g = geometry_on(c, course);
      const bool risk = risk_of_collision(g, c.target.radius_m, spare);
      INFO("case " << n << " course " << course);
      CHECK(forbidden.contains(course) == risk);
      if (risk_of_collision(g, c.target.radius_m, s)) CHECK(forbidden.contains(course));
      risky += risk;
      ++checked;
    }
  }
  CHECK(risky > checked / 20);  // the sample holds plenty of both
  CHECK(risky < checked / 2);
}

TEST_CASE(
    "with Rule 17's thresholds a passed ship forbids only the courses that call for action "
    "at once",
    "[avoidance][colreg-policy][return]") {
  std::mt19937 rng(11);
  const ColregSettings s;
  for (int n = 0; n < 300; ++n) {
    const RandomCase c = random_case(rng);
    const CourseSet forbidden = no_return_courses(
        c.target, c.own, s, false, s.stand_on_action_range_m, s.stand_on_action_tcpa_s);
    for (double course = 0.5; course < 360.0; course += 1.0) {
      if (near_an_end(forbidden, course, 1e-6)) continue;
      const EncounterGeometry g = geometry_on(c, course);
      const bool closing =
          g.cpa.defined && g.cpa.tcpa_s > 0.0 &&
          g.cpa.dcpa_m < return_detail::kBeyondRisk * std::max(s.risk_dcpa_m, c.target.radius_m);
      // Within the circle itself (5 % beyond the range) every closing course counts.
      const double circle_m =
          return_detail::kBeyondRisk * std::max(s.risk_dcpa_m, c.target.radius_m);
      const bool at_once = g.cpa.tcpa_s <= s.stand_on_action_tcpa_s ||
                           g.range_m <= std::max(s.stand_on_action_range_m, circle_m);
      INFO("case " << n << " course " << course);
      CHECK(forbidden.contains(course) == (closing && at_once));
    }
  }
}

TEST_CASE("a ship past its CPA forbids the return every course that closes it",
          "[avoidance][colreg-policy][return]") {
  std::mt19937 rng(3);
  const ColregSettings s;
  for (int n = 0; n < 300; ++n) {
    const RandomCase c = random_case(rng);
    const CourseSet forbidden =
        no_return_courses(c.target, c.own, s, true, s.risk_range_m, s.risk_tcpa_s);
    for (double course = 0.25; course < 360.0; course += 1.0) {
      if (near_an_end(forbidden, course, 1e-6)) continue;
      const EncounterGeometry g = geometry_on(c, course);
      INFO("case " << n << " course " << course);
      CHECK(forbidden.contains(course) == (g.cpa.defined && g.cpa.tcpa_s > 0.0));
    }
  }
}

TEST_CASE("a return turn stops before the first blocked course it would sweep, the shorter way",
          "[avoidance][colreg-policy][return]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(0.0, 360.0), width(1.0, 60.0);
  std::size_t reached = 0, stopped = 0;
  for (int n = 0; n < 2000; ++n) {
    std::vector<CourseArc> arcs;
    for (int k = 0; k < 1 + n % 3; ++k) arcs.push_back({angle(rng), width(rng)});
    const CourseSet blocked = CourseSet::from_arcs(arcs);
    const double heading = angle(rng), goal = angle(rng), back_off = 5.0;
    const auto turn = free_turn(blocked, heading, goal, back_off);
    INFO("case " << n << " heading " << heading << " goal " << goal);
    if (blocked.contains(heading)) {
      CHECK_FALSE(turn.has_value());
      continue;
    }
    REQUIRE(turn.has_value());
    // The oracle: walk from the heading towards the goal the shorter way in 0.01° steps.
    const double span = wrap_180(goal - heading);
    const double side = span >= 0.0 ? 1.0 : -1.0;
    double free_to = std::abs(span);
    for (double x = 0.0; x <= std::abs(span); x += 0.01) {
      if (blocked.contains(heading + side * x)) {
        free_to = x;
        break;
      }
    }
    if (turn->reached) {
      ++reached;
      CHECK(free_to == Approx(std::abs(span)).margin(0.011));
      CHECK(std::abs(wrap_180(turn->course_deg - goal)) < 1e-9);
    } else {
      ++stopped;
      CHECK(free_to < std::abs(span));
      CHECK(std::abs(wrap_180(turn->edge_deg - (heading + side * free_to))) < 0.011);
      const double expected = heading + side * std::max(0.0, free_to - back_off);
      CHECK(std::abs(wrap_180(turn->course_deg - expected)) < 0.011);
      CHECK_FALSE(blocked.contains(turn->course_deg));
    }
  }
  CHECK(reached > 100);
  CHECK(stopped > 100);
}

TEST_CASE("the return steers the route's course when free, and never turns through a limit",
          "[avoidance][colreg-policy][return]") {
  using colreg_detail::Constraint;
  using return_detail::return_course;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> angle(0.0, 360.0), width(2.0, 70.0);
  const double margin = 1.0, hysteresis = 5.0;
  std::size_t on_route = 0, limited = 0;
  for (int n = 0; n < 3000; ++n) {
    std::vector<Constraint> cones, limits;
    for (int k = 0; k < n % 3; ++k) cones.push_back({{angle(rng), width(rng)}, 0});
    for (int k = 0; k < 1 + n % 2; ++k) limits.push_back({{angle(rng), width(rng)}, 1});
    const double heading = angle(rng), route = angle(rng), held = heading;
    const auto r = return_course(cones, limits, heading, route, held, margin, hysteresis);
    REQUIRE(r.has_value());  // the cones never fill the circle here
    INFO("case " << n << " heading " << heading << " route " << route << " ψd " << r->course_deg);
    std::vector<CourseArc> cone_arcs, limit_arcs;
    for (const Constraint& c : cones) cone_arcs.push_back(c.arc);
    for (const Constraint& c : limits) limit_arcs.push_back(c.arc);
    const CourseSet cone_set = CourseSet::from_arcs(cone_arcs).expanded(margin);
    const CourseSet limit_set = CourseSet::from_arcs(limit_arcs).expanded(margin);
    // ψd may lie on the margin's edge (ends included), never closer than the margin.
    const CourseSet strict = CourseSet::from_arcs(cone_arcs)
                                 .united(CourseSet::from_arcs(limit_arcs))
                                 .expanded(margin * 0.999);
    const bool swept_free = [&] {  // the turn from the heading to the route, sampled
      const double span = wrap_180(route - heading);
      for (double x = 0.0; x <= std::abs(span); x += 0.05) {
        if (limit_set.contains(heading + (span >= 0.0 ? x : -x))) return false;
      }
      return true;
    }();
    if (!cone_set.contains(route) && !limit_set.contains(route) && swept_free) {
      ++on_route;
      CHECK(std::abs(wrap_180(r->course_deg - route)) < 1e-9);
      continue;
    }
    if (limit_set.contains(heading) || limit_set.united(cone_set).is_full()) continue;
    CHECK_FALSE(strict.contains(r->course_deg));
    if (cone_set.contains(heading)) continue;  // out of the cone first, whatever it sweeps
    ++limited;
    // Every course between the heading and ψd is outside the limits.
    const double span = wrap_180(r->course_deg - heading);
    for (double x = 0.0; x <= std::abs(span); x += 0.05)
      CHECK_FALSE(limit_set.contains(heading + (span >= 0.0 ? x : -x)));
  }
  CHECK(on_route > 200);
  CHECK(limited > 200);
}
