#include "vochart/chart/text_metrics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace vochart::chart {

namespace {

// Advance widths in 1/1000 em for code points 32..126, measured from DejaVu Sans 2.37 with
// Cairo at 1000 units, hinting off.
constexpr std::array<std::uint16_t, 95> kBookAscii{
    318, 401, 460, 838, 636, 950, 780, 275, 390, 390, 500, 838, 318, 361,  318, 337, 636, 636, 636,
    636, 636, 636, 636, 636, 636, 636, 337, 337, 838, 838, 838, 531, 1000, 684, 686, 698, 770, 632,
    575, 775, 752, 295, 295, 656, 557, 863, 748, 787, 603, 787, 695, 635,  611, 732, 684, 989, 685,
    611, 685, 390, 337, 390, 838, 500, 500, 613, 635, 550, 635, 615, 352,  635, 634, 278, 278, 579,
    278, 974, 634, 612, 635, 635, 411, 521, 392, 634, 592, 818, 592, 592,  525, 636, 337, 636, 838};
constexpr std::array<std::uint16_t, 95> kBoldAscii{
    348,  456, 521, 838, 696, 1002, 872, 306,  457, 457, 523, 838, 380, 415,  380, 365,
    696,  696, 696, 696, 696, 696,  696, 696,  696, 696, 400, 400, 838, 838,  838, 580,
    1000, 774, 762, 734, 830, 683,  683, 821,  837, 372, 372, 775, 637, 995,  837, 850,
    733,  850, 770, 720, 682, 812,  774, 1103, 771, 724, 725, 457, 365, 457,  838, 500,
    500,  675, 716, 593, 716, 678,  435, 716,  712, 343, 343, 665, 343, 1042, 712, 687,
    716,  716, 493, 595, 478, 712,  652, 924,  645, 652, 582, 712, 365, 712,  838};

struct Wide {
  char32_t code;
  std::uint16_t book;
  std::uint16_t bold;
};
constexpr std::array<Wide, 10> kSymbols{{{U'°', 500, 500},
                                         {U'ψ', 660, 794},
                                         {U'δ', 612, 687},
                                         {U'−', 838, 838},
                                         {U'·', 318, 380},
                                         {U'×', 838, 838},
                                         {U'Δ', 684, 774},
                                         {U'…', 1000, 1000},
                                         {U'–', 500, 500},
                                         {U'′', 275, 306}}};

// Decodes one UTF-8 sequence at `i`, advancing it; malformed bytes count as one character.
char32_t next_code_point(std::string_view s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char b0 = byte(i);
  int extra = b0 >= 0xF0 ? 3 : b0 >= 0xE0 ? 2 : b0 >= 0xC0 ? 1 : 0;
  if (extra > 0 && i + static_cast<std::size_t>(extra) >= s.size()) extra = 0;
  char32_t cp = extra == 0 ? b0 : static_cast<char32_t>(b0 & (0x3F >> extra));
  for (int k = 1; k <= extra; ++k) cp = (cp << 6) | (byte(i + static_cast<std::size_t>(k)) & 0x3F);
  i += static_cast<std::size_t>(extra) + 1;
  return cp;
}

}  // namespace

double DejaVuSansMetrics::width_mm(std::string_view utf8, double size_mm, bool bold) const {
  double units = 0.0;
  for (std::size_t i = 0; i < utf8.size();) {
    const char32_t cp = next_code_point(utf8, i);
    if (cp >= 32 && cp < 127) {
      units += (bold ? kBoldAscii : kBookAscii)[cp - 32];
      continue;
    }
    const auto it =
        std::find_if(kSymbols.begin(), kSymbols.end(), [&](const Wide& w) { return w.code == cp; });
    units += it == kSymbols.end() ? 600.0 : (bold ? it->bold : it->book);
  }
  return units / 1000.0 * size_mm;
}

const TextMetrics& default_text_metrics() {
  static const DejaVuSansMetrics metrics;
  return metrics;
}

PointMm text_origin(const Text& text, double width_mm) {
  const double cap = kCapHeightEm * text.size_mm;
  double x = text.anchor.x_mm;
  double y = text.anchor.y_mm;
  switch (text.align) {
    case Anchor::Top:
    case Anchor::Centre:
    case Anchor::Bottom:
      x -= width_mm / 2;
      break;
    case Anchor::TopRight:
    case Anchor::Right:
    case Anchor::BottomRight:
      x -= width_mm;
      break;
    default:
      break;
  }
  switch (text.align) {
    case Anchor::TopLeft:
    case Anchor::Top:
    case Anchor::TopRight:
      y += cap;
      break;
    case Anchor::Left:
    case Anchor::Centre:
    case Anchor::Right:
      y += cap / 2;
      break;
    default:
      break;
  }
  return {x, y};
}

std::string fitted_text(const TextMetrics& metrics, const std::string& text, double size_mm,
                        bool bold, double room_mm) {
  if (metrics.width_mm(text, size_mm, bold) <= room_mm) return text;
  // Widths grow with the prefix: a binary search over the characters' starts (a name of
  // thousands of characters would take a width per character cut).
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) starts.push_back(i);
  }
  const auto fits = [&](std::size_t chars) {
    return metrics.width_mm(text.substr(0, starts[chars]) + "…", size_mm, bold) <= room_mm;
  };
  std::size_t lo = 0, hi = starts.size() - 1;  // the whole text does not fit
  while (lo < hi) {
    const std::size_t mid = (lo + hi + 1) / 2;
    if (fits(mid))
      lo = mid;
    else
      hi = mid - 1;
  }
  return text.substr(0, starts[lo]) + "…";
}

RectMm text_box(const Text& text, const TextMetrics& metrics) {
  const double w = metrics.width_mm(text.text, text.size_mm, text.bold);
  const PointMm o = text_origin(text, w);
  RectMm box{o.x_mm, o.y_mm - kAscentEm * text.size_mm, w, (kAscentEm + kDescentEm) * text.size_mm};
  return text.backing ? box.inflated(0.15 * text.size_mm) : box;
}

namespace {

double half_width(const std::optional<StrokeStyle>& s) { return s ? s->width_mm / 2 : 0.0; }

RectMm arc_bounds(const Arc& arc) {
  std::vector<PointMm> pts;
  const int n = std::max(2, static_cast<int>(std::ceil(arc.sweep_deg / 5.0)) + 1);
  for (int k = 0; k < n; ++k) {
    const double c = arc.from_deg + arc.sweep_deg * k / (n - 1);
    pts.push_back(offset(arc.centre, page_direction(c), arc.radius_mm));
  }
  if (arc.sector) pts.push_back(arc.centre);
  // Sampling every 5° under-reaches the true extreme by at most r·(1 − cos 2.5°) < 0.1 % of r.
  return points_bounds(pts, half_width(arc.stroke) + arc.radius_mm * 1e-3);
}

}  // namespace

RectMm shape_bounds(const Shape& shape, const TextMetrics& metrics) {
  if (const auto* path = std::get_if<Path>(&shape))
    return points_bounds(path->points, half_width(path->stroke));
  if (const auto* arc = std::get_if<Arc>(&shape)) return arc_bounds(*arc);
  if (const auto* text = std::get_if<Text>(&shape)) return text_box(*text, metrics);
  RectMm box;
  for (const Shape& part : expand_symbol(std::get<Symbol>(shape)))
    box = box.united(shape_bounds(part, metrics));
  return box;
}

}  // namespace vochart::chart
