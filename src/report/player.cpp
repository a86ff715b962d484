#include "vochart/report/player.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <vector>

#include "mustache.hpp"
#include "vochart/core/check.hpp"
#include "vochart/report/html_text.hpp"
#include "vochart/report/narrative.hpp"
#include "vochart/report/page_safety.hpp"
#include "vochart/report/time_text.hpp"

namespace vochart::report {

namespace {

// A mark's label goes on the first row whose last label is at least this far before it (a
// fraction of the timeline), so that key frames a few frames apart do not print over each other.
constexpr double kMarkerRowSpacing = 0.06;

// The row of each fraction (in time order, as the key frames are).
std::vector<std::size_t> marker_rows(const std::vector<double>& fractions) {
  std::vector<double> row_ends;
  std::vector<std::size_t> rows;
  for (const double f : fractions) {
    std::size_t row = 0;
    while (row < row_ends.size() && f - row_ends[row] < kMarkerRowSpacing) ++row;
    if (row == row_ends.size()) row_ends.push_back(f);
    row_ends[row] = f;
    rows.push_back(row);
  }
  return rows;
}

std::string frame_label(const PlayerFrame& f) { return "t = " + time_text(f.t_s); }

}  // namespace

std::string player_image_sources(const Player& player) {
  return player.linked_frames ? "'self' file:" : "";
}

std::string render_player(const Player& player, const SimResult& result,
                          const Templates& templates) {
  VOCHART_CHECK(!player.frames.empty(), "a replay player needs at least one frame");
  nlohmann::json frames = nlohmann::json::array();
  // Labels written here, not by the script, so that the player writes times as the page does.
  for (const PlayerFrame& f : player.frames)
    frames.push_back({{"t", f.t_s}, {"label", bind_units(frame_label(f))}, {"src", f.src}});
  const std::size_t last = player.frames.size() - 1;
  std::vector<double> fractions;
  for (const PlayerMarker& m : player.markers) {
    VOCHART_CHECK(m.frame <= last, fmt::format("key frame ({}) marks frame {} of a replay of {}",
                                               m.label, m.frame, player.frames.size()));
    fractions.push_back(last == 0 ? 0.0 : static_cast<double>(m.frame) / static_cast<double>(last));
  }
  const std::vector<std::size_t> rows = marker_rows(fractions);
  nlohmann::json markers = nlohmann::json::array();
  Data keys{Data::type::list};
  std::size_t row_count = 0;
  std::string key_list;  // "(a), (b), (c) and (d)"
  for (std::size_t i = 0; i < player.markers.size(); ++i) {
    const PlayerMarker& m = player.markers[i];
    markers.push_back({{"key", std::string(1, m.label)},
                       {"t", m.t_s},
                       {"time", bind_units(time_text(m.t_s))},
                       {"frame", m.frame}});
    Data k;
    k.set("index", std::to_string(m.frame));
    k.set("label", std::string(1, m.label));
    k.set("time", time_text(m.t_s));
    k.set("frame_time", time_text(player.frames[m.frame].t_s));
    k.set("reason", m.reason);
    k.set("fraction", fmt::format("{:.4f}", fractions[i]));
    const double top_em = 1.2 + 1.9 * static_cast<double>(rows[i]);
    k.set("top_em", fmt::format("{:.1f}", top_em));
    k.set("tick_em", fmt::format("{:.1f}", top_em - 0.9));
    keys.push_back(k);
    key_list += (i == 0                           ? ""
                 : i + 1 == player.markers.size() ? " and "
                                                  : ", ") +
                fmt::format("({})", m.label);
    row_count = std::max(row_count, rows[i] + 1);
  }
  nlohmann::json events = nlohmann::json::array();
  for (const TimelineEntry& e : timeline(result))
    events.push_back({{"t", e.t_s},
                      {"time", bind_units(time_text(e.t_s))},
                      {"kind", e.kind},
                      {"text", bind_units(e.text)}});
  const nlohmann::json json{{"fps", player.fps},
                            {"frames", std::move(frames)},
                            {"markers", std::move(markers)},
                            {"events", std::move(events)}};

  Data data;
  data.set("count", std::to_string(player.frames.size()));
  data.set("last_index", std::to_string(last));
  data.set("fps", std::to_string(player.fps));
  data.set("every", time_text(player.every_s));
  data.set("speed", time_text(player.every_s * player.fps));
  data.set("width_px", std::to_string(player.width_px));
  data.set("height_px", std::to_string(player.height_px));
  data.set("first_src", player.frames.front().src);
  data.set("first_time", fmt::format("{:.1f}", player.frames.front().t_s));
  data.set("first_label", frame_label(player.frames.front()));
  data.set("keys", keys);
  data.set("has_keys", !player.markers.empty());
  data.set("key_list", key_list);
  data.set("timeline_em", fmt::format("{:.1f}", 1.2 + 1.9 * static_cast<double>(row_count)));
  data.set("json", json_for_script(json.dump()));
  return render_template(templates.player, data, "player.html.mustache");
}

std::string render_replay_page(const Player& player, const SimResult& result,
                               const Templates& templates, const std::string& origin,
                               const std::string& tool_version) {
  const bool pass = result.verdict.pass();
  const std::string verdict = verdict_text(result);
  Data data;
  data.set("style", templates.style);
  data.set("tool_version", tool_version);
  data.set("title", result.scenario.title.empty() ? result.scenario.name : result.scenario.title);
  data.set("verdict", verdict);
  data.set("verdict_class", pass ? "pass" : "fail");
  data.set("origin", origin);
  data.set("seed", std::to_string(result.scenario.seed));
  data.set("img_src_extra", player_image_sources(player));
  data.set("player", render_player(player, result, templates));
  return with_script_hashes(render_template(templates.replay_page, data, "replay.html.mustache"));
}

}  // namespace vochart::report
