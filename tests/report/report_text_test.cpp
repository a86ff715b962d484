// How pages write numbers: each value kept on one line with its unit, every time in the one
// format of docs/reports.md, on the pages of every shipped scenario and of generated encounters.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "report/report_fixture.hpp"
#include "support/generated_encounters.hpp"
#include "support/shipped_scenarios.hpp"
#include "vochart/report/html_text.hpp"
#include "vochart/report/player.hpp"

using namespace vochart;
using namespace vochart::test;

namespace {

const std::string kNbsp = "\xC2\xA0";

std::string nbsp(std::string text) {
  for (auto at = text.find(' '); at != std::string::npos; at = text.find(' ', at + 1))
    text.replace(at, 1, kNbsp);
  return text;
}

// The page without what a reader never sees as text: the style sheet, executable scripts and the
// images' data. The player's JSON (labels it shows) and attributes (alt, title) stay.
std::string visible_text(std::string html) {
  const auto cut = [&](const std::string& open, const std::string& close, bool keep_json) {
    for (auto at = html.find(open); at != std::string::npos; at = html.find(open, at)) {
      const auto end = html.find(close, at);
      if (end == std::string::npos) break;
      if (keep_json && html.substr(at, 60).find("application/json") != std::string::npos) {
        at = end;
        continue;
      }
      html.erase(at, end + close.size() - at);
    }
  };
  cut("<style>", "</style>", false);
  cut("<script", "</script>", true);
  cut("data:image/", "\"", false);
  return html;
}

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// Every plain space with a digit before it and a unit after it ("500 m", "95 %", "2 min"), or a
// slash between two numbers ("2205 / 500"): the places a line could break inside a value.
std::vector<std::string> wrappable_values(const std::string& text) {
  static const std::vector<std::string> units{"m", "km", "NM", "s",   "min", "h",  "kn",
                                              "%", "°",  "R",  "m/s", "mm",  "px", "dpi"};
  std::vector<std::string> found;
  for (std::size_t i = 1; i + 1 < text.size(); ++i) {
    if (text[i] != ' ' || !is_digit(text[i - 1])) continue;
    std::size_t end = i + 1;
    while (end < text.size() && std::string(" <,;:)\"&.").find(text[end]) == std::string::npos)
      ++end;
    const std::string word = text.substr(i + 1, end - i - 1);
    const bool slash =
        text.compare(i + 1, 2, "/ ") == 0 && i + 3 < text.size() && is_digit(text[i + 3]);
    bool unit = false;
    for (const std::string& u : units) unit = unit || word == u;
    if (unit || slash) found.push_back(text.substr(i > 20 ? i - 20 : 0, 40));
  }
  return found;
}

// Every time on the page ("<number> s" with a bound space) that the one format cannot write:
// a decimal at or above 10 s or with more than one decimal, or 60 s and more outside the
// brackets that follow a clock ("2 min 03 s (123 s)").
std::vector<std::string> stray_times(const std::string& text) {
  std::vector<std::string> found;
  const std::string unit = kNbsp + "s";
  for (auto at = text.find(unit); at != std::string::npos; at = text.find(unit, at + 1)) {
    const std::size_t after = at + unit.size();
    if (after < text.size() && std::isalnum(static_cast<unsigned char>(text[after]))) continue;
    std::size_t start = at;
    while (start > 0 && (is_digit(text[start - 1]) || text[start - 1] == '.')) --start;
    if (start == at) continue;
    const std::string number = text.substr(start, at - start);
    const auto dot = number.find('.');
    const double value = std::stod(number);
    const auto preceded_by = [&](const std::string& what) {
      return start >= what.size() && text.compare(start - what.size(), what.size(), what) == 0;
    };
    const bool bracketed = preceded_by("(") || preceded_by("(\xE2\x88\x92");
    const bool bad_decimal =
        dot != std::string::npos && (value >= 10.0 || number.size() - dot != 2);
    const bool bad_whole = dot == std::string::npos && value >= 60.0 && !bracketed;
    if (bad_decimal || bad_whole) found.push_back(text.substr(start >= 30 ? start - 30 : 0, 60));
  }
  return found;
}

report::Player player_for(const SimResult& r) {
  report::Player p;
  p.every_s = 60.0;
  for (double t = 0.0; t <= r.scenario.duration_s; t += p.every_s)
    p.frames.push_back({t, "data:image/png;base64,AAAA"});
  for (const KeyFrame& k : r.keyframes) {
    const auto nearest = static_cast<std::size_t>(std::lround(k.t_s / p.every_s));
    p.markers.push_back({k.label, k.t_s, std::min(nearest, p.frames.size() - 1), k.reason});
  }
  p.width_px = 64;
  p.height_px = 48;
  return p;
}

void check_page_text(const SimResult& r, const std::string& origin) {
  report::ScenarioPage page = page_for(r);
  page.origin = origin;
  page.replay = player_for(r);
  const std::string text =
      visible_text(report::render_scenario_page(page, report::load_templates(std::nullopt)));
  INFO(origin);
  CHECK(wrappable_values(text) == std::vector<std::string>{});
  // The scenario's own words (its description) are shown as its author wrote them.
  std::string ours = text;
  const auto description = ours.find("<p id=\"description\">");
  if (description != std::string::npos)
    ours.erase(description, ours.find("</p>", description) - description);
  CHECK(stray_times(ours) == std::vector<std::string>{});
  CHECK(text.find("(s)") == std::string::npos);  // no column left in bare seconds
}

}  // namespace

TEST_CASE("a number and its unit are bound by no-break spaces, words and escapes untouched",
          "[report][text]") {
  CHECK(report::bind_units("TS2 2205 / 500 m") == "TS2 " + nbsp("2205 / 500 m"));
  CHECK(report::bind_units("closest TS2 505 m (R 500 m)") ==
        "closest TS2 " + nbsp("505 m") + " (R " + nbsp("500 m)"));
  CHECK(report::bind_units("(b) t = 2 min 03 s (123 s): the own ship") ==
        "(b) " + nbsp("t = 2 min 03 s (123 s):") + " the own ship");
  CHECK(report::bind_units("Wilson 95 % interval, 12 kn, 0.95 R, 3 NM.") ==
        "Wilson " + nbsp("95 %") + " interval, " + nbsp("12 kn,") + " " + nbsp("0.95 R,") + " " +
            nbsp("3 NM."));
  CHECK(report::bind_units("3 seeds in 2 cells, Rule 14 applies") ==
        "3 seeds in 2 cells, Rule 14 applies");
  CHECK(report::bind_units("ψ = ψd") == nbsp("ψ = ψd"));
  CHECK(report::bind_units("") == "");
  CHECK(report::html_text("<b> & 'x' \"500 m\"") ==
        "&lt;b&gt; &amp; &apos;x&apos; &quot;500" + kNbsp + "m&quot;");
}

TEST_CASE(
    "no page of a shipped scenario can break a line inside a value or writes a time "
    "another way",
    "[report][text][shipped]") {
  for (const auto& file : shipped_scenario_files()) {
    const SimResult r = simulate(io::load_scenario_file(file.string()));
    check_page_text(r, file.filename().string());
  }
}

TEST_CASE(
    "no page of a generated encounter can break a line inside a value or writes a time "
    "another way",
    "[report][text][generated]") {
  for (const GeneratedScenario& g : generated_encounters()) {
    const SimResult r = simulate(g.scenario);
    check_page_text(r, g.scenario.name);
  }
}

TEST_CASE("the oracles of these tests find what they look for", "[report][text]") {
  CHECK(wrappable_values("<td>TS2 2205 / 500 m</td>").size() == 2);
  CHECK(wrappable_values("<p>at 118 s, 95 %</p>").size() == 2);
  CHECK(wrappable_values("<p>3 seeds, 14 targets</p>").empty());
  CHECK(stray_times("at 122.8" + kNbsp + "s").size() == 1);
  CHECK(stray_times("at 123" + kNbsp + "s").size() == 1);
  CHECK(stray_times(nbsp("at 2 min 03 s (123 s)")).empty());
  CHECK(stray_times(nbsp("at 2.5 s and 45 s")).empty());
}
