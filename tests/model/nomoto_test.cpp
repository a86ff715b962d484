#include <catch2/catch.hpp>
#include <cmath>

#include "vochart/model/ship_model.hpp"

using namespace vochart;
using Catch::Matchers::WithinAbs;

TEST_CASE("the Nomoto yaw follows its analytic step response", "[model][nomoto][analytic]") {
  // Rudder held at δ (δd = δ, so the steering gear is at rest): r(t) = Kδ(1 − e^(−t/T)),
  // ψ(t) = ψ0 + Kδ(t − T(1 − e^(−t/T))), x(t) from the course integral done numerically below.
  const ShipModel m = *find_ship_model("tian2015");
  const double K = m.dynamics.nomoto_gain_per_s, T = m.dynamics.nomoto_time_constant_s;
  const double delta = 0.05;  // small, so the course changes slowly and the test stays precise
  OwnShipState s;
  s.rudder_deg = delta;
  const double h = 0.01;
  for (int k = 1; k <= 500; ++k) {
    s = integrate_rk4(s, m.dynamics, 5.0, delta, h);
    const double t = k * h;
    const double r = K * delta * (1.0 - std::exp(-t / T));
    const double psi = K * delta * (t - T * (1.0 - std::exp(-t / T)));
    REQUIRE_THAT(s.yaw_rate_dps, WithinAbs(r, 1e-8));
    REQUIRE_THAT(s.course_deg, WithinAbs(psi, 1e-8));
  }
}

TEST_CASE("the steering gear approaches the demanded rudder with time constant tau",
          "[model][steering]") {
  const ShipModel m = *find_ship_model("tian2015");
  OwnShipState s;
  const double tau = m.dynamics.steering_time_constant_s;
  for (int k = 1; k <= 300; ++k) {
    s = integrate_rk4(s, m.dynamics, 5.0, 10.0, 0.01);
    REQUIRE_THAT(s.rudder_deg, WithinAbs(10.0 * (1.0 - std::exp(-k * 0.01 / tau)), 1e-8));
  }
}

TEST_CASE("the rudder never passes its limit and a rate limit bounds its speed",
          "[model][steering]") {
  ShipModel m = *find_ship_model("tian2015");
  m.dynamics.rudder_rate_limit_dps = 2.3;
  OwnShipState s;
  for (int k = 1; k <= 200; ++k) {
    const double before = s.rudder_deg;
    s = integrate_rk4(s, m.dynamics, 5.0, 90.0, 0.1);
    REQUIRE(s.rudder_deg - before <= m.dynamics.rudder_rate_limit_dps * 0.1 + 1e-12);
    REQUIRE(s.rudder_deg <= m.dynamics.rudder_limit_deg);
  }
  CHECK_THAT(s.rudder_deg, WithinAbs(m.dynamics.rudder_limit_deg, 1e-9));
}

TEST_CASE("the own ship sails straight at its course and speed with the rudder amidships",
          "[model][kinematics]") {
  const ShipModel m = *find_ship_model("tian2015");
  OwnShipState s;
  s.course_deg = 30.0;
  for (int k = 0; k < 1000; ++k) s = integrate_rk4(s, m.dynamics, 6.0, 0.0, 0.01);
  CHECK_THAT(s.x_m, WithinAbs(60.0 * std::cos(30.0 * M_PI / 180.0), 1e-9));
  CHECK_THAT(s.y_m, WithinAbs(60.0 * std::sin(30.0 * M_PI / 180.0), 1e-9));
}

TEST_CASE("presets are found by name and unknown names are not", "[model][presets]") {
  CHECK(find_ship_model("tian2015")->dynamics.nomoto_gain_per_s == 26.0);
  CHECK(find_ship_model("tian2015")->autopilot.kd == 0.9);
  CHECK_FALSE(find_ship_model("titanic").has_value());
  CHECK(ship_model_names() == std::vector<std::string>{"tian2015"});
}

TEST_CASE("a run of RK4 steps equals repeated single steps", "[model][kinematics]") {
  const ShipModel m = *find_ship_model("tian2015");
  OwnShipState a, b;
  a.course_deg = b.course_deg = 355.0;  // the turn crosses north
  for (int control = 0; control < 50; ++control) {
    Rk4Run run(b, m.dynamics, 6.0, 2.0, 0.01);
    for (int i = 0; i < 10; ++i) {
      const Eigen::Vector2d position = run.step();
      a = integrate_rk4(a, m.dynamics, 6.0, 2.0, 0.01);
      REQUIRE_THAT(position.x(), WithinAbs(a.x_m, 1e-9));
      REQUIRE_THAT(position.y(), WithinAbs(a.y_m, 1e-9));
    }
    b = run.state();
    REQUIRE_THAT(b.course_deg, WithinAbs(a.course_deg, 1e-9));
    REQUIRE_THAT(b.yaw_rate_dps, WithinAbs(a.yaw_rate_dps, 1e-9));
    REQUIRE_THAT(b.rudder_deg, WithinAbs(a.rudder_deg, 1e-9));
  }
  CHECK(a.course_deg < 355.0);  // it did cross north
}
