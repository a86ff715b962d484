// `vochart animate` as a user runs it: files, frame counts, option errors.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "support/paths.hpp"

using namespace vochart::test;
namespace fs = std::filesystem;

namespace {

std::string command_output(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) out.append(buffer, n);
  pclose(p);
  return out;
}

// The acTL frame count of an APNG (the chunk follows the 8-byte signature and the 25-byte IHDR).
std::size_t apng_frames(const std::string& png) {
  REQUIRE(png.size() > 45);
  REQUIRE(png.substr(37, 4) == "acTL");
  const auto* p = reinterpret_cast<const unsigned char*>(png.data() + 41);
  return (std::size_t{p[0]} << 24) | (std::size_t{p[1]} << 16) | (std::size_t{p[2]} << 8) | p[3];
}

}  // namespace

TEST_CASE("animate writes a video, an animated PNG and a player with one frame per interval",
          "[cli][animate]") {
  const fs::path dir = fresh_dir("animate");
  const bool have_ffmpeg =
      std::system("command -v ffmpeg >/dev/null && command -v ffprobe >/dev/null") == 0;
  const std::string formats = have_ffmpeg ? "mp4,apng,html" : "apng,html";
  const Run r =
      run_vochart("animate " + scenario_path("tian2015-scenario1.yaml") +
                      " --every 30 --fps 5 --size 320x240 --format " + formats + " -o out",
                  dir);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const long counted = number_before(r.out, " frames (30 s apart, 5 fps, 150x, view fit)");
  REQUIRE(counted > 0);
  const auto frames = static_cast<std::size_t>(counted);
  // Scenario 1 runs 900 s: frames at 0, 30, ..., 900 s and no others (key frames are marks).
  CHECK(frames == 31);

  const fs::path out = dir / "out/tian2015-scenario1";
  CHECK(apng_frames(slurp(out / "replay.png")) == frames);
  const std::string html = slurp(out / "replay.html");
  CHECK(html.find("data-frames=\"" + std::to_string(frames) + "\"") != std::string::npos);
  CHECK(html.find("img-src data: ;") !=
        std::string::npos);  // frames embedded: nothing else allowed
  if (!have_ffmpeg) {
    WARN("ffmpeg is not installed (scripts/setup.sh installs it): MP4 checks skipped");
  } else {
    const std::string probe = command_output(
        "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
        "stream=codec_name,width,height,nb_read_frames"
        ":format=duration -of json '" +
        (out / "replay.mp4").string() + "'");
    INFO(probe);
    const auto j = nlohmann::json::parse(probe);
    CHECK(j["streams"][0]["codec_name"] == "h264");
    CHECK(j["streams"][0]["width"] == 320);
    CHECK(j["streams"][0]["height"] == 240);
    CHECK(j["streams"][0]["nb_read_frames"] == std::to_string(frames));
    CHECK(std::stod(j["format"]["duration"].get<std::string>()) ==
          Approx(static_cast<double>(frames) / 5.0).margin(0.05));
  }
  for (const auto& e : fs::directory_iterator(out)) {
    CHECK(e.path().filename().string().find("partial") == std::string::npos);
  }
  fs::remove_all(dir);
}

TEST_CASE("animate refuses bad options with one error line and exit code 2", "[cli][animate]") {
  const fs::path dir = fresh_dir("animate-errors");
  const std::string scenario = scenario_path("tian2015-scenario1.yaml");
  for (const char* bad :
       {"--size 12x10", "--size wide", "--fps 0", "--format gif", "--format webp", "--format mov",
        "--every 0", "--every 5 --speed 50", "--palette sepia", "--player-size 1x1", "--view zoom",
        "--every 0.15", "--speed 1 --fps 3"}) {
    INFO(bad);
    const Run r = run_vochart("animate " + scenario + " " + std::string(bad) + " -o out", dir);
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind("vochart: error: ", 0) == 0);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(dir / "out"));
  }
  const Run webp = run_vochart("animate " + scenario + " --format webp", dir);
  CHECK(webp.err.find("apng") != std::string::npos);
  // A spacing from --speed is blamed on --speed, which the user typed.
  for (const char* speed : {"-1", "0", "0.5"}) {
    const Run r = run_vochart("animate " + scenario + " --speed " + speed + " -o out", dir);
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind(std::string("vochart: error: --speed ") + speed + ": at --fps 10", 0) == 0);
    CHECK(r.err.find("--every") == std::string::npos);
  }
  fs::remove_all(dir);
}

TEST_CASE("the replay player's frames are evenly spaced and its marks seek to the key frames",
          "[cli][animate]") {
  const fs::path dir = fresh_dir("animate-marks");
  for (const char* scenario : {"tian2015-scenario2.yaml", "imazu/imazu-22.yaml"}) {
    INFO(scenario);
    fs::remove_all(dir / "out");
    REQUIRE(run_vochart("simulate " + scenario_path(scenario) + " -o out", dir).exit_code == 0);
    const Run r = run_vochart("animate " + scenario_path(scenario) +
                                  " --format html --every 20 --player-size 160x120 -o out",
                              dir);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    fs::path folder;
    for (const auto& e : fs::directory_iterator(dir / "out")) folder = e.path();
    const auto summary = nlohmann::json::parse(slurp(folder / "summary.json"));
    const std::string html = slurp(folder / "replay.html");
    const std::string open = "id=\"player-data\">";
    const auto at = html.find(open);
    REQUIRE(at != std::string::npos);
    const auto data = nlohmann::json::parse(
        html.substr(at + open.size(), html.find("</script>", at) - at - open.size()));
    const auto& frames = data["frames"];
    REQUIRE(frames.size() > 10);
    for (std::size_t k = 0; k < frames.size(); ++k)
      CHECK(frames[k]["t"].get<double>() == Approx(20.0 * static_cast<double>(k)).margin(1e-6));
    const auto& keys = summary["keyframes"];
    REQUIRE(keys.size() >= 2);
    REQUIRE(data["markers"].size() == keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const auto& m = data["markers"][i];
      const std::string label = keys[i]["label"];
      INFO("key frame " << label);
      CHECK(m["key"] == label);
      const auto frame = m["frame"].get<std::size_t>();
      REQUIRE(frame < frames.size());
      const double key_time_s = keys[i]["t_s"].get<double>();
      for (const auto& f : frames) {
        CHECK(std::abs(frames[frame]["t"].get<double>() - key_time_s) <=
              std::abs(f["t"].get<double>() - key_time_s) + 1e-6);
      }
      // The page's button for it seeks to that frame.
      CHECK(html.find("class=\"player-key\" data-frame=\"" + std::to_string(frame) +
                      "\" data-key=\"" + label + "\"") != std::string::npos);
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("animate to mp4 without ffmpeg says how to install it", "[cli][animate]") {
  const fs::path dir = fresh_dir("animate-noffmpeg");
  const std::string cmd =
      "cd '" + dir.string() + "' && PATH=/nonexistent '" + vochart::test::binary() + "' animate '" +
      scenario_path("tian2015-scenario1.yaml") + "' --format mp4 -o out 2>err.txt";
  const int status = std::system(cmd.c_str());
  CHECK(WEXITSTATUS(status) == 2);
  const std::string err = slurp(dir / "err.txt");
  CHECK(err ==
        "vochart: error: mp4 needs ffmpeg (apt-get install ffmpeg); use --format apng or html\n");
  fs::remove_all(dir);
}
