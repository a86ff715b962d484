#pragma once
// The checks a scenario passes after each block is read, private to io/: the limits of
// vochart/io/limits.hpp, the ranges where numbers mean something, and whether the parameter set
// can run at all (step counts, whole multiples, a course loop that does not diverge). Each
// failure is a located ScenarioError that names the limit or the reason.

#include <cstddef>

#include "vochart/sim/scenario.hpp"
#include "yaml_reader.hpp"

namespace vochart::io {

/// Durations, step counts and their ratios (root reader; the timing fields already read).
void check_timing(const YamlReader& root, const Scenario& s);
/// Start position, course and speed of a ship (its own reader).
void check_ship(const YamlReader& ship, const ShipSpec& spec);
/// The target count before the targets are read (root reader).
void check_target_count(const YamlReader& root, std::size_t count);
/// The work of the whole run, (targets + 1) × integration steps (root reader).
void check_work(const YamlReader& root, const Scenario& s);
/// A safety radius at `key` of `r`.
void check_radius(const YamlReader& r, const char* key, double radius_m);
/// Noise and avoidance settings (their readers; `r.node()` may be absent).
void check_noise(const YamlReader& noise, const CourseNoise& n);
void check_avoidance(const YamlReader& avoidance, const AvoidanceSettings& a);
/// One waypoint of `own_ship.route` (its reader: a mapping or a pair) within the coordinate limit.
void check_waypoint(const YamlReader& waypoint, const Eigen::Vector2d& position_m);
/// Own-ship model ranges, then whether RK4 and the autopilot are stable at the scenario's
/// integration step and control period (own-ship reader, the root for locating timing keys).
void check_model(const YamlReader& root, const YamlReader& own, const Scenario& s);
/// Geographic origin and view.
void check_origin(const YamlReader& origin, const GeoOrigin& o);
void check_view(const YamlReader& view, const ViewSettings& v);

}  // namespace vochart::io
