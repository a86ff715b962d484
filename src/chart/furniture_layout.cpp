// Where a chart's furniture goes: the north arrow, scale bar and panel label each in a corner of
// the chart that no ship symbol, course rose or safety circle of the figure's frames reaches
// (docs/chart-conventions.md "Furniture"). The usual corners (arrow top left, scale bar bottom
// left, panel label top right) win whenever they are free.
#include <algorithm>
#include <array>
#include <limits>

#include "frame_parts.hpp"
#include "vochart/core/time_text.hpp"

namespace vochart::chart::detail {

namespace {

bool is_left(Corner c) { return c == Corner::TopLeft || c == Corner::BottomLeft; }
bool is_top(Corner c) { return c == Corner::TopLeft || c == Corner::TopRight; }

// The top-left corner of a w × h box set `edge` in from the chart's corner.
PointMm box_origin(const RectMm& a, Corner c, double edge, double w, double h) {
  return {is_left(c) ? a.x_mm + edge : a.right_mm() - edge - w,
          is_top(c) ? a.y_mm + edge : a.bottom_mm() - edge - h};
}

RectMm pieces_box(const std::vector<FurniturePiece>& pieces, const TextMetrics& metrics) {
  RectMm box = shape_bounds(pieces.front().shape, metrics);
  for (const FurniturePiece& p : pieces) box = box.united(shape_bounds(p.shape, metrics));
  return box;
}

Text furniture_text(const ChartStyle& st, std::string s, bool bold) {
  Text t;
  t.text = std::move(s);
  t.size_mm = st.text_mm;
  t.bold = bold;
  t.token = st.text;
  return t;
}

// Each item's preferred corners, best first: the arrow and the panel label at the top, the
// scale bar at the bottom, as on most charts.
constexpr std::array<Corner, 4> kNorthOrder{Corner::TopLeft, Corner::TopRight, Corner::BottomLeft,
                                            Corner::BottomRight};
constexpr std::array<Corner, 4> kScaleOrder{Corner::BottomLeft, Corner::BottomRight,
                                            Corner::TopLeft, Corner::TopRight};
constexpr std::array<Corner, 4> kLabelOrder{Corner::TopRight, Corner::TopLeft, Corner::BottomRight,
                                            Corner::BottomLeft};

}  // namespace

double furniture_edge_mm(const ChartStyle& st) {
  return 3.0 * std::max(st.text_mm / ChartStyle{}.text_mm, 0.5);
}

FurnitureItem north_arrow_at(const RectMm& a, const ChartStyle& st, const TextMetrics& metrics,
                             Corner corner) {
  // A filled half-arrow and "N" under it, so it reads at any size.
  const double len = 2.6 * st.text_mm;
  const double half = 0.28 * len;
  Text n = furniture_text(st, "N", true);
  const double n_h = text_box(n, metrics).height_mm;
  const PointMm o = box_origin(a, corner, furniture_edge_mm(st), 0.9 * len, len + st.gap_mm + n_h);
  const PointMm tip{o.x_mm + 0.45 * len, o.y_mm};
  const PointMm base{tip.x_mm, tip.y_mm + len};
  FurnitureItem out;
  out.pieces.push_back({Layer::Furniture, "north-arrow",
                        Path{{tip,
                              {tip.x_mm + half, base.y_mm},
                              {tip.x_mm, base.y_mm - 0.3 * len},
                              {tip.x_mm - half, base.y_mm}},
                             true,
                             StrokeStyle{st.text, st.thin_mm, {}, 1.0},
                             FillStyle{st.text, 1.0}}});
  n.anchor = {tip.x_mm, base.y_mm + st.gap_mm};
  n.align = Anchor::Top;
  out.pieces.push_back({Layer::Text, "north-arrow:label", n});
  out.blocks.push_back({tip.x_mm - half - 0.5, tip.y_mm - 0.5, 2 * half + 1.0, len + 1.0});
  out.box = pieces_box(out.pieces, metrics);
  return out;
}

FurnitureItem scale_bar_at(const RectMm& a, const ChartStyle& st, const Viewport& view,
                           const TextMetrics& metrics, Corner corner) {
  // A round length near kScaleBarMm (scaled with the text), its length written above it.
  const ScaleBar bar =
      scale_bar_for(view.mm_per_m(), st.text_mm / ChartStyle{}.text_mm, 0.4 * a.width_mm);
  const double seg_mm = bar.length_mm / bar.segments;
  const double bar_h = 1.6 * st.thin_mm / kPenUnitMm;
  Text s = furniture_text(st, bar.label, false);
  s.token = st.text_secondary;
  const RectMm text = text_box(s, metrics);
  const double w = std::max(bar.length_mm, text.width_mm);
  const PointMm o =
      box_origin(a, corner, furniture_edge_mm(st), w, text.height_mm + st.gap_mm + bar_h);
  const double x0 = is_left(corner) ? o.x_mm : o.x_mm + w - bar.length_mm;
  const double y0 = o.y_mm + text.height_mm + st.gap_mm;
  FurnitureItem out;
  for (int k = 0; k < bar.segments; ++k) {
    const double x = x0 + k * seg_mm;
    out.pieces.push_back(
        {Layer::Furniture, "scale-bar",
         Path{{{x, y0}, {x + seg_mm, y0}, {x + seg_mm, y0 + bar_h}, {x, y0 + bar_h}},
              true,
              StrokeStyle{st.scale_bar_b, st.thin_mm * 0.5, {}, 1.0},
              FillStyle{k % 2 == 0 ? st.scale_bar_a : st.scale_bar_b, 1.0}}});
  }
  // The length over the bar's start, or over its end when the bar is in a right-hand corner.
  s.anchor = {is_left(corner) ? x0 : x0 + bar.length_mm, y0 - st.gap_mm};
  s.align = is_left(corner) ? Anchor::BottomLeft : Anchor::BottomRight;
  out.pieces.push_back({Layer::Text, "scale-bar:label", s});
  out.blocks.push_back({x0, y0, bar.length_mm, bar_h});
  out.box = pieces_box(out.pieces, metrics);
  return out;
}

FurnitureItem panel_label_at(const RectMm& a, const ChartStyle& st, const TextMetrics& metrics,
                             const std::string& label, Corner corner) {
  const double edge = furniture_edge_mm(st);
  Text t = furniture_text(st, label, true);
  t.anchor = {is_left(corner) ? a.x_mm + edge : a.right_mm() - edge,
              is_top(corner) ? a.y_mm + edge : a.bottom_mm() - edge};
  t.align = is_top(corner) ? (is_left(corner) ? Anchor::TopLeft : Anchor::TopRight)
                           : (is_left(corner) ? Anchor::BottomLeft : Anchor::BottomRight);
  t.backing = FillStyle{st.page, 0.85};
  FurnitureItem out;
  out.pieces.push_back({Layer::Text, "panel-label", t});
  out.box = pieces_box(out.pieces, metrics);
  return out;
}

std::string panel_label_text(const KeyFrame& frame, double t_s) {
  // As short as a journal's panel letter and time can be: "(b) 1 min 58 s".
  const std::string time = compact_time_text(t_s);
  return frame.label == '\0' ? "t = " + time : std::string("(") + frame.label + ") " + time;
}

std::vector<RectMm> symbol_boxes(const SimResult& result, std::size_t instant, const Viewport& view,
                                 const ChartStyle& st) {
  const RectMm& area = view.area();
  const Instant& in = result.instants.at(instant);
  std::vector<RectMm> out;
  auto add = [&](PointMm c, double r_mm) {
    const RectMm box{c.x_mm - r_mm, c.y_mm - r_mm, 2 * r_mm, 2 * r_mm};
    if (box.intersects(area)) out.push_back(box);
  };
  // The rose with its band, ticks and the ψd wedge; the own ship inside it.
  const double rose_mm =
      st.rose_radius_mm + st.rose_band_mm / 2 + 3.4 * st.time_mark_mm + st.medium_mm;
  const PointMm own = view.to_page({in.own.x_m, in.own.y_m});
  add(own, std::max(rose_mm, st.own_ship_mm / 2 + st.medium_mm));
  for (std::size_t i = 0; i < in.targets.size(); ++i) {
    const TargetSpec& spec = result.scenario.targets[i];
    const PointMm at = view.to_page(in.targets[i].position_m);
    add(at, spec.radius_m * view.mm_per_m() + st.medium_mm);  // the safety circle
    if (!area.contains(at)) continue;                         // no symbol off the chart
    // A triangle's base corners are 0.6 of its height from its centre.
    add(at, spec.is_static ? st.hazard_mm / 2 + st.bold_mm
                           : 0.6 * std::max(st.target_mm, st.dangerous_target_mm) + st.bold_mm);
  }
  return out;
}

CornerChoice furniture_corners(const SimResult& result, std::span<const KeyFrame> frames,
                               const Viewport& view, const ChartStyle& st,
                               const TextMetrics& metrics) {
  const RectMm& a = view.area();
  std::vector<RectMm> symbols;
  for (const KeyFrame& f : frames) {
    const std::vector<RectMm> boxes = symbol_boxes(result, f.instant, view, st);
    symbols.insert(symbols.end(), boxes.begin(), boxes.end());
  }
  auto hits = [&](const RectMm& box) {
    int n = 0;
    for (const RectMm& s : symbols) n += s.intersects(box) ? 1 : 0;
    return n;
  };
  // Per corner: the symbols under each item there (the panel label at its widest frame).
  std::array<int, 4> north_hits{}, scale_hits{}, label_hits{};
  std::array<RectMm, 4> north_box{}, scale_box{}, label_box{};
  for (int k = 0; k < 4; ++k) {
    const auto corner = static_cast<Corner>(k);
    north_box[k] = north_arrow_at(a, st, metrics, corner).box;
    scale_box[k] = scale_bar_at(a, st, view, metrics, corner).box;
    for (const KeyFrame& f : frames) {
      const std::string text = panel_label_text(f, result.instants.at(f.instant).t_s);
      label_box[k] = label_box[k].united(panel_label_at(a, st, metrics, text, corner).box);
    }
    north_hits[k] = hits(north_box[k]);
    scale_hits[k] = hits(scale_box[k]);
    label_hits[k] = hits(label_box[k]);
  }
  // The assignment hiding the fewest symbols, then the one nearest the preferred corners.
  CornerChoice best;
  best.symbols_hidden = std::numeric_limits<int>::max();
  int best_rank = std::numeric_limits<int>::max();
  for (int ni = 0; ni < 4; ++ni) {
    for (int si = 0; si < 4; ++si) {
      for (int li = 0; li < 4; ++li) {
        const auto n = static_cast<int>(kNorthOrder[ni]);
        const auto s = static_cast<int>(kScaleOrder[si]);
        const auto l = static_cast<int>(kLabelOrder[li]);
        if (n == s || n == l || s == l) continue;
        const double gap = st.gap_mm;
        if (north_box[n].inflated(gap).intersects(scale_box[s]) ||
            north_box[n].inflated(gap).intersects(label_box[l]) ||
            scale_box[s].inflated(gap).intersects(label_box[l]))
          continue;
        const int hidden = north_hits[n] + scale_hits[s] + label_hits[l];
        const int rank = ni + si + li;
        if (hidden < best.symbols_hidden || (hidden == best.symbols_hidden && rank < best_rank)) {
          best = {{static_cast<Corner>(n), static_cast<Corner>(s), static_cast<Corner>(l)}, hidden};
          best_rank = rank;
        }
      }
    }
  }
  if (best.symbols_hidden == std::numeric_limits<int>::max()) {
    // A chart too small for three corners apart: the usual ones.
    const FurnitureCorners usual;
    best = {usual, north_hits[static_cast<int>(usual.north)] +
                       scale_hits[static_cast<int>(usual.scale)] +
                       label_hits[static_cast<int>(usual.label)]};
  }
  return best;
}

}  // namespace vochart::chart::detail
