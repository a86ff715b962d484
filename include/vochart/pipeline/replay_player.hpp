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

struct PlayerSettings {
  double every_s = 5.0;            ///< simulated seconds between frames
  int fps = 10;                    ///< frames per second at 1×
  anim::FrameSize size{640, 480};  ///< the embedded frames (the page stays small)
  bool frames_beside = false;      ///< write folder/frames/NNNN.png and link them
  std::string palette = "day";
  anim::ReplayViewMode view = anim::ReplayViewMode::Auto;  ///< how the frames frame the run
};

/// InputError, naming `option` and the scenario, unless frames `every_s` apart fall on recorded
/// instants of every input's run (a whole number of its control periods): checked before
/// anything is simulated or written.
void check_replay_spacing(const std::vector<ScenarioInput>& inputs, double every_s,
                          std::string_view option);

/// Renders every replay frame on `threads` threads, telling `progress` of each; the key frames
/// become the player's timeline marks.
report::Player build_player(const SimResult& result, const PlayerSettings& settings,
                            const std::filesystem::path& folder, std::size_t threads,
                            const ProgressFn& progress = {});

}  // namespace vochart::pipeline
