#include "vochart/geometry/course_set.hpp"

#include <catch2/catch.hpp>
#include <random>
#include <span>

#include "vochart/core/angles.hpp"

using namespace vochart;
using Catch::Matchers::WithinAbs;

namespace {

// Up to eight random arcs, some crossing north, some degenerate; the narrow ones often stay
// apart, so that sets of more arcs than ArcList keeps inline occur too.
std::vector<CourseArc> random_arcs(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> course(0.0, 360.0), wide(0.0, 150.0), narrow(0.0, 20.0);
  std::vector<CourseArc> arcs;
  const int n = static_cast<int>(rng() % 9);
  const bool narrow_only = rng() % 2 == 0;
  arcs.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) arcs.push_back({course(rng), narrow_only ? narrow(rng) : wide(rng)});
  return arcs;
}

// Angular distance from a course to an arc, 0 inside, measured directly from its ends.
double distance_to_arc(double c, const CourseArc& a) {
  if (wrap_360(c - a.from_deg) <= a.width_deg) return 0.0;
  return std::min(std::abs(wrap_180(c - a.from_deg)), std::abs(wrap_180(c - a.to_deg())));
}

bool u_arcs_beyond_inline(const CourseSet& a, const CourseSet& b) {
  return a.united(b).arcs().size() > ArcList::kInline;
}

bool sampled_in(std::span<const CourseArc> arcs, double c) {
  for (const CourseArc& a : arcs) {
    if (wrap_360(c - a.from_deg) <= a.width_deg) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("an arc across north is one arc and contains courses on both sides", "[course_set]") {
  const CourseSet s = CourseSet::arc(350.0, 10.0);
  REQUIRE(s.arcs().size() == 1);
  CHECK_THAT(s.arcs()[0].from_deg, WithinAbs(350.0, 1e-12));
  CHECK_THAT(s.arcs()[0].width_deg, WithinAbs(20.0, 1e-12));
  CHECK(s.contains(355.0));
  CHECK(s.contains(0.0));
  CHECK(s.contains(10.0));   // closed
  CHECK(s.contains(350.0));  // closed
  CHECK_FALSE(s.contains(10.001));
  CHECK_FALSE(s.contains(180.0));
}

TEST_CASE("union merges overlapping and touching arcs, also across north", "[course_set]") {
  const CourseSet a = CourseSet::arc(340.0, 5.0).united(CourseSet::arc(5.0, 30.0));
  REQUIRE(a.arcs().size() == 1);
  CHECK_THAT(a.measure_deg(), WithinAbs(50.0, 1e-12));
  const CourseSet b = CourseSet::arc(10.0, 20.0).united(CourseSet::arc(100.0, 120.0));
  CHECK(b.arcs().size() == 2);
  CHECK_THAT(b.measure_deg(), WithinAbs(30.0, 1e-12));
  CHECK(CourseSet::arc(0.0, 180.0)
            .united(CourseSet::arc(180.0, 360.0 - 1e-13))
            .united(CourseSet::arc(359.0, 0.0))
            .is_full());
}

TEST_CASE("empty and full sets behave as the algebra says", "[course_set]") {
  const CourseSet empty;
  CHECK(empty.empty());
  CHECK_FALSE(empty.contains(0.0));
  CHECK(empty.complement().is_full());
  CHECK(CourseSet::full().complement().empty());
  CHECK(CourseSet::full().contains(123.0));
  CHECK(empty.united(CourseSet::full()).is_full());
  CHECK(empty.expanded(5.0).empty());
  CHECK(CourseSet::arc(0.0, 179.0).expanded(91.0).is_full());
}

TEST_CASE("the complement of an arc is the rest of the circle, sharing the ends", "[course_set]") {
  const CourseSet c = CourseSet::arc(350.0, 10.0).complement();
  REQUIRE(c.arcs().size() == 1);
  CHECK_THAT(c.arcs()[0].from_deg, WithinAbs(10.0, 1e-12));
  CHECK_THAT(c.arcs()[0].width_deg, WithinAbs(340.0, 1e-12));
}

TEST_CASE("union, complement and widening agree with sampled membership", "[course_set][oracle]") {
  std::mt19937_64 rng(7);
  int spilled = 0;  // trials whose union holds more arcs than are kept inline
  for (int trial = 0; trial < 2000; ++trial) {
    const std::vector<CourseArc> raw_a = random_arcs(rng), raw_b = random_arcs(rng);
    const CourseSet a = CourseSet::from_arcs(raw_a), b = CourseSet::from_arcs(raw_b);
    if (u_arcs_beyond_inline(a, b)) ++spilled;
    const CourseSet u = a.united(b), ca = a.complement();
    const double margin = 3.0;
    const CourseSet wide = a.expanded(margin);
    for (int k = 0; k < 720; ++k) {
      const double c = k * 0.5 + 0.123;
      REQUIRE(a.contains(c) == sampled_in(raw_a, c));
      REQUIRE(u.contains(c) == (sampled_in(raw_a, c) || sampled_in(raw_b, c)));
      REQUIRE((ca.contains(c) || a.contains(c)));  // together they cover the circle
      if (ca.contains(c) && a.contains(c)) {       // they share boundaries only
        bool at_end = false;
        for (const CourseArc& arc : a.arcs()) {
          at_end |= std::abs(wrap_180(c - arc.from_deg)) < 1e-9 ||
                    std::abs(wrap_180(c - arc.to_deg())) < 1e-9;
        }
        REQUIRE(at_end);
      }
      double nearest = 360.0;
      for (const CourseArc& arc : a.arcs()) nearest = std::min(nearest, distance_to_arc(c, arc));
      if (std::abs(nearest - margin) > 1e-9) REQUIRE(wide.contains(c) == (nearest <= margin));
    }
    // normalised: sorted, disjoint, not touching
    for (std::size_t i = 1; i < u.arcs().size(); ++i) {
      REQUIRE(u.arcs()[i - 1].from_deg < u.arcs()[i].from_deg);
      REQUIRE(wrap_360(u.arcs()[i].from_deg - u.arcs()[i - 1].from_deg) >
              u.arcs()[i - 1].width_deg);
    }
  }
  CHECK(spilled > 100);
}

TEST_CASE("the nearest admissible course keeps the margin and prefers the nearer side",
          "[course_set][nearest]") {
  const CourseSet forbidden = CourseSet::arc(350.0, 20.0);
  CHECK_THAT(*nearest_admissible(forbidden, 355.0, 1.0),
             WithinAbs(349.0, 1e-12));  // port is nearer
  CHECK_THAT(*nearest_admissible(forbidden, 15.0, 1.0), WithinAbs(21.0, 1e-12));
  CHECK_THAT(*nearest_admissible(forbidden, 90.0, 1.0), WithinAbs(90.0, 1e-12));  // free
  CHECK_THAT(*nearest_admissible(forbidden, 20.5, 1.0), WithinAbs(21.0, 1e-12));  // inside margin
  CHECK_FALSE(nearest_admissible(CourseSet::arc(0.0, 359.5), 10.0, 1.0).has_value());
}

TEST_CASE("an exact tie between port and starboard goes to starboard", "[course_set][nearest]") {
  CHECK_THAT(*nearest_admissible(CourseSet::arc(350.0, 10.0), 0.0, 1.0), WithinAbs(11.0, 1e-12));
  CHECK_THAT(*nearest_admissible(CourseSet::arc(170.0, 190.0), 180.0, 0.5),
             WithinAbs(190.5, 1e-12));
}

TEST_CASE("the nearest admissible course matches an exhaustive candidate search",
          "[course_set][nearest][oracle]") {
  // Oracle: the answer is the reference or an arc end moved out by the margin; take every such
  // candidate that is margin-clear of every raw arc (distance measured directly) and keep the
  // one nearest the reference, starboard on a tie.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> course(0.0, 360.0);
  const double margin = 1.0;
  for (int trial = 0; trial < 20000; ++trial) {
    const CourseSet f = CourseSet::from_arcs(random_arcs(rng));
    const double ref = course(rng);
    auto clear = [&](double c) {
      for (const CourseArc& a : f.arcs()) {
        if (distance_to_arc(c, a) < margin - 1e-9) return false;
      }
      return true;
    };
    std::vector<double> candidates{ref};
    for (const CourseArc& a : f.arcs()) {
      candidates.push_back(wrap_360(a.from_deg - margin));
      candidates.push_back(wrap_360(a.to_deg() + margin));
    }
    std::optional<double> want;
    double best = 1e9;
    for (double c : candidates) {
      if (!clear(c)) continue;
      const double turn = wrap_180(c - ref);
      const double cost = std::abs(turn);
      if (cost < best - 1e-12 || (std::abs(cost - best) <= 1e-12 && turn > 0.0)) {
        best = cost;
        want = c;
      }
    }
    const auto got = nearest_admissible(f, ref, margin);
    REQUIRE(got.has_value() == want.has_value());
    if (got) REQUIRE(std::abs(wrap_180(*got - *want)) < 1e-9);
  }
}
