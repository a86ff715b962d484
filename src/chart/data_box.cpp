// The data box (time, own COG/SOG, ψd, per target BRG, RNG, CPA, TCPA and why it is ignored).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "frame_parts.hpp"
#include "page_geometry.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/core/units.hpp"

namespace vochart::chart::detail {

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

Text make_text(const ChartStyle& st, std::string s, PointMm at, Anchor align, bool bold) {
  Text t;
  t.text = std::move(s);
  t.anchor = at;
  t.align = align;
  t.size_mm = st.text_mm;
  t.bold = bold;
  t.token = st.text;
  return t;
}

namespace {

std::string format_tcpa(const ClosestApproach& cpa) {
  if (!cpa.defined) return "—";
  const double minutes = cpa.tcpa_s / 60.0;
  // Whole minutes from 10 on, so that the value keeps clear of its label in the column.
  const int decimals = std::abs(minutes) >= 9.95 ? 0 : 1;
  return fmt::format("{}{:.{}f} min", minutes < -0.05 ? "−" : "", std::abs(minutes), decimals);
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
  // The name column as wide as the longest name (own ship's and targets', bold), at least 9 mm.
  double name_w = 9.0 * s;
  name_w = std::max(name_w, c.metrics.width_mm(c.result.scenario.own_ship.name, st.text_mm, true));
  for (const TargetSpec& t : c.result.scenario.targets)
    name_w = std::max(name_w, c.metrics.width_mm(t.name, st.text_mm, true));
  name_w += 1.5 * s;
  const double pair_gap = 2.5 * s;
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
    const bool red = c.threat(i) || c.result.scenario.targets[i].is_static;
    const std::string token = red ? st.danger : st.target;
    const std::string role = "data:" + c.target_name(i);
    row(role, c.target_name(i), token, true, "BRG", format_course(a.bearing_deg), "RNG",
        format_nm(a.range_m));
    row(role + ":cpa", "", token, false, "CPA", format_nm(a.cpa.dcpa_m), "TCPA",
        format_tcpa(a.cpa));
    // Why the decision leaves it out, as the policy recorded it.
    if (const std::string note = ignored_note(a); !note.empty()) {
      Text t = make_text(st, note, {x_a, y}, Anchor::BottomLeft);
      t.token = st.text_secondary;
      c.out.add(Layer::Text, role + ":ignored", t);
      y += line;
    }
  }
}

int data_box_rows(const Decision& decision) {
  int rows = 4;
  for (const TargetAssessment& a : decision.targets) rows += a.considered ? 2 : 3;
  return rows;
}

}  // namespace vochart::chart::detail
