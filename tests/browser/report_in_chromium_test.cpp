// Opens a real report in Debian's headless Chromium from a file URL: no console message (errors
// and Content-Security-Policy refusals both land there), no request the page starts, every
// figure decoded; saves a screenshot as a CI artifact in <build>/artifacts/.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "support/paths.hpp"
#include "support/png_decode.hpp"
#include "vochart/anim/schedule.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/report/html_text.hpp"
#include "vochart/report/time_text.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart::test;
namespace fs = std::filesystem;

namespace {

const char* kChromiumFlags =
    " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-sync"
    " --disable-background-networking --disable-component-update --disable-extensions"
    " --hide-scrollbars --enable-logging=stderr --v=0";

struct PageVisit {
  std::string dom;
  std::string log;
  std::vector<std::string> page_requests;  ///< URLs whose initiator is the page
};

PageVisit visit(const fs::path& page, const fs::path& work, const std::string& query = "") {
  const std::string url = "file://" + fs::absolute(page).string() + query;
  const fs::path net = work / "net.json", dom = work / "dom.html", log = work / "chromium.log";
  const std::string cmd = "timeout 120 chromium" + std::string(kChromiumFlags) +
                          " --user-data-dir='" + (work / "profile").string() + "' --log-net-log='" +
                          net.string() + "' --virtual-time-budget=5000 --dump-dom '" + url +
                          "' >'" + dom.string() + "' 2>'" + log.string() + "'";
  REQUIRE(std::system(cmd.c_str()) == 0);
  PageVisit v{slurp(dom), slurp(log), {}};
  // Chromium's own background requests have no origin; the page's carry its opaque file origin.
  const auto netlog = nlohmann::json::parse(slurp(net), nullptr, false);
  REQUIRE_FALSE(netlog.is_discarded());
  for (const auto& event : netlog["events"]) {
    if (!event.contains("params")) continue;
    const auto& p = event["params"];
    if (p.contains("url") && p.contains("initiator") && p["initiator"] != "not an origin") {
      v.page_requests.push_back(p["url"].get<std::string>());
    }
  }
  return v;
}

// Saves a screenshot of `url` (a file:// address, a fragment allowed) in a window of `window`
// ("WxH" px) to `shot`, with the browser profile in `profile`.
void screenshot(const std::string& url, const std::string& window, const fs::path& profile,
                const fs::path& shot) {
  const std::string cmd = "timeout 120 chromium" + std::string(kChromiumFlags) +
                          " --user-data-dir='" + profile.string() + "' --window-size=" + window +
                          " --screenshot='" + shot.string() + "' '" + url + "' >/dev/null 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
}

// The mean of a pixel's three channels.
int grey(const DecodedPng& image, int x, int y) {
  const auto at = (static_cast<std::size_t>(y) * image.width_px + x) * image.channels;
  return (image.pixels[at] + image.pixels[at + 1] + image.pixels[at + 2]) / 3;
}

}  // namespace

TEST_CASE("a report opens offline in headless Chromium without errors or requests",
          "[browser][report]") {
  REQUIRE(std::system("command -v chromium >/dev/null") == 0);  // scripts/setup.sh installs it
  const fs::path dir = fresh_dir("browser");
  REQUIRE(run_vochart("report " + scenario_path("tian2015-scenario2.yaml") + " -o out", dir)
              .exit_code == 0);
  // Copied alone, the page must still work.
  fs::create_directories(dir / "alone");
  fs::copy_file(dir / "out/tian2015-scenario2/index.html", dir / "alone/report.html");

  const PageVisit v = visit(dir / "alone/report.html", dir);
  INFO(v.log);
  CHECK(v.log.find(":CONSOLE") == std::string::npos);
  CHECK(v.page_requests.empty());
  const auto [decoded, total] = images_decoded(v.dom);
  CHECK(decoded == total);
  CHECK(total >= 10);  // four key frames, the composite, five plots (and the 3D view)

  const fs::path artifacts = fs::path(vochart::test::build_dir()) / "artifacts";
  fs::create_directories(artifacts);
  const fs::path shot = artifacts / "report-tian2015-scenario2.png";
  fs::remove(shot);
  screenshot("file://" + (dir / "alone/report.html").string(), "1280,3000", dir / "profile2", shot);
  CHECK(fs::file_size(shot) > 50000);
  fs::remove_all(dir);
}

TEST_CASE("a key frame opens full size over the page and closes back to it, without a script",
          "[browser][report][zoom]") {
  const fs::path dir = fresh_dir("browser-zoom");
  REQUIRE(
      run_vochart("report " + scenario_path("tian2015-scenario1.yaml") + " -o out --no-replay", dir)
          .exit_code == 0);
  const fs::path page = dir / "out/tian2015-scenario1/index.html";
  // Screenshots of the page as opened, with the overlay's anchor as fragment (what a click on
  // key frame (c) does), and with the close link's fragment (what a click on the overlay does).
  const auto shot_with = [&](const std::string& fragment) {
    const fs::path shot = dir / ("shot" + std::to_string(fragment.size()) + ".png");
    screenshot("file://" + page.string() + fragment, "1000,800", dir / "profile", shot);
    return decode_png(slurp(shot));
  };
  const DecodedPng plain = shot_with(""), open = shot_with("#zoom-frame-c"),
                   closed = shot_with("#frame-c");
  REQUIRE(open.width_px == 1000);
  // The page's white margin becomes the overlay's dark backdrop in every corner …
  for (const auto& [x, y] : {std::pair{4, 4}, {995, 4}, {4, 795}, {995, 795}}) {
    CHECK(grey(plain, x, y) > 240);
    CHECK(grey(open, x, y) < 40);
    CHECK(grey(closed, x, y) > 240);
  }
  // … and the frame fills the window's middle: its chart, not the backdrop.
  int lit = 0;
  for (int x = 200; x < 800; x += 20) lit += grey(open, x, 400) > 120 ? 1 : 0;
  CHECK(lit > 25);
  fs::remove_all(dir);
}

TEST_CASE("the batch index opens in headless Chromium without errors or requests",
          "[browser][batch]") {
  const fs::path dir = fresh_dir("browser-index");
  fs::create_directories(dir / "in");
  fs::copy_file(scenario_path("tian2015-scenario1.yaml"), dir / "in/a.yaml");
  REQUIRE(run_vochart("batch in -o out", dir).exit_code == 0);
  const PageVisit v = visit(dir / "out/index.html", dir);
  INFO(v.log);
  CHECK(v.log.find(":CONSOLE") == std::string::npos);
  CHECK(v.page_requests.empty());
  CHECK(v.dom.find("data-images=\"1/1\"") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("the report's replay player steps to a frame and shows its time", "[browser][replay]") {
  const fs::path dir = fresh_dir("browser-replay");
  REQUIRE(
      run_vochart(
          "report " + scenario_path("tian2015-scenario2.yaml") + " -o out --player-every 10", dir)
          .exit_code == 0);
  // The expected frames, from the library rather than from the page.
  const vochart::SimResult run =
      vochart::simulate(vochart::io::load_scenario_file(scenario_path("tian2015-scenario2.yaml")));
  const auto frames = vochart::anim::frame_schedule(run, 10.0);
  const auto markers = vochart::anim::replay_markers(run, frames);
  const vochart::anim::ReplayMarker& b = markers.at(1);
  const std::size_t at_b = b.frame;
  // The page's time format (docs/reports.md), no-break spaces as Chromium serialises them.
  const auto shown = [](const std::string& label) {
    std::string text = vochart::report::bind_units(label);
    for (auto at = text.find("\xC2\xA0"); at != std::string::npos; at = text.find("\xC2\xA0"))
      text.replace(at, 2, "&nbsp;");
    return text;
  };
  // The frame nearest (b) shows its own time and names the key frame it stands for.
  const std::string expected_b = shown("t = " + vochart::time_text(frames[at_b].t_s)) +
                                 "</span>\n<span id=\"player-key\" class=\"muted\">" +
                                 shown("key frame (b) at " + vochart::time_text(b.t_s));
  const std::size_t plain = at_b + 1;
  const std::string expected_plain = shown("t = " + vochart::time_text(frames[plain].t_s)) +
                                     "</span>\n<span id=\"player-key\" class=\"muted\">";

  for (const auto& [index, text] :
       {std::pair{at_b, expected_b}, std::pair{plain, expected_plain}}) {
    const PageVisit v =
        visit(dir / "out/tian2015-scenario2/index.html", dir, "?frame=" + std::to_string(index));
    INFO(v.log);
    CHECK(v.log.find(":CONSOLE") == std::string::npos);
    CHECK(v.page_requests.empty());
    CHECK(v.dom.find("data-frame=\"" + std::to_string(index) + "\"") != std::string::npos);
    CHECK(v.dom.find("data-frames=\"" + std::to_string(frames.size()) + "\"") != std::string::npos);
    CHECK(v.dom.find("<span id=\"player-time\">" + text + "</span>") != std::string::npos);
    const auto [decoded, total] = images_decoded(v.dom);
    CHECK(decoded > 0);
    CHECK(decoded == total);
  }
  fs::remove_all(dir);
}

TEST_CASE("the stand-alone replay page works offline with its frames beside it",
          "[browser][replay]") {
  const fs::path dir = fresh_dir("browser-replay-beside");
  REQUIRE(run_vochart("animate " + scenario_path("tian2015-scenario1.yaml") +
                          " --format html --frames-beside --every 60 --player-size 320x240 -o out",
                      dir)
              .exit_code == 0);
  const fs::path page = dir / "out/tian2015-scenario1/replay.html";
  REQUIRE(fs::exists(page));
  REQUIRE(fs::exists(dir / "out/tian2015-scenario1/frames/0003.png"));
  const PageVisit v = visit(page, dir, "?frame=3");
  INFO(v.log);
  CHECK(v.log.find(":CONSOLE") == std::string::npos);
  CHECK(v.dom.find("data-frame=\"3\"") != std::string::npos);
  CHECK(v.dom.find("src=\"frames/0003.png\"") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("a sweep's wide table of cells scrolls in its own box, not the page",
          "[browser][sweep]") {
  const fs::path dir = fresh_dir("browser-sweep");
  {
    std::ofstream spec(dir / "wide.sweep.yaml");
    spec << "title: wide\nscenarios: ['" << scenario_path("tian2015-scenario1.yaml")
         << "']\nseeds: {from: 1, count: 1}\nvary:\n  safety_radius_m: [400, 500]\n"
            "  avoidance.margin_deg: [0.5, 1.0]\n  avoidance.action_range_m: [2000, 3000]\n"
            "  avoidance.policy: [nearest-current, colreg]\n";
  }
  REQUIRE(run_vochart("sweep wide.sweep.yaml -o out", dir).exit_code == 0);
  const fs::path shot = dir / "sweep.png";
  screenshot("file://" + (dir / "out/index.html").string(), "1280,800", dir / "profile", shot);
  const DecodedPng image = decode_png(slurp(shot));
  REQUIRE(image.width_px == 1280);
  // Right of the page's column (1180 px and its padding, centred) nothing is drawn: a table
  // wider than the column would show there.
  std::size_t drawn = 0;
  for (int y = 0; y < image.height_px; ++y) {
    for (int x = 1240; x < image.width_px; ++x) drawn += grey(image, x, y) < 255 ? 1 : 0;
  }
  CHECK(drawn == 0);
  fs::remove_all(dir);
}
