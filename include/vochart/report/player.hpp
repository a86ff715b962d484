#pragma once
// The replay player (templates/player.html.mustache): one image stepping through a run's replay
// frames, with play/pause, a slider, speed, the key frames as marks on the slider's timeline
// that jump to the frame nearest each, the time and the events near it. The frames come in as
// data URIs (one self-contained file) or relative links.

#include <cstddef>
#include <string>
#include <vector>

#include "vochart/report/templates.hpp"
#include "vochart/sim/result.hpp"

namespace vochart::report {

struct PlayerFrame {
  double t_s = 0.0;
  std::string src;  ///< data:image/png;base64,… or a path relative to the page
};

/// A key frame on the timeline: a mark and a button that seeks to `frame`.
struct PlayerMarker {
  char label = 'a';
  double t_s = 0.0;       ///< the key frame's time (the frame's may differ by half a spacing)
  std::size_t frame = 0;  ///< index into Player::frames
  std::string reason;
};

struct Player {
  std::vector<PlayerFrame> frames;  ///< evenly spaced, every_s apart
  std::vector<PlayerMarker> markers;
  int fps = 10;          ///< frames per second at 1×
  double every_s = 5.0;  ///< simulated seconds between frames
  int width_px = 0;      ///< the frames' size
  int height_px = 0;
  bool linked_frames = false;  ///< srcs are relative links: the page's CSP must allow them
};

/// The player's <section id="replay"> (HTML, scripts inline). Throws PreconditionError for a
/// player without frames or with a marker at no frame.
std::string render_player(const Player& player, const SimResult& result,
                          const Templates& templates);

/// A stand-alone page holding only the player (templates/replay.html.mustache).
std::string render_replay_page(const Player& player, const SimResult& result,
                               const Templates& templates, const std::string& origin,
                               const std::string& tool_version);

/// The Content-Security-Policy sources, after `data:`, that the player's images need.
std::string player_image_sources(const Player& player);

}  // namespace vochart::report
