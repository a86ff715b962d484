// Truthful key frames, asserted as properties of every figure of every shipped scenario and of
// generated encounters of every type: the action range drawn as a ring, targets the decision
// ignores drawn and listed as ignored, insets and legends over nothing, labels clear of symbols
// and of each other and next to what they name (or joined to it by a leader line).

#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <map>

#include "page_geometry.hpp"
#include "support/chart_figures.hpp"
#include "vochart/chart/composite.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;
using namespace vochart::chart;

namespace {

using Figure = test::ChartFigure;
const std::vector<SimResult>& runs() { return test::chart_runs(); }
const std::vector<Figure>& all_figures() { return test::all_chart_figures(); }
using test::run_of;

RectMm bounds(const Item& item) { return shape_bounds(item.shape, default_text_metrics()); }

const Item* item(const DisplayList& list, const std::string& role) { return list.find(role); }

bool disc_meets(PointMm c, double r, const RectMm& b) {
  const double dx = c.x_mm - std::clamp(c.x_mm, b.x_mm, b.right_mm());
  const double dy = c.y_mm - std::clamp(c.y_mm, b.y_mm, b.bottom_mm());
  return std::hypot(dx, dy) < r;
}

double distance_to(PointMm p, const RectMm& b) {
  return std::hypot(p.x_mm - std::clamp(p.x_mm, b.x_mm, b.right_mm()),
                    p.y_mm - std::clamp(p.y_mm, b.y_mm, b.bottom_mm()));
}

// The ship symbols of one panel: name → symbol ("own" for the own ship).
std::map<std::string, const Symbol*> ships_of(const DisplayList& list, const std::string& prefix,
                                              const SimResult& r) {
  std::map<std::string, const Symbol*> out;
  if (const Item* own = item(list, prefix + "own-ship")) out["own"] = &std::get<Symbol>(own->shape);
  for (const TargetSpec& t : r.scenario.targets) {
    const Item* s = item(list, prefix + (t.is_static ? "hazard:" : "target:") + t.name);
    if (s) out[t.name] = &std::get<Symbol>(s->shape);
  }
  return out;
}

}  // namespace

TEST_CASE("key frames tell the truth about the decision on every shipped and generated run",
          "[chart][truthful]") {
  REQUIRE(runs().size() >= 24 + 24);
  SECTION("the action range is a ring around the own ship, labelled with its range in NM") {
    int rings = 0, labels = 0;
    for (const SimResult& r : runs()) {
      for (const KeyFrame& f : r.keyframes) {
        INFO(r.scenario.name << " frame " << f.label);
        const DisplayList list = build_keyframe(r, f);
        const Decision& d = r.instants[f.instant].decision;
        const Item* ring = item(list, "action-range");
        if (!d.action_range_m) {
          CHECK(ring == nullptr);
          continue;
        }
        REQUIRE(ring != nullptr);
        const Symbol& own = std::get<Symbol>(item(list, "own-ship")->shape);
        // Its radius against a safety circle's: the ranges' ratio, whatever the scale.
        const auto* arc = std::get_if<Arc>(&ring->shape);
        const auto* circle =
            std::get_if<Arc>(&item(list, "safety-circle:" + r.scenario.targets[0].name)->shape);
        double ring_mm = 0.0;
        if (arc) {
          ring_mm = arc->radius_mm;
          CHECK(arc->centre == own.centre);
          CHECK(!arc->stroke->dash_mm.empty());
          if (circle) {
            CHECK(arc->radius_mm / circle->radius_mm ==
                  Approx(*d.action_range_m / r.scenario.targets[0].radius_m).epsilon(1e-9));
          }
          ++rings;
        } else {
          const Path& piece = std::get<Path>(ring->shape);
          // The clipped ring's vertices are on the circle (its first may be on the border).
          ring_mm = detail::distance_mm(own.centre, piece.points.at(1));
        }
        if (const Item* label = item(list, "label:action-range")) {
          const Text& t = std::get<Text>(label->shape);
          CHECK(t.text == fmt::format("{:.2f} NM", *d.action_range_m / 1852.0));
          CHECK(detail::distance_mm(own.centre, t.anchor) == Approx(ring_mm).epsilon(1e-6));
          ++labels;
        }
      }
    }
    CHECK(rings > 50);
    CHECK(labels > 50);
  }
  SECTION("targets the decision ignores are outlines in the chart, and the data box says why") {
    int beyond = 0, standing = 0;
    for (const SimResult& r : runs()) {
      bool legend_beyond = false;
      for (const KeyFrame& f : r.keyframes) {
        INFO(r.scenario.name << " frame " << f.label);
        const DisplayList list = build_keyframe(r, f);
        const Decision& d = r.instants[f.instant].decision;
        bool frame_beyond = false;
        for (std::size_t i = 0; i < d.targets.size(); ++i) {
          const TargetAssessment& a = d.targets[i];
          const TargetSpec& spec = r.scenario.targets[i];
          INFO(spec.name);
          const Item* note = item(list, "data:" + spec.name + ":ignored");
          if (a.considered) {
            CHECK(note == nullptr);
            continue;
          }
          REQUIRE(note != nullptr);
          const std::string& text = std::get<Text>(note->shape).text;
          if (a.ignored == Ignored::BeyondActionRange) {
            CHECK(text == "ignored: beyond action range");
            CHECK(a.range_m > *d.action_range_m);
            ++beyond;
            frame_beyond = true;
          } else {
            CHECK(text == "ignored: standing on");
            ++standing;
          }
          for (const Item* cone : list.find_all("cone:" + spec.name)) {
            const Path& p = std::get<Path>(cone->shape);
            CHECK_FALSE(p.fill.has_value());
            CHECK(p.stroke->token != "DNGHL");
          }
          if (!spec.is_static) {
            if (const Item* s = item(list, "target:" + spec.name))
              CHECK(std::get<Symbol>(s->shape).stroke.token != "DNGHL");
          }
        }
        // The legend explains the outline whenever the frame has one.
        bool listed = false;
        for (const Item* t : list.find_all("legend:"))
          if (const auto* text = std::get_if<Text>(&t->shape))
            listed = listed || text->text == "Ignored: beyond range";
        CHECK(listed == frame_beyond);
        legend_beyond = legend_beyond || frame_beyond;
      }
      const DisplayList composite = build_composite(r, r.keyframes, figure_preset("double"));
      bool listed = false;
      for (const Item* t : composite.find_all("legend:"))
        if (const auto* text = std::get_if<Text>(&t->shape))
          listed = listed || text->text == "Ignored: beyond range";
      CHECK(listed == legend_beyond);
    }
    CHECK(beyond > 10);
    CHECK(standing > 0);
  }
  SECTION("insets, data boxes and legends cover no ship, safety circle or label") {
    int panels = 0;
    for (const Figure& fig : all_figures()) {
      const SimResult& r = run_of(fig);
      std::vector<std::pair<std::string, RectMm>> covers;
      for (const Item& it : fig.list.items) {
        const std::string base =
            it.role.substr(it.role.find('/') == std::string::npos ? 0 : it.role.find('/') + 1);
        if (base == "inset" || base == "legend" || base == "data-box")
          covers.emplace_back(it.role, bounds(it));
      }
      REQUIRE(!covers.empty());
      for (const Item& it : fig.list.items) {
        const std::string base =
            it.role.substr(it.role.find('/') == std::string::npos ? 0 : it.role.find('/') + 1);
        const bool ship =
            std::holds_alternative<Symbol>(it.shape) &&
            (base.starts_with("target:") || base.starts_with("hazard:") || base == "own-ship");
        const bool circle = base.starts_with("safety-circle:");
        const bool label = std::holds_alternative<Text>(it.shape) && !base.starts_with("inset") &&
                           !base.starts_with("legend") && !base.starts_with("data");
        if (!ship && !circle && !label) continue;
        for (const auto& [role, box] : covers) {
          INFO(fig.name << ": '" << it.role << "' under '" << role << "'");
          if (const auto* arc = std::get_if<Arc>(&it.shape); arc && circle) {
            CHECK_FALSE(disc_meets(arc->centre, arc->radius_mm, box));
          } else if (const auto* path = std::get_if<Path>(&it.shape); path && circle) {
            CHECK(detail::clip_polyline(path->points, box).empty());
          } else {
            CHECK_FALSE(bounds(it).intersects(box));
          }
        }
      }
      panels += static_cast<int>(fig.panels.size());
      (void)r;
    }
    CHECK(panels > 300);
  }
}

namespace {

bool is_crowded(const Figure& fig) {
  return fig.name.ends_with("composite-single") || fig.name.ends_with("composite-slide");
}

// Labels of the figures `crowded` selects (the single-column and slide composites, or the rest).
void check_labels(bool crowded) {
  const TextMetrics& m = default_text_metrics();
  int moved = 0, near = 0;
  for (const Figure& fig : all_figures()) {
    if (is_crowded(fig) != crowded) continue;
    const SimResult& r = run_of(fig);
    // Texts on the charts and on the furniture (inset, data box, legend); a furniture panel
    // hides the chart's symbols under it, so its texts are checked against its own symbols.
    struct Box {
      std::string role;
      RectMm box;
      bool furniture;
    };
    std::vector<Box> texts, symbols;
    for (const Item& it : fig.list.items) {
      const bool furniture = it.layer >= Layer::Furniture;
      if (std::holds_alternative<Text>(it.shape))
        texts.push_back(
            {it.role, bounds(it), furniture && it.role.find("inset") != std::string::npos});
      if (std::holds_alternative<Symbol>(it.shape))
        symbols.push_back({it.role, bounds(it), furniture});
    }
    for (std::size_t a = 0; a < texts.size(); ++a) {
      for (std::size_t b = a + 1; b < texts.size(); ++b) {
        INFO(fig.name << ": '" << texts[a].role << "' and '" << texts[b].role << "'");
        CHECK_FALSE(texts[a].box.intersects(texts[b].box));
      }
      for (const Box& s : symbols) {
        if (texts[a].furniture && !s.furniture) continue;
        INFO(fig.name << ": '" << texts[a].role << "' over symbol '" << s.role << "'");
        CHECK_FALSE(texts[a].box.intersects(s.box));
      }
    }
    for (const auto& [prefix, frame] : fig.panels) {
      const auto ships = ships_of(fig.list, prefix, r);
      const Instant& in = r.instants[frame->instant];
      // A ship with a symbol has a label, a ship off the chart has neither.
      for (std::size_t i = 0; i < in.targets.size(); ++i) {
        const std::string& name = r.scenario.targets[i].name;
        INFO(fig.name << " " << prefix << name);
        CHECK((item(fig.list, prefix + "label:" + name) != nullptr) == (ships.count(name) == 1));
      }
      for (const auto& [name, symbol] : ships) {
        INFO(fig.name << " " << prefix << name);
        const Item* label = item(fig.list, prefix + "label:" + name);
        REQUIRE(label != nullptr);
        const Text& text = std::get<Text>(label->shape);
        const RectMm box = text_box(text, m);
        const Item* leader = item(fig.list, prefix + "leader:" + name);
        const double own_d = distance_to(symbol->centre, box);
        // The own ship's label goes outside its course rose (ring, band and ticks).
        double reach_mm = symbol->size_mm / 2;
        if (name == "own") {
          const Arc& rose = std::get<Arc>(item(fig.list, prefix + "rose:ring")->shape);
          reach_mm = std::max(reach_mm, rose.radius_mm + 0.6 * text.size_mm);
        }
        if (leader) {
          // Joined to its ship: from just outside the symbol to the label's edge.
          const Path& line = std::get<Path>(leader->shape);
          CHECK(distance_to(line.points.back(), box) < 1e-6);
          CHECK(detail::distance_mm(line.points.front(), symbol->centre) <=
                reach_mm + 0.35 * text.size_mm + 1e-6);
          ++moved;
          continue;
        }
        // Next to its ship and nearer it than any other ship.
        CHECK(own_d <= reach_mm + 0.85 * text.size_mm + 1e-6);
        for (const auto& [other, s] : ships) {
          if (other == name) continue;
          INFO("nearer " << other);
          CHECK(distance_to(s->centre, box) >= own_d);
        }
        ++near;
      }
      // ψ (or "ψ = ψd") next to its mark on the rose, or joined to it.
      if (const Item* psi = item(fig.list, prefix + "label:psi");
          psi && !item(fig.list, prefix + "leader:psi")) {
        const Path& mark = std::get<Path>(item(fig.list, prefix + "rose:psi")->shape);
        const Text& text = std::get<Text>(psi->shape);
        INFO(fig.name << " " << prefix << " " << text.text);
        CHECK(distance_to(mark.points.back(), text_box(text, m)) <= 1.5 * text.size_mm);
      }
    }
  }
  CHECK(near > (crowded ? 300 : 150));
  INFO("labels moved with a leader: " << moved);
  CHECK(moved < near / 5);
}

}  // namespace

TEST_CASE("labels overlap neither each other nor any symbol, and sit by what they name",
          "[chart][truthful]") {
  check_labels(false);
}

// The crowded ones: a 2 × 2 of 40 mm panels, or slide panels beside their insets.
TEST_CASE("labels in the single-column and slide composites are as clear as in the others",
          "[chart][truthful]") {
  check_labels(true);
}

TEST_CASE("the rose's course labels name their marks, and give way only in a crowded composite",
          "[chart][truthful]") {
  std::map<std::string, std::pair<int, int>> missing;  // figure kind → panels, panels without
  int apart = 0, same_course = 0;
  for (const Figure& fig : all_figures()) {
    const SimResult& r = run_of(fig);
    const std::string kind = fig.name.substr(fig.name.rfind(' ') + 1);
    for (const auto& [prefix, frame] : fig.panels) {
      if (!item(fig.list, prefix + "own-ship")) continue;
      INFO(fig.name << " " << prefix);
      const Decision& d = r.instants[frame->instant].decision;
      const bool same = std::abs(wrap_180(d.demanded_course_deg - d.course_deg)) < 0.05;
      const Item* psi = item(fig.list, prefix + "label:psi");
      const Item* psi_d = item(fig.list, prefix + "label:psi-d");
      if (psi) CHECK(std::get<Text>(psi->shape).text == (same ? "ψ = ψd" : "ψ"));
      if (psi_d) CHECK(std::get<Text>(psi_d->shape).text == "ψd");
      if (same) CHECK(psi_d == nullptr);
      // Next to the ψd wedge's tip, or joined to it.
      if (psi_d && !item(fig.list, prefix + "leader:psi-d")) {
        const Path& wedge = std::get<Path>(item(fig.list, prefix + "rose:psi-d")->shape);
        const Text& t = std::get<Text>(psi_d->shape);
        CHECK(distance_to(wedge.points.front(), text_box(t, default_text_metrics())) <=
              2.0 * t.size_mm);
      }
      auto& [panels, without] = missing[kind.starts_with("composite-") ? kind : "frame"];
      ++panels;
      if (!psi || (!same && !psi_d)) {
        // The legend names the marks a label was left off.
        bool named = false;
        for (const Item* legend : fig.list.find_all("legend:"))
          if (const auto* text = std::get_if<Text>(&legend->shape))
            named = named || text->text == "ψ course, ψd demand";
        CHECK(named);
        ++without;
      }
      if (psi && psi_d) ++apart;
      if (psi && same) ++same_course;
    }
  }
  CHECK(apart > 100);
  CHECK(same_course > 100);
  // At display size every key frame names both marks; a print or slide composite may leave them
  // to the legend in a few crowded panels, never in more than one panel in twenty.
  for (const auto& [kind, counts] : missing) {
    INFO(kind << ": " << counts.second << " of " << counts.first
              << " panels without a course label");
    CHECK(counts.first > 150);
    if (kind == "frame")
      CHECK(counts.second == 0);
    else
      CHECK(counts.second * 20 <= counts.first);
  }
}
