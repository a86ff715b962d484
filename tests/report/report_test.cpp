#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "report/report_fixture.hpp"
#include "support/temp_path.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/report/batch_outputs.hpp"
#include "vochart/report/html_text.hpp"
#include "vochart/report/narrative.hpp"
#include "vochart/report/scenario_page.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

using namespace vochart::test;

TEST_CASE("key-frame captions tell the paper's story of scenario 1", "[report][narrative][paper]") {
  const SimResult r = simulate(paper(1));
  REQUIRE(r.keyframes.size() == 4);
  CHECK_THAT(report::keyframe_caption(r, r.keyframes[0]),
             StartsWith("(a) t = 0 s: the ships start"));
  CHECK_THAT(report::keyframe_caption(r, r.keyframes[1]),
             StartsWith("(b) t = 1 min 58 s (118 s): the own ship starts to alter course to "
                        "starboard for TS1"));
  const auto metres = [&](std::size_t i) {
    return std::to_string(std::lround(r.outcomes[i].min_distance_m)) + " m";
  };
  CHECK_THAT(report::keyframe_caption(r, r.keyframes[2]),
             Contains("clear of TS1 (closest " + metres(0) + ")"));
  CHECK_THAT(report::keyframe_caption(r, r.keyframes[3]),
             Contains("clear of all targets; closest TS1 " + metres(0) + ", TS2 " + metres(1)));
}

TEST_CASE("the timeline has one sentence per event, in time order", "[report][narrative]") {
  const SimResult r = simulate(paper(2));
  const auto entries = report::timeline(r);
  REQUIRE(entries.size() == r.events.size());
  for (std::size_t i = 1; i < entries.size(); ++i) CHECK(entries[i - 1].t_s <= entries[i].t_s);
  bool cpa_st = false;
  for (const auto& e : entries)
    cpa_st |= e.kind == "cpa" && e.text.find("passes ST at its CPA") == 0;
  CHECK(cpa_st);
}

TEST_CASE("the verdict fails a run that enters a safety circle and names the target",
          "[report][narrative]") {
  const SimResult bad = simulate(colliding());
  CHECK_FALSE(bad.verdict.pass());
  CHECK_THAT(report::verdict_text(bad), StartsWith("fail: inside the safety circle of TS1"));
  const SimResult paper1 = simulate(paper(1));
  CHECK(paper1.verdict.pass());
  CHECK_THAT(
      report::verdict_text(paper1),
      Contains("closest TS2 " + std::to_string(std::lround(paper1.outcomes[1].min_distance_m)) +
               " m (R 500 m)"));
}

TEST_CASE("a scenario page holds every section of a results section", "[report][page]") {
  const SimResult r = simulate(paper(1));
  const std::string html =
      report::render_scenario_page(page_for(r), report::load_templates(std::nullopt));
  for (const char* id :
       {"id=\"initial\"", "id=\"parameters\"", "id=\"keyframes\"", "id=\"composite\"",
        "id=\"plots\"", "id=\"timeline\"", "id=\"outcomes\"", "id=\"files\"", "id=\"metadata\"",
        "id=\"verdict\"", "id=\"source\"", "id=\"frame-a\"", "id=\"frame-d\""}) {
    CHECK_THAT(html, Contains(id));
  }
  CHECK_THAT(html, Contains("4548.59") && Contains("225.03"));    // Table II values
  CHECK_THAT(html, Contains("the autopilot&apos;s set course"));  // the reference course row
  CHECK_THAT(html, Contains(report::html_text("(b) t = 1 min 58 s (118 s): the own ship starts "
                                              "to alter course to starboard for TS1")));
  CHECK_THAT(html, Contains("Content-Security-Policy") && Contains("default-src 'none'"));
  CHECK(count_of(html, "http://") + count_of(html, "https://") == 0);  // nothing to fetch
  CHECK(count_of(html, "<img ") == r.keyframes.size() + 2);
}

TEST_CASE("a scenario named like a script shows as text", "[report][page][safety]") {
  Scenario s = colliding();
  s.name = "<script>alert(1)</script>";
  s.title = s.name;
  s.description = "a \"quoted\" & <b>bold</b> description";
  s.targets[0].name = "<img src=x onerror=alert(2)>";
  const SimResult r = simulate(s);
  const std::string html =
      report::render_scenario_page(page_for(r), report::load_templates(std::nullopt));
  CHECK(count_of(html, "<script>alert") == 0);
  CHECK(count_of(html, "<script>") == 1);  // only the page's own self-check
  CHECK_THAT(html, Contains("&lt;script&gt;alert(1)&lt;/script&gt;"));
  CHECK(count_of(html, "<img src=x") == 0);
  CHECK_THAT(html, Contains("&lt;b&gt;bold&lt;/b&gt;"));
  const std::string index = report::render_index_page(
      {{&r, "x.yaml", "x", "", 0.0}}, report::load_templates(std::nullopt), "t", "v");
  CHECK(count_of(index, "<script>alert") == 0);
  CHECK(count_of(index, "<script>") == 1);
  CHECK(count_of(report::junit_xml({{&r, "x.yaml", "x", "", 0.0}}), "<script>") == 0);
  CHECK(count_of(report::batch_summary_json({{&r, "x.yaml", "x", "", 0.0}}, "v"),
                 "<script>alert(1)</script>") == 1);
}

TEST_CASE("junit.xml marks a scenario that violates R as a failure and parses", "[report][junit]") {
  const SimResult bad = simulate(colliding()), good = simulate(paper(1));
  const std::string xml =
      report::junit_xml({{&good, "a.yaml", "a", "", 0.1}, {&bad, "b & c.yaml", "b", "", 0.2}});
  CHECK_THAT(xml, Contains("tests=\"2\" failures=\"1\""));
  CHECK(count_of(xml, "<testcase ") == 2);
  CHECK(count_of(xml, "<failure ") == 1);
  CHECK_THAT(xml, Contains("name=\"collide\"") && Contains("b &amp; c.yaml"));
  const auto file = vochart::test::temp_path("junit-test.xml");
  std::ofstream(file) << xml;
  CHECK(std::system(("xmllint --noout " + file.string()).c_str()) == 0);
  std::filesystem::remove(file);
}

TEST_CASE("the batch summary counts failed scenarios", "[report][batch]") {
  const SimResult bad = simulate(colliding()), good = simulate(paper(1));
  const std::string json = report::batch_summary_json(
      {{&good, "a.yaml", "a", "", 0.0}, {&bad, "b.yaml", "b", "", 0.0}}, "v");
  CHECK_THAT(json, Contains("\"scenarios_total\": 2") && Contains("\"scenarios_failed\": 1"));
}

TEST_CASE("data URIs are standard base64", "[report]") {
  CHECK(report::data_uri("text/plain", "") == "data:text/plain;base64,");
  CHECK(report::data_uri("text/plain", "f") == "data:text/plain;base64,Zg==");
  CHECK(report::data_uri("text/plain", "fo") == "data:text/plain;base64,Zm8=");
  CHECK(report::data_uri("text/plain", "foobar") == "data:text/plain;base64,Zm9vYmFy");
  CHECK(report::data_uri("a/b", std::string("\xff\x00\x10", 3)) == "data:a/b;base64,/wAQ");
}

TEST_CASE("templates from --templates replace the embedded ones, and a missing file is named",
          "[report][templates]") {
  const auto dir = vochart::test::temp_path("templates-test");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "scenario.html.mustache") << "<p>{{title}}</p>";
  std::ofstream(dir / "index.html.mustache") << "{{title}}";
  std::ofstream(dir / "style.css") << "p{}";
  const SimResult r = simulate(paper(1));
  CHECK(report::render_scenario_page(page_for(r), report::load_templates(dir)) ==
        "<p>Tian et al. (2015), scenario 1: own ship and two target ships</p>");
  std::filesystem::remove(dir / "style.css");
  CHECK_THROWS_WITH(report::load_templates(dir), Contains("style.css"));
  std::ofstream(dir / "style.css") << "p{}";
  std::ofstream(dir / "scenario.html.mustache") << "{{#unclosed}}";
  CHECK_THROWS_WITH(report::render_scenario_page(page_for(r), report::load_templates(dir)),
                    Contains("scenario.html.mustache"));
  std::filesystem::remove_all(dir);
}
