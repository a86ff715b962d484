// The text setup shared by every Cairo drawing. Each thread draws with font faces of its own, so
// no two threads share one of Cairo 1.16's scaled fonts (Cairo keys them by face), whose caches
// race: `vochart render` aborted in cairo_scaled_font_destroy in most runs under qemu-x86_64,
// whose threads run slower, and in none with faces per thread (docs/architecture.md). The race
// itself does not show natively; what is checked here is the faces, and that charts drawn on
// several threads at once come out as they do on one.
#include "vochart/render/cairo_text.hpp"

#include <cairo.h>

#include <catch2/catch.hpp>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "support/runs.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/render/cairo_render.hpp"

using namespace vochart;

namespace {

struct Faces {
  cairo_font_face_t* regular = nullptr;
  cairo_font_face_t* bold = nullptr;
};

Faces faces_of_this_thread() {
  const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, 8, 8), &cairo_surface_destroy);
  const std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()),
                                                              &cairo_destroy);
  Faces f;
  render::select_font(cr.get(), false, 12.0);
  f.regular = cairo_get_font_face(cr.get());
  render::select_font(cr.get(), true, 12.0);
  f.bold = cairo_get_font_face(cr.get());
  return f;
}

// Scenario 1's key frames, laid out (which measures their text with Cairo) and drawn in every
// format, twice over, each time in contexts and surfaces of their own as the pipeline's jobs
// make them.
std::vector<std::string> drawn_frames(const SimResult& run) {
  std::vector<std::string> out;
  for (int round = 0; round < 2; ++round) {
    for (const KeyFrame& f : run.keyframes) {
      const chart::DisplayList list = chart::build_keyframe(run, f);
      out.push_back(render::render_svg(list, chart::palette("day")));
      out.push_back(render::render_png(list, chart::palette("day"), 40.0));
      out.push_back(std::to_string(render::render_pdf(list, chart::palette("day")).size()));
    }
  }
  return out;
}

}  // namespace

TEST_CASE("each thread draws text with font faces of its own, made once", "[render][text]") {
  const Faces here = faces_of_this_thread();
  CHECK(here.regular != here.bold);
  const Faces again = faces_of_this_thread();
  CHECK(again.regular == here.regular);
  CHECK(again.bold == here.bold);
  Faces there;
  std::thread([&] { there = faces_of_this_thread(); }).join();
  CHECK(there.regular != here.regular);
  CHECK(there.bold != here.bold);
}

TEST_CASE("key frames drawn on four threads at once are the key frames drawn on one",
          "[render][text]") {
  const SimResult& run = test::paper_run(1);
  REQUIRE(run.keyframes.size() == 4);
  const std::vector<std::string> alone = drawn_frames(run);
  // No Catch assertion on the threads: Catch's are not thread-safe.
  std::vector<std::vector<std::string>> together(4);
  std::vector<std::thread> threads;
  for (auto& drawn : together) threads.emplace_back([&] { drawn = drawn_frames(run); });
  for (std::thread& t : threads) t.join();
  for (const auto& drawn : together) {
    REQUIRE(drawn.size() == alone.size());
    for (std::size_t i = 0; i < alone.size(); ++i) CHECK(drawn[i] == alone[i]);
  }
}
