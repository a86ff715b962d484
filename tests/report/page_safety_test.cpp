// Escaping everywhere: JSON inside pages, the pages' script policy, and junit.xml for any name.
#include "vochart/report/page_safety.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "report/report_fixture.hpp"
#include "support/temp_path.hpp"
#include "vochart/report/batch_outputs.hpp"
#include "vochart/report/player.hpp"

using namespace vochart;
using namespace vochart::test;
using Catch::Matchers::Contains;

namespace {

// The bodies of the page's executable inline scripts (not JSON data blocks).
std::vector<std::string> inline_scripts(const std::string& html) {
  std::vector<std::string> out;
  for (auto at = html.find("<script"); at != std::string::npos; at = html.find("<script", at + 1)) {
    const auto tag_end = html.find('>', at);
    const auto close = html.find("</script>", tag_end);
    if (html.substr(at, tag_end - at).find("application/json") == std::string::npos)
      out.push_back(html.substr(tag_end + 1, close - tag_end - 1));
  }
  return out;
}

std::string script_src(const std::string& html) {
  const auto at = html.find("script-src ");
  return html.substr(at, html.find('"', at) - at);
}

bool xmllint_accepts(const std::string& xml) {
  const auto file = vochart::test::temp_path("junit-safety.xml");
  std::ofstream(file, std::ios::binary) << xml;
  const bool ok = std::system(("xmllint --noout " + file.string() + " 2>/dev/null").c_str()) == 0;
  std::filesystem::remove(file);
  return ok;
}

report::Player small_player(const SimResult& r) {
  report::Player p;
  p.frames = {{0.0, "data:image/png;base64,AAAA"}, {10.0, "data:image/png;base64,AAAA"}};
  p.markers = {{'a', 0.0, 0, "start"}};
  p.width_px = 64;
  p.height_px = 48;
  (void)r;
  return p;
}

}  // namespace

TEST_CASE("SHA-256 matches the standard test vectors", "[report][csp]") {
  CHECK(report::sha256_base64("") == "47DEQpj8HBSa+/TImW+5JCeuQeRkm5NMpJWZG3hSuFU=");
  CHECK(report::sha256_base64("abc") == "ungWv48Bz+pBQUDeXa4iI7ADYaOWF3qctBD/YfIAFa0=");
  CHECK(report::sha256_base64("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "JI1qYdIGOLjlwCaTDD5gOaM85Flk/yFn9uzt1BnbBsE=");
  CHECK(report::sha256_base64(std::string(1000000, 'a')) ==
        "zcduXJkU+5KBocfihNc+Z/GAmkiklyAOBG05zMcRLNA=");
}

TEST_CASE("JSON inside a script element cannot end, comment out or break it", "[report][escape]") {
  const nlohmann::json j{{"name", "<!--<script></script>&amp;"},
                         {"separators", "a\u2028b\u2029c"},
                         {"plain", "Ålesund"}};
  const std::string safe = report::json_for_script(j.dump());
  for (const char* bad : {"<", ">", "&", "\u2028", "\u2029"})
    CHECK(safe.find(bad) == std::string::npos);
  CHECK(nlohmann::json::parse(safe) == j);  // JSON reads the escapes back as the same text
  CHECK_THAT(safe, Contains("Ålesund"));
}

TEST_CASE("a target named to swallow the page stays inside the player's data",
          "[report][escape][player]") {
  Scenario s = colliding();
  s.targets[0].name = "<!--<script>";
  s.targets.push_back(s.targets[0]);
  s.targets[1].name = "</script><script>alert(1)</script>";
  s.targets[1].position_m.y() = 2000.0;
  const SimResult r = simulate(s);
  const std::string player =
      report::render_player(small_player(r), r, report::load_templates(std::nullopt));
  CHECK(player.find("<!--") == std::string::npos);
  CHECK(player.find("alert(1)</script>") == std::string::npos);
  const auto data_at = player.find("id=\"player-data\">");
  REQUIRE(data_at != std::string::npos);
  const std::string data =
      player.substr(data_at + 17, player.find("</script>", data_at) - data_at - 17);
  CHECK(data.find('<') == std::string::npos);
  CHECK_THAT(data, Contains("\\u003c!--\\u003cscript\\u003e"));
  // The whole page keeps exactly its own scripts.
  report::ScenarioPage page = page_for(r);
  page.replay = small_player(r);
  const std::string html = report::render_scenario_page(page, report::load_templates(std::nullopt));
  CHECK(inline_scripts(html).size() == 2);  // the player and the self-check
}

TEST_CASE("every page runs only its own scripts, named by hash, never unsafe-inline",
          "[report][csp]") {
  const SimResult r = simulate(paper(1));
  const report::Templates t = report::load_templates(std::nullopt);
  report::ScenarioPage with_player = page_for(r);
  with_player.replay = small_player(r);
  const std::vector<std::string> pages{
      report::render_scenario_page(page_for(r), t), report::render_scenario_page(with_player, t),
      report::render_index_page({{&r, "x.yaml", "x", "", 0.0}}, t, "t", "v"),
      report::render_replay_page(small_player(r), r, t, "x.yaml", "v")};
  for (const std::string& html : pages) {
    const std::string policy = script_src(html);
    INFO(policy);
    CHECK(policy.find("unsafe-inline") == std::string::npos);
    CHECK(policy.find(report::kInlineScriptsSource) == std::string::npos);
    const auto scripts = inline_scripts(html);
    REQUIRE_FALSE(scripts.empty());
    for (const std::string& body : scripts)
      CHECK_THAT(policy, Contains("'sha256-" + report::sha256_base64(body) + "'"));
  }
  // A page without scripts runs none.
  CHECK(report::with_script_hashes("<meta content=\"script-src 'vochart-inline-scripts'\">") ==
        "<meta content=\"script-src 'none'\">");
  // A data block is not a script; an edited script no longer matches its hash.
  const std::string page = report::with_script_hashes(
      "script-src 'vochart-inline-scripts' <script type=\"application/json\">{}</script>"
      "<script>run()</script>");
  CHECK_THAT(page, Contains("'sha256-" + report::sha256_base64("run()") + "'"));
  CHECK(page.find(report::sha256_base64("{}")) == std::string::npos);
}

TEST_CASE("junit.xml is well-formed XML 1.0 for names with any characters",
          "[report][junit][escape]") {
  Scenario s = colliding();
  const SimResult base = simulate(s);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> byte(0, 255);
  for (const std::string& name :
       {std::string("ctrl\x01\x0c\x1b[31m"), std::string("nul\0x", 5),
        std::string("bad utf8 \xff\xfe"), std::string("nonchar \xef\xbf\xbe"),
        std::string("surrogate \xed\xa0\x80"), std::string("]]><!-- &")}) {
    SimResult r = base;
    r.scenario.name = name;
    const std::string xml = report::junit_xml({{&r, name + ".yaml", "x", "", 0.0}});
    INFO(name);
    CHECK(xmllint_accepts(xml));
  }
  for (int trial = 0; trial < 20; ++trial) {
    std::string name(16, '\0');
    for (char& c : name) c = static_cast<char>(byte(rng));
    SimResult r = base;
    r.scenario.name = name;
    INFO(trial);
    CHECK(xmllint_accepts(report::junit_xml({{&r, "f.yaml", "x", "", 0.0}})));
  }
  CHECK_THAT(report::xml_escape("a\x01"
                                "b"),
             Contains("a\xef\xbf\xbd"
                      "b"));
}

TEST_CASE("junit.xml is the same for identical batches unless times are asked for",
          "[report][junit]") {
  const SimResult r = simulate(colliding());
  const std::string a = report::junit_xml({{&r, "c.yaml", "c", "", 0.123}});
  const std::string b = report::junit_xml({{&r, "c.yaml", "c", "", 9.876}});
  CHECK(a == b);
  CHECK(a.find("time=") == std::string::npos);
  const std::string timed = report::junit_xml({{&r, "c.yaml", "c", "", 0.123}}, true);
  CHECK_THAT(timed, Contains("time=\"0.123\""));
  CHECK(xmllint_accepts(timed));
}
