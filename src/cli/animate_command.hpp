#pragma once
// `vochart animate`: replays of whole runs for training material (MP4, animated PNG, HTML).

#include <CLI/CLI.hpp>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "options.hpp"

namespace vochart::cli {

struct AnimateOptions {
  InputOptions inputs;
  std::filesystem::path output_dir = "output";
  int fps = 10;                   ///< playback frames per second
  std::optional<double> every_s;  ///< simulated seconds per frame (default 5)
  std::optional<double> speed;    ///< simulated seconds per second of playback: every = speed/fps
  std::string formats = "auto";   ///< mp4, apng, html (comma-separated); auto: mp4 (or apng), html
  std::string size = "1280x960";  ///< video and APNG frames, WxH px; not 4:3 is letterboxed
  std::string player_size = "640x480";  ///< the HTML player's frames
  bool frames_beside = false;  ///< html: frames/NNNN.png beside replay.html instead of data URIs
  std::string palette = "day";
  std::string view = "auto";  ///< auto, fit or follow
  std::size_t jobs = 0;       ///< 0: every core
};

CLI::App* add_animate_subcommand(CLI::App& app, AnimateOptions& options);

/// One line per scenario on stdout. InputError on bad options, before anything is simulated.
int run_animate(const AnimateOptions& options);

}  // namespace vochart::cli
