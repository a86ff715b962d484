#include "vochart/chart/composite.hpp"

#include <algorithm>
#include <cmath>

#include "frame_parts.hpp"
#include "vochart/core/check.hpp"

namespace vochart::chart {

DisplayList build_composite(const SimResult& result, std::span<const KeyFrame> frames,
                            const FigurePreset& preset, const KeyFrameOptions& options) {
  VOCHART_CHECK(!frames.empty(), "a composite needs at least one key frame");
  const TextMetrics& metrics = options.metrics ? *options.metrics : default_text_metrics();
  const ChartStyle style = options.style.scaled(preset.scale);
  const double margin = 2.0 * style.gap_mm;
  const double gap = 1.5 * style.gap_mm;
  const int columns = frames.size() == 1 ? 1 : 2;
  const int rows = static_cast<int>((frames.size() + 1) / static_cast<std::size_t>(columns));
  const detail::LegendContent legend_shows = detail::legend_content(result, frames);

  DisplayList out;
  out.width_mm = preset.composite_width_mm;
  out.background_token = style.page;
  out.png_dpi = preset.png_dpi;
  const double legend_h =
      detail::legend_height_mm(out.width_mm - 2 * margin, style, metrics, legend_shows);
  const double panel_w = (out.width_mm - 2 * margin - (columns - 1) * gap) / columns;
  double panel_h = 0.0;
  if (preset.fit_height) {
    const WorldBounds b = encounter_bounds(result);
    const double aspect =
        (b.north_max_m - b.north_min_m) / std::max(1.0, b.east_max_m - b.east_min_m);
    panel_h = panel_w * std::clamp(aspect, 0.6, 1.3);
    out.height_mm = 2 * margin + rows * panel_h + (rows - 1) * gap + gap + legend_h;
  } else {
    out.height_mm = preset.composite_height_mm;
    panel_h = (out.height_mm - 2 * margin - legend_h - gap - (rows - 1) * gap) / rows;
  }
  VOCHART_CHECK(panel_h > 10.0,
                "the page is too small for the panels: " + std::to_string(panel_h) + " mm high");

  // Every panel's inset where it hides nothing; if one panel has no such place, all four give
  // the inset a column, so that the panels keep one view.
  auto draw_panels = [&](InsetPlace place) {
    const PanelContent content{preset.panel_inset, true, place};
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const int col = static_cast<int>(k) % columns;
      const int row = static_cast<int>(k) / columns;
      const RectMm area{margin + col * (panel_w + gap), margin + row * (panel_h + gap), panel_w,
                        panel_h};
      if (!draw_keyframe_panel(out, area, result, frames[k], style, content, metrics,
                               std::string(1, frames[k].label) + "/"))
        return false;
    }
    return true;
  };
  if (!draw_panels(InsetPlace::Free)) {
    out.items.clear();
    draw_panels(InsetPlace::Column);
  }
  const RectMm legend{margin, margin + rows * panel_h + (rows - 1) * gap + gap,
                      out.width_mm - 2 * margin, legend_h};
  detail::draw_legend(out, legend, style, metrics, legend_shows, "");
  out.sort_by_layer();
  return out;
}

}  // namespace vochart::chart
