// Ships' names in the data box: a long name is cut to a third of the box and ends with "…", so
// every label and value keeps its column and no text leaves the box or meets another.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "support/runs.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/chart/text_metrics.hpp"

using namespace vochart;
using namespace vochart::chart;

namespace {

std::string repeated(const std::string& piece, std::size_t times) {
  std::string out;
  for (std::size_t i = 0; i < times; ++i) out += piece;
  return out;
}

}  // namespace

TEST_CASE("long ship names are cut in the data box, which keeps every label inside it") {
  const TextMetrics& metrics = default_text_metrics();
  const std::vector<std::pair<std::string, std::string>> names{
      {"OS", "TS1"},
      {"MV Nordic Princess of the Western Isles", "Container vessel Ever Given Again"},
      {repeated("Ö", 300), repeated("船", 2000)},  // multi-byte characters are cut whole
  };
  for (const auto& [own, target] : names) {
    SimResult run = test::paper_run(1);
    run.scenario.own_ship.name = own;
    run.scenario.targets[0].name = target;
    INFO(own.size() << "-byte own name, " << target.size() << "-byte target name");
    const DisplayList list = build_keyframe(run, run.keyframes.at(1));
    const Item* box_item = list.find("data-box");
    REQUIRE(box_item);
    const RectMm box = shape_bounds(box_item->shape, metrics);
    std::vector<RectMm> texts;
    for (const Item* item : list.find_all("data:")) {
      const auto* t = std::get_if<Text>(&item->shape);
      if (!t) continue;
      const RectMm r = text_box(*t, metrics);
      INFO(item->role << " '" << t->text << "'");
      CHECK(box.contains(PointMm{r.x_mm, r.y_mm}));
      CHECK(box.contains(PointMm{r.right_mm(), r.bottom_mm()}));
      if (item->role.size() > 5 && item->role.substr(item->role.size() - 5) == ":name") {
        CHECK(r.width_mm <= box.width_mm / 3 + 1e-9);
        bool cut = t->text != "t";
        for (const std::string& n : {run.scenario.own_ship.name, run.scenario.targets[1].name})
          cut = cut && t->text != n;
        cut = cut && t->text != target;
        if (cut) CHECK(t->text.substr(t->text.size() - 3) == "…");
        // Cut between whole UTF-8 characters: the kept part is a prefix of the name, and the
        // name's next byte starts a character.
        if (cut) {
          const std::string kept = t->text.substr(0, t->text.size() - 3);
          const std::string& full = item->role == "data:own:name" ? own : target;
          CHECK(full.rfind(kept, 0) == 0);
          CHECK((static_cast<unsigned char>(full[kept.size()]) & 0xC0) != 0x80);
        }
      }
      texts.push_back(r);
    }
    // The labels are all there, and no two texts of the box overlap.
    for (const char* label : {"data:own:a", "data:own:b"}) CHECK(list.find(label));
    for (std::size_t i = 0; i < texts.size(); ++i) {
      for (std::size_t j = i + 1; j < texts.size(); ++j) CHECK_FALSE(texts[i].intersects(texts[j]));
    }
  }
}
