#pragma once
// The frames of a replay: which recorded instants to draw, where the key frames fall among them,
// and the chart of each. Nothing here re-runs the physics; a frame is a chart of an instant
// SimResult already holds.

#include <cstddef>
#include <string>
#include <vector>

#include "vochart/anim/replay_view.hpp"
#include "vochart/chart/display_list.hpp"
#include "vochart/sim/result.hpp"

namespace vochart::anim {

/// One frame of a replay.
struct ReplayFrame {
  double t_s = 0.0;         ///< the instant's time, k · every_s
  std::size_t instant = 0;  ///< index into SimResult::instants
};

/// InputError unless `every_s` is a whole number (at least one) of the recorded step `step_s`,
/// so that frames every_s apart fall on recorded instants.
void check_frame_spacing(double every_s, double step_s);

/// Frames exactly every `every_s` seconds from 0 to the last multiple of every_s the run
/// reached, so that playback time runs evenly; key frames are not inserted (see replay_markers).
/// InputError when every_s is not a whole number of the run's recorded steps
/// (check_frame_spacing); PreconditionError unless every_s > 0 and the run has instants.
std::vector<ReplayFrame> frame_schedule(const SimResult& result, double every_s);

/// A key frame of the run as a mark on the replay's timeline.
struct ReplayMarker {
  char label = 'a';
  double t_s = 0.0;       ///< the key frame's own time
  std::size_t frame = 0;  ///< the frame nearest it (the earlier one on a tie)
  std::string reason;     ///< the key frame's reason
};

/// One marker per key frame of `result`, in label order, each at the frame of `frames` nearest
/// its time. PreconditionError for an empty schedule.
std::vector<ReplayMarker> replay_markers(const SimResult& result,
                                         const std::vector<ReplayFrame>& frames);

/// The key frame a replay frame is drawn as: label '\0', so the chart shows only the time.
KeyFrame replay_keyframe(const SimResult& result, const ReplayFrame& frame);

/// The frame's chart: chart::build_keyframe of replay_keyframe (a kKeyFrameWidthMm ×
/// kKeyFrameHeightMm page) fitted to replay_frame_bounds of `view`.
chart::DisplayList build_replay_frame(const SimResult& result, const ReplayFrame& frame,
                                      const ReplayView& view);

}  // namespace vochart::anim
