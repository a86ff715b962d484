#pragma once
// The replay player's frames for `vochart report` and `vochart animate --format html`: PNGs at
// a reduced size, embedded as data URIs or written beside the page in frames/.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "vochart/anim/frame_raster.hpp"
#include "vochart/anim/replay_view.hpp"
#include "vochart/pipeline/inputs.hpp"
#include "vochart/pipeline/progress.hpp"
#include "vochart/report/player.hpp"
#include "vochart/sim/result.hpp"

namespace vochart::pipeline {

/// An embedded player holds at most this many frames (an hour at 5 s, a page of about 65 MB at
/// 640 × 480): a longer run takes a wider spacing, or its frames beside the page.
inline constexpr std::size_t kMaxEmbeddedFrames = 720;

/// How many frames `every_s` apart a run of [0, end_s] has.
std::size_t player_frame_count(double end_s, double every_s);

/// `every_s`, or its smallest whole multiple that keeps a run of end_s to kMaxEmbeddedFrames.
double widened_spacing_s(double every_s, double end_s);

struct PlayerSettings {
  double every_s = 5.0;            ///< simulated seconds between frames
  int fps = 10;                    ///< frames per second at 1×
  anim::FrameSize size{640, 480};  ///< the embedded frames (the page stays small)
  bool frames_beside = false;      ///< write folder/frames/NNNN.png and link them
  std::string palette = "day";
  anim::ReplayViewMode view = anim::ReplayViewMode::Auto;  ///< how the frames frame the run
  /// every_s is a default, not the user's: an embedded player of a longer run takes
  /// widened_spacing_s instead (the page says the spacing).
  bool widen = false;
};

/// InputError, naming `option` and the scenario, unless frames `every_s` apart fall on recorded
/// instants of every input's run (a whole number of its control periods), and, for a player
/// that embeds its frames at a spacing the user chose, a run's duration takes at most
/// kMaxEmbeddedFrames of them: checked before anything is simulated or written.
void check_replay_spacing(const std::vector<ScenarioInput>& inputs, double every_s,
                          std::string_view option, bool embedded_as_given = false);

/// Renders every replay frame on `threads` threads, telling `progress` of each; the key frames
/// become the player's timeline marks.
report::Player build_player(const SimResult& result, const PlayerSettings& settings,
                            const std::filesystem::path& folder, std::size_t threads,
                            const ProgressFn& progress = {});

}  // namespace vochart::pipeline
