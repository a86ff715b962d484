// The replay player's key-frame marks: one button per key frame on the timeline, seeking to the
// frame it names; frames themselves carry only their time.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "report_fixture.hpp"
#include "vochart/core/check.hpp"
#include "vochart/report/html_text.hpp"
#include "vochart/report/player.hpp"
#include "vochart/report/time_text.hpp"

using namespace vochart;

namespace {

report::Player player_of(std::size_t frames, const std::vector<report::PlayerMarker>& markers) {
  report::Player p;
  for (std::size_t i = 0; i < frames; ++i)
    p.frames.push_back({5.0 * static_cast<double>(i), "data:image/png;base64,AAAA"});
  p.every_s = 5.0;
  p.markers = markers;
  p.width_px = 64;
  p.height_px = 48;
  return p;
}

struct Mark {
  std::string label;
  std::size_t frame = 0;
  double top_em = 0.0;
  double fraction = 0.0;
};

// The text between `open` and the next `close` after `from`, within one tag ending at `tag_end`.
std::string between(const std::string& html, std::size_t from, std::size_t tag_end,
                    const std::string& open, const std::string& close) {
  const auto a = html.find(open, from);
  REQUIRE(a < tag_end);
  const auto b = html.find(close, a + open.size());
  REQUIRE(b < tag_end);
  return html.substr(a + open.size(), b - a - open.size());
}

// Every key button of the player's HTML, read back from its attributes (no std::regex: GCC 12
// warns inside it under the sanitizers).
std::vector<Mark> marks_in(const std::string& html) {
  const std::string button = R"(<button type="button" class="player-key" data-frame=")";
  std::vector<Mark> out;
  for (auto at = html.find(button); at != std::string::npos; at = html.find(button, at + 1)) {
    const auto tag_end = html.find('>', at);
    REQUIRE(tag_end != std::string::npos);
    const std::string frame = between(html, at, tag_end, "data-frame=\"", "\"");
    const std::string key = between(html, at, tag_end, "data-key=\"", "\"");
    const std::string top = between(html, at, tag_end, "position: absolute; top: ", "em;");
    const std::string fraction = between(html, at, tag_end, "(100% - 16px) * ", ")");
    out.push_back({key, std::stoul(frame), std::stod(top), std::stod(fraction)});
  }
  return out;
}

nlohmann::json player_data(const std::string& html) {
  const std::string open = "id=\"player-data\">";
  const auto at = html.find(open);
  REQUIRE(at != std::string::npos);
  const auto end = html.find("</script>", at);
  return nlohmann::json::parse(html.substr(at + open.size(), end - at - open.size()));
}

}  // namespace

TEST_CASE("each key frame is a mark on the player's timeline that seeks to its frame",
          "[report][player]") {
  const SimResult r = simulate(test::paper(1));
  const report::Player p = player_of(181, {{'a', 0.0, 0, "start"},
                                           {'b', 122.8, 25, "first action"},
                                           {'c', 400.2, 80, "clear of TS1"},
                                           {'d', 897.0, 179, "all passed"}});
  const std::string html = report::render_player(p, r, report::load_templates(std::nullopt));
  const std::vector<Mark> marks = marks_in(html);
  REQUIRE(marks.size() == 4);
  const char* labels[] = {"a", "b", "c", "d"};
  for (std::size_t i = 0; i < 4; ++i) {
    INFO("mark " << labels[i]);
    CHECK(marks[i].label == labels[i]);
    CHECK(marks[i].frame == p.markers[i].frame);
    CHECK(marks[i].fraction ==
          Approx(static_cast<double>(p.markers[i].frame) / 180.0).margin(1e-4));
    CHECK(marks[i].top_em == Approx(1.2));  // far apart: one row
  }
  // In the page's time format (docs/reports.md), number and unit bound by no-break spaces.
  const std::string title = "title=\"key frame (b) at t = " + report::bind_units(time_text(122.8)) +
                            ": first action (frame at " + report::bind_units(time_text(125.0)) +
                            ")\"";
  CHECK(html.find(title) != std::string::npos);
  CHECK(html.find("The marks (a), (b), (c) and (d) under the timeline are the key frames") !=
        std::string::npos);
  // The script's data: frames with times only, the marks with the frames they seek to.
  const nlohmann::json data = player_data(html);
  REQUIRE(data["frames"].size() == 181);
  for (const auto& f : data["frames"]) CHECK_FALSE(f.contains("key"));
  REQUIRE(data["markers"].size() == 4);
  CHECK(data["markers"][1]["key"] == "b");
  CHECK(data["markers"][1]["frame"] == 25);
  CHECK(data["markers"][1]["t"] == 122.8);
}

TEST_CASE("marks of key frames close together are stacked, not printed over each other",
          "[report][player]") {
  const SimResult r = simulate(test::paper(1));
  const report::Player p = player_of(
      721, {{'a', 0.0, 0, "a"}, {'b', 5.0, 1, "b"}, {'c', 10.0, 2, "c"}, {'d', 3000.0, 600, "d"}});
  const std::string html = report::render_player(p, r, report::load_templates(std::nullopt));
  const std::vector<Mark> marks = marks_in(html);
  REQUIRE(marks.size() == 4);
  CHECK(marks[0].top_em < marks[1].top_em);
  CHECK(marks[1].top_em < marks[2].top_em);
  CHECK(marks[3].top_em == marks[0].top_em);  // far from the others: back on the first row
  // The timeline is tall enough for the three rows.
  CHECK(html.find("height: 6.9em;") != std::string::npos);
}

TEST_CASE("a player without key frames has no marks and does not mention them",
          "[report][player]") {
  const SimResult r = simulate(test::paper(1));
  const std::string html =
      report::render_player(player_of(10, {}), r, report::load_templates(std::nullopt));
  CHECK(marks_in(html).empty());
  CHECK(html.find("class=\"player-key\"") == std::string::npos);
  CHECK(html.find("The marks") == std::string::npos);
  CHECK(player_data(html)["markers"].empty());
}

TEST_CASE("a mark at a frame the player does not have is refused", "[report][player]") {
  const SimResult r = simulate(test::paper(1));
  CHECK_THROWS_AS(report::render_player(player_of(10, {{'a', 0.0, 10, "a"}}), r,
                                        report::load_templates(std::nullopt)),
                  PreconditionError);
}
