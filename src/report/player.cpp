#include "vochart/report/player.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "mustache.hpp"
#include "vochart/core/check.hpp"
#include "vochart/report/html_text.hpp"
#include "vochart/report/narrative.hpp"
#include "vochart/report/page_safety.hpp"
#include "vochart/report/time_text.hpp"

namespace vochart::report {

namespace {

std::string frame_label(const PlayerFrame& f) {
  const std::string t = "t = " + time_text(f.t_s);
  return f.keyframe_label == '\0' ? t : fmt::format("({}) {}", f.keyframe_label, t);
}

}  // namespace

std::string player_image_sources(const Player& player) {
  return player.linked_frames ? "'self' file:" : "";
}

std::string render_player(const Player& player, const SimResult& result,
                          const Templates& templates) {
  VOCHART_CHECK(!player.frames.empty(), "a replay player needs at least one frame");
  nlohmann::json frames = nlohmann::json::array();
  Data keys{Data::type::list};
  for (std::size_t i = 0; i < player.frames.size(); ++i) {
    const PlayerFrame& f = player.frames[i];
    // Labels written here, not by the script, so that the player writes times as the page does.
    nlohmann::json j{{"t", f.t_s}, {"label", bind_units(frame_label(f))}, {"src", f.src}};
    if (f.keyframe_label != '\0') {
      j["key"] = std::string(1, f.keyframe_label);
      Data k;
      k.set("index", std::to_string(i));
      k.set("label", std::string(1, f.keyframe_label));
      k.set("time", time_text(f.t_s));
      keys.push_back(k);
    }
    frames.push_back(std::move(j));
  }
  nlohmann::json events = nlohmann::json::array();
  for (const TimelineEntry& e : timeline(result))
    events.push_back({{"t", e.t_s},
                      {"time", bind_units(time_text(e.t_s))},
                      {"kind", e.kind},
                      {"text", bind_units(e.text)}});
  const nlohmann::json json{
      {"fps", player.fps}, {"frames", std::move(frames)}, {"events", std::move(events)}};

  Data data;
  data.set("count", std::to_string(player.frames.size()));
  data.set("last_index", std::to_string(player.frames.size() - 1));
  data.set("fps", std::to_string(player.fps));
  data.set("every", time_text(player.every_s));
  data.set("speed", time_text(player.every_s * player.fps));
  data.set("width_px", std::to_string(player.width_px));
  data.set("height_px", std::to_string(player.height_px));
  data.set("first_src", player.frames.front().src);
  data.set("first_time", fmt::format("{:.1f}", player.frames.front().t_s));
  data.set("first_label", frame_label(player.frames.front()));
  data.set("keys", keys);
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
