#include "vochart/anim/schedule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/core/check.hpp"
#include "vochart/core/errors.hpp"

namespace vochart::anim {

namespace {

std::string seconds(double t_s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", t_s);
  return text;
}

}  // namespace

void check_frame_spacing(double every_s, double step_s) {
  VOCHART_CHECK(step_s > 0.0, "a recorded step must be positive, got " + std::to_string(step_s));
  const double steps = std::round(every_s / step_s);
  if (steps < 1.0 || std::abs(every_s - steps * step_s) > 1e-9 * std::max(1.0, every_s)) {
    throw InputError("replay frames every " + seconds(every_s) +
                     " are not a whole number of the run's " + seconds(step_s) +
                     " steps: use a multiple of " + seconds(step_s));
  }
}

std::vector<ReplayFrame> frame_schedule(const SimResult& result, double every_s) {
  VOCHART_CHECK(every_s > 0.0 && std::isfinite(every_s),
                "replay frame spacing must be positive, got " + std::to_string(every_s));
  VOCHART_CHECK(!result.instants.empty(), "a run without instants has no replay");
  // Instants sit on a grid of k · step (t = k · Δc unless recorded more sparsely); a frame time
  // off that grid would move to a neighbour and the spacing would jitter.
  const double step_s = result.instants.size() > 1 ? result.instants[1].t_s - result.instants[0].t_s
                                                   : result.scenario.control_period_s;
  check_frame_spacing(every_s, step_s);
  const double end_s = result.instants.back().t_s;
  const double tolerance_s = 1e-6 * step_s;
  std::vector<ReplayFrame> frames;
  for (std::size_t k = 0;; ++k) {
    const double t = static_cast<double>(k) * every_s;
    if (t > end_s + tolerance_s) break;
    const std::size_t i = result.instant_at(t);
    // The last instant of a sparsely recorded run may be off the grid; the grid's own instants
    // are all there.
    VOCHART_CHECK(std::abs(result.instants[i].t_s - t) <= tolerance_s,
                  "no recorded instant at t = " + seconds(t));
    frames.push_back({result.instants[i].t_s, i});
  }
  return frames;
}

std::vector<ReplayMarker> replay_markers(const SimResult& result,
                                         const std::vector<ReplayFrame>& frames) {
  VOCHART_CHECK(!frames.empty(), "a replay without frames has no markers");
  std::vector<ReplayMarker> markers;
  for (const KeyFrame& key : result.keyframes) {
    std::size_t nearest = 0;
    for (std::size_t f = 1; f < frames.size(); ++f) {
      if (std::abs(frames[f].t_s - key.t_s) < std::abs(frames[nearest].t_s - key.t_s)) nearest = f;
    }
    markers.push_back({key.label, key.t_s, nearest, key.reason});
  }
  return markers;
}

KeyFrame replay_keyframe(const SimResult& result, const ReplayFrame& frame) {
  VOCHART_CHECK(frame.instant < result.instants.size(),
                "replay frame instant " + std::to_string(frame.instant) + " outside the run of " +
                    std::to_string(result.instants.size()));
  return KeyFrame{'\0',
                  result.instants[frame.instant].t_s,
                  frame.instant,
                  "replay",
                  KeyFrameKind::Replay,
                  std::nullopt};
}

chart::DisplayList build_replay_frame(const SimResult& result, const ReplayFrame& frame,
                                      const ReplayView& view) {
  chart::KeyFrameOptions options;
  options.fit_bounds = replay_frame_bounds(result, view, frame.instant);
  return chart::build_keyframe(result, replay_keyframe(result, frame), options);
}

}  // namespace vochart::anim
