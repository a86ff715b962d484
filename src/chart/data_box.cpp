// The data box (time, own COG/SOG, ψd, per target BRG, RNG, CPA, TCPA) and the legend.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "frame_parts.hpp"
#include "page_geometry.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/core/units.hpp"

namespace vochart::chart::detail {

namespace {

void panel(DisplayList& out, const std::string& role, const RectMm& box, const ChartStyle& st) {
  out.add(Layer::Furniture, role,
          Path{{{box.x_mm, box.y_mm},
                {box.right_mm(), box.y_mm},
                {box.right_mm(), box.bottom_mm()},
                {box.x_mm, box.bottom_mm()}},
               true,
               stroke(st.border, st.thin_mm),
               fill(st.page)});
}

Text make_text(const ChartStyle& st, std::string s, PointMm at, Anchor align, bool bold = false) {
  Text t;
  t.text = std::move(s);
  t.anchor = at;
  t.align = align;
  t.size_mm = st.text_mm;
  t.bold = bold;
  t.token = st.text;
  return t;
}

std::string format_tcpa(const ClosestApproach& cpa) {
  if (!cpa.defined) return "—";
  const double minutes = cpa.tcpa_s / 60.0;
  return fmt::format("{}{:.1f} min", minutes < -0.05 ? "−" : "", std::abs(minutes));
}

}  // namespace

void draw_data_box(const FrameContext& c, const RectMm& box) {
  const ChartStyle& st = c.style;
  panel(c.out, "data-box", box, st);
  const double line = 1.3 * st.text_mm;
  const double pad = st.gap_mm;
  const double s = st.text_mm / ChartStyle{}.text_mm;
  const double x0 = box.x_mm + pad;
  // Columns: name, then two label–value pairs with values right-aligned and a clear gap between.
  const double name_w = 11.0 * s;
  const double pair_gap = 4.0 * s;
  const double pair_w = (box.width_mm - 2 * pad - name_w - pair_gap) / 2;
  const double x_a = x0 + name_w, x_a_end = x_a + pair_w;
  const double x_b = x_a_end + pair_gap, x_b_end = box.right_mm() - pad;
  double y = box.y_mm + pad + line * 0.75;
  auto row = [&](const std::string& role, const std::string& name, const std::string& token,
                 bool bold, const std::string& la, const std::string& va, const std::string& lb,
                 const std::string& vb) {
    if (!name.empty()) {
      Text t = make_text(st, name, {x0, y}, Anchor::BottomLeft, bold);
      t.token = token;
      c.out.add(Layer::Text, role + ":name", t);
    }
    if (!la.empty())
      c.out.add(Layer::Text, role + ":a", make_text(st, la, {x_a, y}, Anchor::BottomLeft));
    if (!va.empty())
      c.out.add(Layer::Text, role + ":a-value",
                make_text(st, va, {x_a_end, y}, Anchor::BottomRight));
    if (!lb.empty())
      c.out.add(Layer::Text, role + ":b", make_text(st, lb, {x_b, y}, Anchor::BottomLeft));
    if (!vb.empty())
      c.out.add(Layer::Text, role + ":b-value",
                make_text(st, vb, {x_b_end, y}, Anchor::BottomRight));
    y += line;
  };
  const Decision& dec = c.now.decision;
  const double own_speed = c.result.scenario.own_ship.speed_mps;
  row("data:time", "t", st.text, false, "", format_time(c.now.t_s), "δ",
      fmt::format("{}{:.1f}°", c.now.own.rudder_deg < -0.05 ? "−" : "",
                  std::abs(c.now.own.rudder_deg)));
  row("data:own", c.result.scenario.own_ship.name, st.own, true, "COG",
      format_course(c.now.own.course_deg), "SOG", format_speed(own_speed));
  const double turn = wrap_180(dec.demanded_course_deg - dec.course_deg);
  row("data:demand", "", st.text, false, "ψd", format_course(dec.demanded_course_deg), "Δψ",
      fmt::format("{}{:.1f}°",
                  turn < -0.05  ? "−"
                  : turn > 0.05 ? "+"
                                : "",
                  std::abs(turn)));
  const double rule_y = y - line + 0.45 * line;
  c.out.add(Layer::FurnitureContent, "data:rule",
            Path{{{box.x_mm + pad, rule_y}, {box.right_mm() - pad, rule_y}},
                 false,
                 stroke(st.border, st.thin_mm),
                 std::nullopt});
  y += 0.3 * line;
  for (std::size_t i = 0; i < dec.targets.size(); ++i) {
    const TargetAssessment& a = dec.targets[i];
    const std::string token = a.conflict                               ? st.danger
                              : c.result.scenario.targets[i].is_static ? st.danger
                                                                       : st.target;
    const std::string role = "data:" + c.target_name(i);
    row(role, c.target_name(i), token, true, "BRG", format_course(a.bearing_deg), "RNG",
        format_nm(a.range_m));
    row(role + ":cpa", "", token, false, "CPA", format_nm(a.cpa.dcpa_m), "TCPA",
        format_tcpa(a.cpa));
  }
}

namespace {

enum class Sample {
  OwnShip,
  Target,
  Dangerous,
  Hazard,
  Circle,
  ConeHot,
  ConeCold,
  Forbidden,
  Admissible,
  Marks,
  Track
};

struct Entry {
  Sample sample;
  std::string text;
};

std::vector<Entry> legend_entries(const ChartStyle& st, bool any_static) {
  const std::string vector = fmt::format("{:g} min vector", st.vector_time_s / 60.0);
  std::vector<Entry> e{{Sample::OwnShip, "Own ship, " + vector},
                       {Sample::Target, "Target, " + vector},
                       {Sample::Dangerous, "Target in conflict"}};
  if (any_static) e.push_back({Sample::Hazard, "Static target"});
  e.insert(e.end(),
           {{Sample::Circle, "Safety circle R"},
            {Sample::ConeHot, "Cone holding ψ"},
            {Sample::ConeCold, "Cone clear of ψ"},
            {Sample::Forbidden, "Forbidden ψc"},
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
                        bool any_static) {
  const auto entries = legend_entries(st, any_static);
  const Grid g = legend_grid(box_width_mm, st, metrics, entries);
  return g.rows * g.line + 2 * st.gap_mm;
}

void draw_legend(DisplayList& out, const RectMm& box, const ChartStyle& st,
                 const TextMetrics& metrics, bool any_static, const std::string& prefix) {
  const auto entries = legend_entries(st, any_static);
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

}  // namespace vochart::chart::detail
