// The data box (time, own COG/SOG, ψd, per target BRG, RNG, CPA, TCPA and why it is ignored).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "frame_parts.hpp"
#include "page_geometry.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/core/time_text.hpp"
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

Text token_text(const ChartStyle& st, std::string s, PointMm at, Anchor align,
                const std::string& token, bool bold) {
  Text t;
  t.text = std::move(s);
  t.anchor = at;
  t.align = align;
  t.size_mm = st.text_mm;
  t.bold = bold;
  t.token = token;
  return t;
}

Text make_text(const ChartStyle& st, std::string s, PointMm at, Anchor align, bool bold) {
  return token_text(st, std::move(s), at, align, st.text, bold);
}

std::string tcpa_text(const ClosestApproach& cpa) {
  // No relative motion: the range stays as it is and there is no time to a CPA.
  if (!cpa.defined || !std::isfinite(cpa.tcpa_s)) return "—";
  // Past the CPA the range grows; a navigator reads "opening", not a negative time (a target
  // nearly parallel would read hours: "−264 min").
  if (cpa.tcpa_s <= 0.0) return "opening";
  // Beyond an hour a TCPA says no more than "not soon" (a near-parallel target reaches it only
  // by a hair's difference in speed), and its digits would be noise.
  if (std::round(cpa.tcpa_s) >= kTcpaShownS) return "≥ 1 h";
  return compact_time_text(cpa.tcpa_s);
}

namespace {

// One line of the data box: a name, then two label–value pairs (any part may be empty).
struct Row {
  std::string role, name, token;
  bool bold = false;
  std::string la, va, lb, vb;
  std::string note;  ///< a line of its own under the row, from the first pair's column
  std::string note_role;
};

}  // namespace

void draw_data_box(const FrameContext& c, const RectMm& box) {
  const ChartStyle& st = c.style;
  const Decision& dec = c.now.decision;
  const double own_speed = c.result.scenario.own_ship.speed_mps;
  const double turn = wrap_180(dec.demanded_course_deg - dec.course_deg);
  std::vector<Row> rows;
  rows.push_back({"data:time", "t", st.text, false, "", compact_time_text(c.now.t_s), "δ",
                  fmt::format("{}{:.1f}°", c.now.own.rudder_deg < -0.05 ? "−" : "",
                              std::abs(c.now.own.rudder_deg)),
                  "", ""});
  rows.push_back({"data:own", c.result.scenario.own_ship.name, st.own, true, "COG",
                  format_course(c.now.own.course_deg), "SOG", format_speed(own_speed), "", ""});
  rows.push_back({"data:demand", "", st.text, false, "ψd", format_course(dec.demanded_course_deg),
                  "Δψ",
                  fmt::format("{}{:.1f}°",
                              turn < -0.05  ? "−"
                              : turn > 0.05 ? "+"
                                            : "",
                              std::abs(turn)),
                  "", ""});
  const std::size_t own_rows = rows.size();
  for (std::size_t i = 0; i < dec.targets.size(); ++i) {
    const TargetAssessment& a = dec.targets[i];
    const bool red = c.threat(i) || c.result.scenario.targets[i].is_static;
    const std::string token = red ? st.danger : st.target;
    const std::string role = "data:" + c.target_name(i);
    rows.push_back({role, c.target_name(i), token, true, "BRG", format_course(a.bearing_deg), "RNG",
                    format_nm(a.range_m), "", ""});
    // Under it, why the decision leaves it out, as the policy recorded it.
    rows.push_back({role + ":cpa", "", token, false, "CPA", format_nm(a.cpa.dcpa_m), "TCPA",
                    tcpa_text(a.cpa), ignored_note(a), role + ":ignored"});
  }

  panel(c.out, "data-box", box, st);
  const double line = 1.3 * st.text_mm;
  const double pad = st.gap_mm;
  const double s = st.text_mm / ChartStyle{}.text_mm;
  const auto width = [&](const std::string& text, bool bold = false) {
    return text.empty() ? 0.0 : c.metrics.width_mm(text, st.text_mm, bold);
  };
  const double x0 = box.x_mm + pad;
  // Columns: name, then two label–value pairs with values right-aligned and a clear gap between.
  // Each pair column as wide as its widest label and value need; what is left over is shared
  // equally, so that a long TCPA ("12 min 34 s") takes room from the shorter courses.
  const double pair_gap = 2.0 * s;
  const double label_gap = 1.0 * s;  // at least, between a label and its value
  double need_a = 0.0, need_b = 0.0;
  for (const Row& r : rows) {
    if (!r.la.empty()) need_a = std::max(need_a, width(r.la) + label_gap + width(r.va));
    need_b = std::max(need_b, width(r.lb) + label_gap + width(r.vb));
  }
  // The name column as wide as the longest name (own ship's and targets', bold), at least 9 mm
  // and at most what the pairs leave: longer names are cut to it.
  const double name_gap = 1.5 * s;
  const double name_room =
      std::max(9.0 * s, box.width_mm - 2 * pad - pair_gap - need_a - need_b - name_gap);
  double name_w = 9.0 * s;
  name_w = std::max(name_w, std::min(name_room, width(c.result.scenario.own_ship.name, true)));
  for (const TargetSpec& t : c.result.scenario.targets)
    name_w = std::max(name_w, std::min(name_room, width(t.name, true)));
  for (Row& r : rows) {
    if (r.bold) r.name = fitted_text(c.metrics, r.name, st.text_mm, true, name_w);
  }
  name_w += name_gap;
  // A first value without a label ("t   1 h 00 min 00 s") may reach into the name column.
  for (const Row& r : rows) {
    if (r.la.empty())
      need_a = std::max(need_a, width(r.name, r.bold) + label_gap + width(r.va) - name_w);
  }
  const double room = box.width_mm - 2 * pad - name_w - pair_gap;
  const double spare = std::max(0.0, room - need_a - need_b);
  const double pair_a_w = room >= need_a + need_b ? need_a + spare / 2 : room / 2;
  const double x_a = x0 + name_w, x_a_end = x_a + pair_a_w;
  const double x_b = x_a_end + pair_gap, x_b_end = box.right_mm() - pad;
  double y = box.y_mm + pad + line * 0.75;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    if (!r.name.empty()) {
      Text t = make_text(st, r.name, {x0, y}, Anchor::BottomLeft, r.bold);
      t.token = r.token;
      c.out.add(Layer::Text, r.role + ":name", t);
    }
    if (!r.la.empty())
      c.out.add(Layer::Text, r.role + ":a", make_text(st, r.la, {x_a, y}, Anchor::BottomLeft));
    if (!r.va.empty())
      c.out.add(Layer::Text, r.role + ":a-value",
                make_text(st, r.va, {x_a_end, y}, Anchor::BottomRight));
    if (!r.lb.empty())
      c.out.add(Layer::Text, r.role + ":b", make_text(st, r.lb, {x_b, y}, Anchor::BottomLeft));
    if (!r.vb.empty())
      c.out.add(Layer::Text, r.role + ":b-value",
                make_text(st, r.vb, {x_b_end, y}, Anchor::BottomRight));
    y += line;
    if (!r.note.empty()) {
      // Under the first pair, or further left where a long name's column would push it out.
      const double note_x = std::max(x0, std::min(x_a, x_b_end - width(r.note)));
      Text t = make_text(st, r.note, {note_x, y}, Anchor::BottomLeft);
      t.token = st.text_secondary;
      c.out.add(Layer::Text, r.note_role, t);
      y += line;
    }
    if (k + 1 == own_rows) {
      // A rule between the own ship's rows and the targets'.
      const double rule_y = y - line + 0.45 * line;
      c.out.add(Layer::FurnitureContent, "data:rule",
                Path{{{box.x_mm + pad, rule_y}, {box.right_mm() - pad, rule_y}},
                     false,
                     stroke(st.border, st.thin_mm),
                     std::nullopt});
      y += 0.3 * line;
    }
  }
}

int data_box_rows(const Decision& decision) {
  int rows = 4;
  for (const TargetAssessment& a : decision.targets) rows += a.considered ? 2 : 3;
  return rows;
}

}  // namespace vochart::chart::detail
