// The legend: a sample and a line of text for every kind of thing the figure's frames show.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "frame_parts.hpp"
#include "page_geometry.hpp"
#include "vochart/core/units.hpp"

namespace vochart::chart::detail {

namespace {

enum class Sample {
  OwnShip,
  Target,
  Dangerous,
  Hazard,
  Circle,
  ConeHot,
  ConeCold,
  ConeIgnored,
  ActionRange,
  Forbidden,
  Admissible,
  Marks,
  Track
};

struct Entry {
  Sample sample;
  std::string text;
};

std::vector<Entry> legend_entries(const ChartStyle& st, const LegendContent& content) {
  const std::string vector = fmt::format("{:g} min vector", st.vector_time_s / 60.0);
  std::vector<Entry> e{{Sample::OwnShip, "Own ship, " + vector},
                       {Sample::Target, "Target, " + vector},
                       {Sample::Dangerous, "Target in conflict"}};
  if (content.any_static) e.push_back({Sample::Hazard, "Static target"});
  e.insert(e.end(), {{Sample::Circle, "Safety circle R"},
                     {Sample::ConeHot, "Cone holding ψ"},
                     {Sample::ConeCold, "Cone clear of ψ"}});
  if (content.beyond_range) e.push_back({Sample::ConeIgnored, "Ignored: beyond range"});
  if (content.standing_on) e.push_back({Sample::ConeIgnored, "Ignored: standing on"});
  if (content.action_range_m)
    e.push_back({Sample::ActionRange, "Action range " + format_nm(*content.action_range_m)});
  e.insert(e.end(),
           {{Sample::Forbidden, "Forbidden ψc"},
            {Sample::Admissible, "Admissible ψa"},
            {Sample::Marks, "ψ course, ψd demand"},
            {Sample::Track, fmt::format("Track, dots {:g} min", st.past_dot_interval_s / 60.0)}});
  return e;
}

struct Grid {
  double sample_w, entry_w, line;
  int columns, rows;
};

Grid legend_grid(double width_mm, const ChartStyle& st, const TextMetrics& m,
                 const std::vector<Entry>& entries) {
  Grid g{};
  g.sample_w = 2.6 * st.text_mm;
  g.line = 1.35 * st.text_mm;
  double text_w = 0.0;
  for (const Entry& e : entries) text_w = std::max(text_w, m.width_mm(e.text, st.text_mm, false));
  g.entry_w = g.sample_w + st.gap_mm * 2 + text_w + st.gap_mm * 2;
  g.columns = std::max(1, static_cast<int>((width_mm - 2 * st.gap_mm) / g.entry_w));
  g.rows = (static_cast<int>(entries.size()) + g.columns - 1) / g.columns;
  return g;
}

void draw_sample(DisplayList& out, const std::string& role, Sample s, const RectMm& r,
                 const ChartStyle& st) {
  const PointMm mid = r.centre();
  const PointMm left{r.x_mm, mid.y_mm}, right{r.right_mm(), mid.y_mm};
  auto path = [&](std::vector<PointMm> pts, bool closed, std::optional<StrokeStyle> sk,
                  std::optional<FillStyle> f) {
    out.add(Layer::FurnitureContent, role,
            Path{std::move(pts), closed, std::move(sk), std::move(f)});
  };
  const double h = r.height_mm;
  switch (s) {
    case Sample::OwnShip:
      path({{r.x_mm + st.own_ship_mm / 2, mid.y_mm}, right}, false,
           stroke(st.own, st.bold_mm, st.vector_dash_mm), std::nullopt);
      out.add(Layer::FurnitureContent, role,
              Symbol{SymbolKind::OwnShip,
                     {r.x_mm + st.own_ship_mm / 2, mid.y_mm},
                     90.0,
                     st.own_ship_mm,
                     stroke(st.own, st.medium_mm),
                     fill(st.sea, 1)});
      break;
    case Sample::Target:
    case Sample::Dangerous: {
      const bool d = s == Sample::Dangerous;
      const std::string& tok = d ? st.danger : st.target;
      const double size = d ? st.dangerous_target_mm : st.target_mm;
      path({{r.x_mm + size / 2, mid.y_mm}, right}, false,
           stroke(tok, d ? st.bold_mm : st.medium_mm, st.vector_dash_mm), std::nullopt);
      out.add(Layer::FurnitureContent, role,
              Symbol{SymbolKind::Target,
                     {r.x_mm + size / 2, mid.y_mm},
                     90.0,
                     size,
                     stroke(tok, d ? st.bold_mm : st.medium_mm),
                     fill(tok, 3)});
      break;
    }
    case Sample::Hazard:
      out.add(Layer::FurnitureContent, role,
              Symbol{SymbolKind::Hazard, mid, 0.0, st.hazard_mm, stroke(st.danger, st.medium_mm),
                     fill(st.danger, 1)});
      break;
    case Sample::Circle:
      out.add(Layer::FurnitureContent, role,
              Arc{mid, h * 0.42, 0.0, 360.0, false, stroke(st.circle, st.thin_mm, st.dash_mm),
                  std::nullopt});
      break;
    case Sample::ConeHot:
    case Sample::ConeCold: {
      const std::string& tok = s == Sample::ConeHot ? st.cone_danger : st.cone_clear;
      const std::vector<PointMm> tri{
          left, {r.right_mm(), r.y_mm + 0.1 * h}, {r.right_mm(), r.bottom_mm() - 0.1 * h}};
      path(tri, true, std::nullopt, fill(tok, s == Sample::ConeHot ? 2 : 3));
      path({tri[1], tri[0], tri[2]}, false,
           stroke(tok, s == Sample::ConeHot ? st.medium_mm : st.thin_mm), std::nullopt);
      break;
    }
    case Sample::ConeIgnored: {
      const std::vector<PointMm> tri{
          left, {r.right_mm(), r.y_mm + 0.1 * h}, {r.right_mm(), r.bottom_mm() - 0.1 * h}, left};
      path(tri, false, stroke(st.cone_clear, st.thin_mm, st.dot_mm), std::nullopt);
      break;
    }
    case Sample::ActionRange: {
      std::vector<double> dash = st.dash_mm;
      for (double& d : dash) d *= 2.0;
      out.add(Layer::FurnitureContent, role,
              Arc{{mid.x_mm, r.y_mm + 2.2 * r.width_mm},
                  2.2 * r.width_mm,
                  -13.0,
                  26.0,
                  false,
                  stroke(st.cone_clear, st.thin_mm, dash),
                  std::nullopt});
      break;
    }
    case Sample::Forbidden:
    case Sample::Admissible:
      path({left, right}, false,
           stroke(s == Sample::Forbidden ? st.danger : st.admissible, st.rose_band_mm),
           std::nullopt);
      break;
    case Sample::Marks: {
      path({{r.x_mm + 0.25 * r.width_mm, mid.y_mm - st.rose_band_mm},
            {r.x_mm + 0.25 * r.width_mm, mid.y_mm + st.rose_band_mm}},
           false, stroke(st.own, st.medium_mm), std::nullopt);
      const double x = r.x_mm + 0.7 * r.width_mm, t = st.time_mark_mm;
      path({{x, mid.y_mm + t}, {x - t, mid.y_mm - t * 1.4}, {x + t, mid.y_mm - t * 1.4}}, true,
           stroke(st.mariner, st.thin_mm), fill(st.mariner));
      break;
    }
    case Sample::Track:
      path({left, right}, false, stroke(st.own_track, st.medium_mm), std::nullopt);
      for (double f : {0.2, 0.5, 0.8}) {
        out.add(Layer::FurnitureContent, role,
                Symbol{SymbolKind::PastPosition,
                       {r.x_mm + f * r.width_mm, mid.y_mm},
                       0.0,
                       st.past_dot_mm * 1.5,
                       stroke(st.own_track, st.thin_mm),
                       fill(st.own_track)});
      }
      break;
  }
}

}  // namespace

double legend_height_mm(double box_width_mm, const ChartStyle& st, const TextMetrics& metrics,
                        const LegendContent& content) {
  const auto entries = legend_entries(st, content);
  const Grid g = legend_grid(box_width_mm, st, metrics, entries);
  return g.rows * g.line + 2 * st.gap_mm;
}

void draw_legend(DisplayList& out, const RectMm& box, const ChartStyle& st,
                 const TextMetrics& metrics, const LegendContent& content,
                 const std::string& prefix) {
  const auto entries = legend_entries(st, content);
  const Grid g = legend_grid(box.width_mm, st, metrics, entries);
  const double used_h = g.rows * g.line + 2 * st.gap_mm;
  panel(out, prefix + "legend", {box.x_mm, box.y_mm, box.width_mm, std::min(box.height_mm, used_h)},
        st);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const int col = static_cast<int>(k) / g.rows;
    const int row = static_cast<int>(k) % g.rows;
    const double x = box.x_mm + st.gap_mm * 2 + col * g.entry_w;
    const double y = box.y_mm + st.gap_mm + row * g.line;
    const RectMm sample{x, y + 0.12 * g.line, g.sample_w, 0.76 * g.line};
    const std::string role = prefix + "legend:" + std::to_string(k);
    draw_sample(out, role, entries[k].sample, sample, st);
    out.add(Layer::Text, role + ":text",
            make_text(st, entries[k].text, {sample.right_mm() + 2 * st.gap_mm, y + g.line / 2},
                      Anchor::Left));
  }
}

namespace {

LegendContent legend_base(const SimResult& result) {
  LegendContent out;
  for (const TargetSpec& t : result.scenario.targets)
    out.any_static = out.any_static || t.is_static;
  return out;
}

void add_decision(LegendContent& out, const Decision& d) {
  if (d.action_range_m) out.action_range_m = d.action_range_m;
  for (const TargetAssessment& a : d.targets) {
    out.beyond_range = out.beyond_range || a.ignored == Ignored::BeyondActionRange;
    out.standing_on = out.standing_on || a.ignored == Ignored::StandOn;
  }
}

}  // namespace

LegendContent legend_content(const SimResult& result, std::span<const KeyFrame> frames) {
  LegendContent out = legend_base(result);
  for (const KeyFrame& f : frames) add_decision(out, result.instants.at(f.instant).decision);
  return out;
}

LegendContent legend_content_of_run(const SimResult& result) {
  LegendContent out = legend_base(result);
  for (const Instant& in : result.instants) add_decision(out, in.decision);
  return out;
}

}  // namespace vochart::chart::detail
