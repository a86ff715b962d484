#include "vochart/anim/replay_view.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/core/check.hpp"
#include "vochart/core/errors.hpp"

namespace vochart::anim {

namespace {

constexpr std::array<std::pair<std::string_view, ReplayViewMode>, 3> kModes{{
    {"auto", ReplayViewMode::Auto},
    {"fit", ReplayViewMode::Fit},
    {"follow", ReplayViewMode::Follow},
}};

// Without targets there is nothing to keep in range: a nautical mile around the own ship.
constexpr double kLoneFollowRadiusM = 1852.0;

struct Radii {
  double smallest_m = 0.0;
  double largest_m = 0.0;
};

Radii safety_radii(const Scenario& s) {
  if (s.targets.empty()) return {};
  Radii r{s.targets.front().radius_m, s.targets.front().radius_m};
  for (const TargetSpec& t : s.targets) {
    r.smallest_m = std::min(r.smallest_m, t.radius_m);
    r.largest_m = std::max(r.largest_m, t.radius_m);
  }
  return r;
}

}  // namespace

ReplayViewMode parse_replay_view(std::string_view text, std::string_view option) {
  for (const auto& [name, mode] : kModes) {
    if (text == name) return mode;
  }
  throw InputError(std::string(option) + ": want auto, fit or follow, got '" + std::string(text) +
                   "'");
}

std::string_view replay_view_name(ReplayViewMode mode) {
  for (const auto& [name, m] : kModes) {
    if (m == mode) return name;
  }
  return "?";
}

ReplayView plan_replay_view(const SimResult& result, ReplayViewMode requested) {
  VOCHART_CHECK(!result.instants.empty(), "a run without instants has no replay");
  const Scenario& s = result.scenario;
  const Radii radii = safety_radii(s);
  ReplayView view;
  // Every recorded instant, not a sample: the box is made once per replay.
  double farthest_m = 0.0;
  for (const Instant& in : result.instants) {
    const Eigen::Vector2d own(in.own.x_m, in.own.y_m);
    view.whole_run.include(own, chart::kViewMarginRadii * radii.largest_m);
    for (std::size_t i = 0; i < in.targets.size(); ++i) {
      const Eigen::Vector2d& p = in.targets[i].position_m;
      view.whole_run.include(p, chart::kViewMarginRadii * s.targets[i].radius_m);
      farthest_m = std::max(farthest_m, (p - own).norm());
    }
  }
  const double range_m =
      s.avoidance.action_range_m ? std::min(*s.avoidance.action_range_m, farthest_m) : farthest_m;
  view.follow_radius_m =
      s.targets.empty() ? kLoneFollowRadiusM : range_m + chart::kViewMarginRadii * radii.largest_m;

  view.mode = requested;
  if (requested == ReplayViewMode::Auto) {
    auto mm_per_m = [&](const chart::WorldBounds& box) {
      chart::KeyFrameOptions options;
      options.fit_bounds = box;
      return chart::keyframe_viewport(result, options).mm_per_m();
    };
    const double fit_mm_per_m = mm_per_m(view.whole_run);
    chart::WorldBounds follow_box;
    follow_box.include({0.0, 0.0}, view.follow_radius_m);
    const bool fit_too_small = radii.smallest_m * fit_mm_per_m < kMinFitRadiusMm;
    view.mode = fit_too_small && mm_per_m(follow_box) > fit_mm_per_m ? ReplayViewMode::Follow
                                                                     : ReplayViewMode::Fit;
  }
  return view;
}

chart::WorldBounds replay_frame_bounds(const SimResult& result, const ReplayView& view,
                                       std::size_t instant) {
  VOCHART_CHECK(instant < result.instants.size(), "replay instant " + std::to_string(instant) +
                                                      " outside the run of " +
                                                      std::to_string(result.instants.size()));
  VOCHART_CHECK(view.mode != ReplayViewMode::Auto, "a replay view must be planned before use");
  if (view.mode == ReplayViewMode::Fit) return view.whole_run;
  const OwnShipState& own = result.instants[instant].own;
  chart::WorldBounds box;
  box.include({own.x_m, own.y_m}, view.follow_radius_m);
  return box;
}

}  // namespace vochart::anim
