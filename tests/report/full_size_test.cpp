// Every figure of a page opens full size: embedded images through their :target overlay (a link
// to their own anchor and a close link back to the figure), thumbnails through a link to the
// figure's file.
#include <catch2/catch.hpp>
#include <set>
#include <string>
#include <vector>

#include "report/report_fixture.hpp"
#include "vochart/io/sweep_summary.hpp"
#include "vochart/report/batch_outputs.hpp"
#include "vochart/report/sweep_page.hpp"

using namespace vochart;
using namespace vochart::test;

namespace {

std::string attribute(const std::string& tag, const std::string& name) {
  const auto at = tag.find(" " + name + "=\"");
  if (at == std::string::npos) return {};
  const auto start = at + name.size() + 3;
  return tag.substr(start, tag.find('"', start) - start);
}

// For each <img>: the tags just before and after it, as the markup has them.
struct ImageContext {
  std::string opening;  ///< the tag before the image
  std::string closing;  ///< the tag after the image's closing </a>
};
std::vector<ImageContext> images(const std::string& html) {
  std::vector<ImageContext> out;
  for (auto at = html.find("<img "); at != std::string::npos; at = html.find("<img ", at + 1)) {
    const auto open = html.rfind('<', at - 1);
    const auto after_a = html.find("</a>", at);
    const auto next = after_a == std::string::npos ? after_a : html.find('<', after_a + 4);
    out.push_back(
        {html.substr(open, html.find('>', open) - open + 1),
         next == std::string::npos ? "" : html.substr(next, html.find('>', next) - next + 1)});
  }
  return out;
}

// Each image is the link to its own overlay anchor, followed by the close link to a figure that
// exists; anchors are unique.
void check_zoomable(const std::string& html, std::size_t expected_images) {
  const auto all = images(html);
  CHECK(all.size() == expected_images);
  std::set<std::string> anchors;
  for (const ImageContext& image : all) {
    INFO(image.opening << " … " << image.closing);
    const std::string id = attribute(image.opening, "id");
    REQUIRE(id.rfind("zoom-", 0) == 0);
    CHECK(attribute(image.opening, "class") == "zoom");
    CHECK(attribute(image.opening, "href") == "#" + id);
    const std::string figure = id.substr(5);
    CHECK(attribute(image.closing, "class") == "zoom-close");
    CHECK(attribute(image.closing, "href") == "#" + figure);
    CHECK(count_of(html, "<figure id=\"" + figure + "\"") == 1);
    CHECK(anchors.insert(id).second);
  }
}

}  // namespace

TEST_CASE("every figure of a scenario page opens full size without a script", "[report][zoom]") {
  const SimResult r = simulate(paper(2));
  report::ScenarioPage page = page_for(r);
  page.plots.push_back({report::data_uri("image/svg+xml", "<svg/>"), "range"});
  page.spacetime = report::Figure{report::data_uri("image/png", "png"), "space-time"};
  const std::string html = report::render_scenario_page(page, report::load_templates(std::nullopt));
  check_zoomable(html, r.keyframes.size() + 1 + 2 + 1);
  CHECK(count_of(html, "id=\"zoom-frame-a\"") == 1);
  // The overlay is the style sheet's: a fixed box while its anchor is the :target.
  CHECK(count_of(html, "a.zoom:target {") == 1);
}

TEST_CASE("every figure of a sweep page opens full size without a script", "[report][zoom]") {
  io::SweepSpec spec;
  spec.title = "a study";
  io::SweepSummary summary;
  summary.spec = &spec;
  report::SweepPage page;
  page.summary = &summary;
  for (const char* caption : {"ECDF", "rates", "heat map"})
    page.figures.push_back({report::data_uri("image/svg+xml", "<svg/>"), caption});
  page.worst_keyframes = {{report::data_uri("image/svg+xml", "<svg/>"), "run 3"},
                          {"", "not rendered"},
                          {report::data_uri("image/svg+xml", "<svg/>"), "run 9"}};
  const std::string html = report::render_sweep_page(page, report::load_templates(std::nullopt));
  check_zoomable(html, 3 + 2);
  CHECK(count_of(html, "id=\"worst-3\"") == 1);  // numbered by the run's place in the list
}

TEST_CASE("an index thumbnail opens its key frame's PNG beside the scenario page",
          "[report][zoom][batch]") {
  const SimResult a = simulate(paper(1)), b = simulate(colliding());
  const std::string html =
      report::render_index_page({{&a, "a.yaml", "paper-1", "data:image/png;base64,AAAA", 0.0},
                                 {&b, "b.yaml", "collide", "", 0.0}},
                                report::load_templates(std::nullopt), "t", "v");
  const auto all = images(html);
  REQUIRE(all.size() == 1);  // no thumbnail, no image
  const std::string label(1, a.keyframes.back().label);
  CHECK(attribute(all[0].opening, "href") == "paper-1/frame-" + label + ".png");
  CHECK_THAT(html, Catch::Matchers::Contains("alt=\"key frame (" + label + ") of tian2015"));
  CHECK(count_of(html, "href=\"paper-1/index.html\"") == 1);  // the name still opens the page
}
