#pragma once
// Replays of whole runs for training material, from the recorded decisions (the physics runs
// once): an MP4 through ffmpeg, an animated PNG, and/or a stand-alone HTML player.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "vochart/anim/frame_raster.hpp"
#include "vochart/anim/replay_view.hpp"
#include "vochart/pipeline/inputs.hpp"
#include "vochart/pipeline/progress.hpp"
#include "vochart/report/templates.hpp"

namespace vochart::pipeline {

/// Which replay files to write.
struct ReplayFormats {
  bool mp4 = false;
  bool apng = false;
  bool html = false;
  std::string note;  ///< said to the user, e.g. that ffmpeg is missing and APNG is written instead
};

/// "auto" (mp4 and html; apng instead of mp4 without ffmpeg) or a comma list of mp4, apng,
/// html. InputError for webp/gif (named as not written), unknown names, or mp4 without ffmpeg.
ReplayFormats parse_replay_formats(std::string_view spec);

struct AnimateSettings {
  std::filesystem::path output_dir = "output";
  int fps = 10;          ///< playback frames per second
  double every_s = 5.0;  ///< simulated seconds per frame
  ReplayFormats formats;
  anim::FrameSize size{1280, 960};        ///< video and APNG frames
  anim::FrameSize player_size{640, 480};  ///< the HTML player's frames
  bool frames_beside = false;             ///< html: frames/NNNN.png beside the page
  std::string palette = "day";
  anim::ReplayViewMode view = anim::ReplayViewMode::Auto;  ///< fit the whole run or follow
  std::size_t threads = 0;                                 ///< 0: every core
};

/// InputError unless the settings can work (spacing, even MP4 sizes), before anything runs.
void validate(const AnimateSettings& settings);

struct AnimateOutcome {
  std::string name;
  std::filesystem::path folder;
  std::size_t frames = 0;
  anim::ReplayViewMode view = anim::ReplayViewMode::Fit;  ///< as decided for the run (not Auto)
  std::vector<std::string> written;                       ///< file names, e.g. replay.mp4
};

/// Simulates once and writes output_dir/<name>/replay.{mp4,png,html} as asked; `progress`
/// hears of each frame.
AnimateOutcome animate_scenario(const ScenarioInput& input, const AnimateSettings& settings,
                                const report::Templates& templates,
                                const ProgressFn& progress = {});

}  // namespace vochart::pipeline
