#pragma once
// The own ship's route (`own_ship.route`, docs/scenario-format.md): legs from the start position
// through the waypoints, or the line of the initial course when there are none. A RouteFollower
// keeps the leg being sailed, measures the cross-track error and gives the line-of-sight course
// back to the route (docs/colreg.md, "Route keeping").

#include <Eigen/Core>
#include <vector>

namespace vochart {

class Route {
 public:
  /// The route from `start_m` through `waypoints_m` (north/east metres); with none, the line
  /// from the start along `initial_course_deg`. The last leg extends beyond its waypoint.
  Route(const Eigen::Vector2d& start_m, double initial_course_deg,
        const std::vector<Eigen::Vector2d>& waypoints_m);

  std::size_t legs() const { return course_deg_.size(); }
  const Eigen::Vector2d& leg_start(std::size_t leg) const { return points_[leg]; }
  /// The leg's direction, in [0, 360).
  double leg_course_deg(std::size_t leg) const { return course_deg_[leg]; }
  /// The leg's length (infinite for the last).
  double leg_length_m(std::size_t leg) const { return length_m_[leg]; }
  /// Where `p` lies against the leg: along it from its start, and across it (+ to starboard of
  /// its direction), in metres.
  Eigen::Vector2d along_and_across_m(std::size_t leg, const Eigen::Vector2d& p) const;
  /// Every point of the route: the start, then the waypoints.
  const std::vector<Eigen::Vector2d>& points() const { return points_; }

 private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<double> course_deg_;
  std::vector<double> length_m_;
};

/// Where the own ship is along its route. The leg advances once the ship has passed the
/// perpendicular at its end waypoint (never back), so a ship pushed off by an avoiding
/// manoeuvre keeps the leg it was on.
class RouteFollower {
 public:
  explicit RouteFollower(Route route) : route_(std::move(route)) {}

  /// Advances the leg for the position and returns the signed cross-track error (+ to starboard
  /// of the leg's direction).
  double update(const Eigen::Vector2d& position_m);
  /// The line-of-sight course back to the active leg (Fossen's lookahead-based steering):
  /// leg course − atan(cross-track / lookahead), for the position of the last update.
  double los_course_deg(double lookahead_m) const;

  std::size_t leg() const { return leg_; }
  double cross_track_m() const { return cross_track_m_; }
  const Route& route() const { return route_; }

 private:
  Route route_;
  std::size_t leg_ = 0;
  double cross_track_m_ = 0.0;
};

}  // namespace vochart
