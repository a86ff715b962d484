#include "vochart/core/angles.hpp"

#include <catch2/catch.hpp>

#include "vochart/core/units.hpp"

using namespace vochart;
using Catch::Matchers::WithinAbs;

TEST_CASE("wrap_360 maps every course into 0 to 360, 360 left out", "[angles]") {
  CHECK(wrap_360(0.0) == 0.0);
  CHECK(wrap_360(360.0) == 0.0);
  CHECK_THAT(wrap_360(-10.0), WithinAbs(350.0, 1e-12));
  CHECK_THAT(wrap_360(725.0), WithinAbs(5.0, 1e-12));
  CHECK(wrap_360(-1e-17) == 0.0);  // rounds to 360 without the guard
  for (double x = -1000.0; x < 1000.0; x += 0.37) {
    const double w = wrap_360(x);
    REQUIRE(w >= 0.0);
    REQUIRE(w < 360.0);
    REQUIRE_THAT(std::remainder(w - x, 360.0), WithinAbs(0.0, 1e-9));
  }
}

TEST_CASE("wrap_180 maps every difference into -180 to 180, -180 left out", "[angles]") {
  CHECK(wrap_180(180.0) == 180.0);
  CHECK(wrap_180(-180.0) == 180.0);
  CHECK_THAT(wrap_180(190.0), WithinAbs(-170.0, 1e-12));
  CHECK_THAT(wrap_180(359.0 - 1.0), WithinAbs(-2.0, 1e-12));
  for (double x = -1000.0; x < 1000.0; x += 0.37) {
    const double w = wrap_180(x);
    REQUIRE(w > -180.0);
    REQUIRE(w <= 180.0);
  }
}

TEST_CASE("courses point north along +X and east along +Y", "[angles]") {
  CHECK_THAT(course_vector(0.0).x(), WithinAbs(1.0, 1e-15));
  CHECK_THAT(course_vector(90.0).y(), WithinAbs(1.0, 1e-15));
  CHECK_THAT(bearing_deg({0.0, -1.0}), WithinAbs(270.0, 1e-12));
  CHECK_THAT(bearing_deg(velocity_vector(3.0, 123.4)), WithinAbs(123.4, 1e-12));
  CHECK_THAT(knots_to_mps(20.0) * 24 * 60, WithinAbs(nm_to_m(8.0), 1e-9));
}
