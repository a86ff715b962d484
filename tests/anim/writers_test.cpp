#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <thread>

#include "support/png_decode.hpp"
#include "support/runs.hpp"
#include "support/temp_path.hpp"
#include "vochart/anim/apng_writer.hpp"
#include "vochart/anim/ffmpeg_writer.hpp"
#include "vochart/anim/schedule.hpp"
#include "vochart/chart/palette.hpp"
#include "vochart/core/check.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/image/png_encoder.hpp"

using namespace vochart;
using namespace vochart::test;
namespace fs = std::filesystem;

namespace {

std::vector<image::Raster> some_frames(std::size_t n, anim::FrameSize size) {
  const SimResult& r = paper_run(2);
  const auto frames = anim::frame_schedule(r, 60.0);
  const anim::ReplayView view = anim::plan_replay_view(r, anim::ReplayViewMode::Auto);
  std::vector<image::Raster> out;
  for (std::size_t i = 0; i < n; ++i) {
    out.push_back(anim::render_frame(anim::build_replay_frame(r, frames[i], view),
                                     chart::palette("day"), size));
  }
  return out;
}

std::string run_output(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, p)) > 0;) out.append(buffer, n);
  pclose(p);
  return out;
}

}  // namespace

TEST_CASE("a replay's animated PNG shows each frame for 1/fps s and decodes to its rasters",
          "[anim][apng]") {
  // The chunk layout and sequence numbers are the image library's (tests/image/apng_test.cpp).
  const anim::FrameSize size{160, 120};
  const auto rasters = some_frames(4, size);
  anim::ApngWriter writer(size, 8, 0);
  for (const auto& r : rasters) writer.add_frame(image::png_image_data(r));
  const auto chunks = test::png_chunks(writer.bytes());
  REQUIRE(chunks.size() == 1 + 1 + 2 * rasters.size() + 1);
  REQUIRE(chunks[1].type == "acTL");
  CHECK(test::be32(chunks[1].data, 0) == rasters.size());
  CHECK(test::be32(chunks[1].data, 4) == 0);  // loops forever
  for (std::size_t frame = 0; frame < rasters.size(); ++frame) {
    INFO("frame " << frame);
    const test::PngChunk& fctl = chunks[2 + 2 * frame];
    const test::PngChunk& data = chunks[3 + 2 * frame];
    REQUIRE(fctl.type == "fcTL");
    CHECK(test::be32(fctl.data, 4) == 160);
    CHECK(test::be32(fctl.data, 8) == 120);
    CHECK(test::be32(fctl.data, 20) == (1u << 16 | 8u));  // delay 1/8 s
    const std::string zlib = frame == 0 ? data.data : data.data.substr(4);
    CHECK(test::unfilter(test::inflate(zlib, (160 * 3 + 1) * std::size_t{120}), 160 * 3, 120, 3) ==
          rasters[frame].rgb);
  }
}

TEST_CASE("a replay's animated PNG needs a frame and a frame rate from 1 to 100", "[anim][apng]") {
  anim::ApngWriter writer({64, 64}, 10);
  CHECK_THROWS_AS(writer.bytes(), PreconditionError);
  CHECK_THROWS_AS(anim::ApngWriter({64, 64}, 0), PreconditionError);
  CHECK_THROWS_AS(anim::ApngWriter({64, 64}, 101), PreconditionError);
}

TEST_CASE("an MP4 of a replay is H.264 with the frames, size and duration asked for",
          "[anim][mp4]") {
  if (!anim::ffmpeg_available()) {
    WARN("ffmpeg is not installed (scripts/setup.sh installs it): MP4 checks skipped");
    return;
  }
  const fs::path dir = vochart::test::temp_path("test-anim-mp4");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const anim::FrameSize size{320, 240};
  const auto rasters = some_frames(12, size);
  {
    anim::FfmpegWriter video(dir / "replay.mp4", size, 6);
    for (int loop = 0; loop < 2; ++loop) {
      for (const auto& r : rasters) video.write(r);
    }
    CHECK_FALSE(fs::exists(dir / "replay.mp4"));  // written beside, renamed at the end
    video.finish();
  }
  REQUIRE(fs::exists(dir / "replay.mp4"));
  const std::string probe = run_output(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,nb_read_frames,pix_fmt:format=duration -of json '" +
      (dir / "replay.mp4").string() + "'");
  INFO(probe);
  const auto j = nlohmann::json::parse(probe);
  const auto& stream = j["streams"][0];
  CHECK(stream["codec_name"] == "h264");
  CHECK(stream["width"] == 320);
  CHECK(stream["height"] == 240);
  CHECK(stream["pix_fmt"] == "yuv420p");
  CHECK(stream["nb_read_frames"] == "24");
  CHECK(std::stod(j["format"]["duration"].get<std::string>()) == Approx(4.0).margin(0.05));
  CHECK(fs::directory_iterator(dir) != fs::directory_iterator());
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  CHECK(files == 1);  // no partial file or log left behind
  fs::remove_all(dir);
}

TEST_CASE("an abandoned MP4 leaves no file behind", "[anim][mp4]") {
  if (!anim::ffmpeg_available()) {
    WARN("ffmpeg is not installed: skipped");
    return;
  }
  const fs::path dir = vochart::test::temp_path("test-anim-abandoned");
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    anim::FfmpegWriter video(dir / "replay.mp4", {320, 240}, 10);
    video.write(some_frames(1, {320, 240}).front());
  }
  CHECK(fs::directory_iterator(dir) == fs::directory_iterator());
  fs::remove_all(dir);
}

TEST_CASE("MP4 writers use unpredictable temporary names and follow no planted link",
          "[anim][mp4][safe-write]") {
  if (!anim::ffmpeg_available()) {
    WARN("ffmpeg is not installed: skipped");
    return;
  }
  const fs::path dir = vochart::test::temp_path("test-anim-links");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "outside.txt") << "precious";
  // 0.1 used these fixed names beside the video.
  for (const char* fixed : {"replay.mp4.partial", "replay.mp4.ffmpeg.log"})
    fs::create_symlink(dir / "outside.txt", dir / fixed);
  {
    // Two videos at once in one folder: their temporary files must not meet.
    anim::FfmpegWriter a(dir / "replay.mp4", {320, 240}, 10);
    anim::FfmpegWriter b(dir / "other.mp4", {320, 240}, 10);
    for (const auto& r : some_frames(3, {320, 240})) {
      a.write(r);
      b.write(r);
    }
    a.finish();
    b.finish();
  }
  CHECK(run_output("cat '" + (dir / "outside.txt").string() + "'") == "precious");
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  CHECK(names == std::set<std::string>{"outside.txt", "replay.mp4.partial", "replay.mp4.ffmpeg.log",
                                       "replay.mp4", "other.mp4"});
  // A link at the destination itself is refused, not replaced.
  fs::remove(dir / "other.mp4");
  fs::create_symlink(dir / "outside.txt", dir / "other.mp4");
  {
    anim::FfmpegWriter c(dir / "other.mp4", {320, 240}, 10);
    c.write(some_frames(1, {320, 240}).front());
    CHECK_THROWS_WITH(c.finish(), Catch::Matchers::Contains("symbolic link"));
  }
  CHECK(fs::is_symlink(dir / "other.mp4"));
  CHECK(run_output("cat '" + (dir / "outside.txt").string() + "'") == "precious");
  fs::remove_all(dir);
}

TEST_CASE("MP4 without ffmpeg on PATH is an input error that names the fallbacks", "[anim][mp4]") {
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", "/nonexistent", 1);
  CHECK_FALSE(anim::ffmpeg_available());
  try {
    anim::FfmpegWriter video(vochart::test::temp_path("never.mp4"), {320, 240}, 10);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("apt-get install ffmpeg") != std::string::npos);
    CHECK(std::string(e.what()).find("apng") != std::string::npos);
  }
  setenv("PATH", saved.c_str(), 1);
}

TEST_CASE("the same replay frames make byte-identical animated PNG and MP4 files",
          "[anim][apng][mp4]") {
  const anim::FrameSize size{160, 120};
  auto apng = [&] {
    anim::ApngWriter writer(size, 10);
    for (const auto& r : some_frames(3, size)) writer.add_frame(image::png_image_data(r));
    return writer.bytes();
  };
  CHECK(apng() == apng());
  if (!anim::ffmpeg_available()) {
    WARN("ffmpeg is not installed: MP4 check skipped");
    return;
  }
  const fs::path dir = vochart::test::temp_path("test-anim-same-mp4");
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* name : {"a.mp4", "b.mp4"}) {
    anim::FfmpegWriter video(dir / name, size, 10);
    for (const auto& r : some_frames(3, size)) video.write(r);
    video.finish();
  }
  CHECK(run_output("cat '" + (dir / "a.mp4").string() + "'") ==
        run_output("cat '" + (dir / "b.mp4").string() + "'"));
  CHECK(fs::file_size(dir / "a.mp4") > 0);
  fs::remove_all(dir);
}
