#include "vochart/chart/composite.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "frame_parts.hpp"
#include "vochart/core/check.hpp"

namespace vochart::chart {

namespace {

// Where a composite's panels and legend go (docs/chart-conventions.md "Composite"): one panel
// alone, else two columns in reading order. An odd number of panels (three: a 2 × 2 grid) gives
// the last row's free cell to the legend when it fits there, else centres the last panel under
// the others; no cell is left empty.
struct CompositeLayout {
  std::vector<RectMm> panels;
  RectMm legend;
  double height_mm = 0.0;
};

CompositeLayout composite_layout(std::size_t n, const FigurePreset& preset, const ChartStyle& style,
                                 double aspect, const TextMetrics& metrics,
                                 const detail::LegendContent& legend_shows) {
  const double width_mm = preset.composite_width_mm;
  const double margin = 2.0 * style.gap_mm;
  const double gap = 1.5 * style.gap_mm;
  const int columns = n == 1 ? 1 : 2;
  const int rows = static_cast<int>((n + 1) / static_cast<std::size_t>(columns));
  const double panel_w = (width_mm - 2 * margin - (columns - 1) * gap) / columns;
  const double strip_w = width_mm - 2 * margin;
  const double strip_h = detail::legend_height_mm(strip_w, style, metrics, legend_shows);
  const double cell_legend_h = detail::legend_height_mm(panel_w, style, metrics, legend_shows);
  // The panel height with the legend as a strip under the panels, and with it in a cell.
  const auto panel_height = [&](bool legend_in_cell) {
    if (preset.fit_height) return panel_w * std::clamp(aspect, 0.6, 1.3);
    const double below = legend_in_cell ? 0.0 : strip_h + gap;
    return (preset.composite_height_mm - 2 * margin - below - (rows - 1) * gap) / rows;
  };
  const bool odd = n > 1 && n % 2 == 1;
  const bool legend_in_cell = odd && cell_legend_h <= panel_height(true);
  const double panel_h = panel_height(legend_in_cell);
  VOCHART_CHECK(panel_h > 10.0,
                "the page is too small for the panels: " + std::to_string(panel_h) + " mm high");

  CompositeLayout out;
  const auto cell = [&](int col, int row) {
    return RectMm{margin + col * (panel_w + gap), margin + row * (panel_h + gap), panel_w, panel_h};
  };
  for (std::size_t k = 0; k < n; ++k)
    out.panels.push_back(cell(static_cast<int>(k) % columns, static_cast<int>(k) / columns));
  const double panels_bottom = margin + rows * panel_h + (rows - 1) * gap;
  if (legend_in_cell) {
    out.legend = cell(1, rows - 1);
    out.legend.height_mm = cell_legend_h;
    out.height_mm = preset.fit_height ? panels_bottom + margin : preset.composite_height_mm;
    return out;
  }
  if (odd) out.panels.back().x_mm = (width_mm - panel_w) / 2;  // centred under the others
  out.legend = {margin, panels_bottom + gap, strip_w, strip_h};
  out.height_mm = preset.fit_height ? out.legend.bottom_mm() + margin : preset.composite_height_mm;
  return out;
}

}  // namespace

DisplayList build_composite(const SimResult& result, std::span<const KeyFrame> frames,
                            const FigurePreset& preset, const KeyFrameOptions& options) {
  VOCHART_CHECK(!frames.empty(), "a composite needs at least one key frame");
  const TextMetrics& metrics = options.metrics ? *options.metrics : default_text_metrics();
  const ChartStyle style = options.style.scaled(preset.scale);
  const detail::LegendContent legend_shows = detail::legend_content(result, frames);
  const WorldBounds b = encounter_bounds(result);
  const double aspect =
      (b.north_max_m - b.north_min_m) / std::max(1.0, b.east_max_m - b.east_min_m);
  const CompositeLayout layout =
      composite_layout(frames.size(), preset, style, aspect, metrics, legend_shows);

  DisplayList out;
  out.width_mm = preset.composite_width_mm;
  out.height_mm = layout.height_mm;
  out.background_token = style.page;
  out.png_dpi = preset.png_dpi;

  // Every panel's inset where it hides nothing; if one panel has no such place, all of them give
  // the inset a column, so that the panels keep one view.
  auto draw_panels = [&](InsetPlace place) {
    const PanelContent content{preset.panel_inset, true, place};
    for (std::size_t k = 0; k < frames.size(); ++k) {
      if (!draw_keyframe_panel(out, layout.panels[k], result, frames[k], style, content, metrics,
                               std::string(1, frames[k].label) + "/"))
        return false;
    }
    return true;
  };
  if (!draw_panels(InsetPlace::Free)) {
    out.items.clear();
    draw_panels(InsetPlace::Column);
  }
  detail::draw_legend(out, layout.legend, style, metrics, legend_shows, "");
  out.sort_by_layer();
  return out;
}

}  // namespace vochart::chart
