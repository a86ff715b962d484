#include "vochart/pipeline/figures.hpp"

#include <algorithm>
#include <variant>

#include "vochart/chart/composite.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/chart/plots.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/io/result_writer.hpp"

namespace vochart::pipeline {

namespace {

std::string render_png(const chart::DisplayList& list, const render::RenderOptions& options) {
  return render::render(list, render::ImageFormat::Png, options);
}
std::string render_svg(const chart::DisplayList& list, const render::RenderOptions& options) {
  return render::render(list, render::ImageFormat::Svg, options);
}
std::string render_pdf(const chart::DisplayList& list, const render::RenderOptions& options) {
  return render::render(list, render::ImageFormat::Pdf, options);
}

constexpr FigureFormat kFormats[] = {
    {"png", "png", "image/png", render_png},
    {"svg", "svg", "image/svg+xml", render_svg},
    {"pdf", "pdf", "application/pdf", render_pdf},
};

std::string known_formats() {
  std::string out;
  for (const FigureFormat& f : kFormats) out += (out.empty() ? "" : ", ") + std::string(f.name);
  return out;
}

// Where a key frame draws its chart: the bounds of its "sea" (the whole page without one).
chart::RectMm sea_area(const chart::DisplayList& keyframe) {
  const chart::Item* sea = keyframe.find("sea");
  const auto* path = sea ? std::get_if<chart::Path>(&sea->shape) : nullptr;
  if (!path || path->points.empty()) return keyframe.page();
  double x0 = path->points[0].x_mm, y0 = path->points[0].y_mm, x1 = x0, y1 = y0;
  for (const chart::PointMm& p : path->points) {
    x0 = std::min(x0, p.x_mm);
    y0 = std::min(y0, p.y_mm);
    x1 = std::max(x1, p.x_mm);
    y1 = std::max(y1, p.y_mm);
  }
  return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace

std::span<const FigureFormat> figure_formats() { return kFormats; }

const FigureFormat& figure_format(std::string_view name) {
  for (const FigureFormat& f : kFormats) {
    if (f.name == name) return f;
  }
  throw InputError("--format: unknown format '" + std::string(name) +
                   "' (known: " + known_formats() + ")");
}

std::vector<const FigureFormat*> parse_figure_formats(std::string_view comma_list) {
  std::vector<const FigureFormat*> formats;
  std::size_t start = 0;
  while (start <= comma_list.size()) {
    const std::size_t comma = std::min(comma_list.find(',', start), comma_list.size());
    const FigureFormat* f = &figure_format(comma_list.substr(start, comma - start));
    if (std::find(formats.begin(), formats.end(), f) != formats.end())
      throw InputError("--format: '" + std::string(f->name) + "' is given twice");
    formats.push_back(f);
    start = comma + 1;
  }
  return formats;
}

std::vector<Figure> scenario_figures(const SimResult& result, const std::vector<KeyFrame>& frames,
                                     const chart::FigurePreset& preset) {
  std::vector<Figure> figures;
  figures.reserve(frames.size() + 8);
  for (const KeyFrame& f : frames) {
    figures.push_back({std::string("frame-") + f.label,
                       [&result, f] { return chart::build_keyframe(result, f); }});
  }
  if (!frames.empty()) {
    figures.push_back({"composite", [&result, &frames, preset] {
                         return chart::build_composite(result, frames, preset);
                       }});
  }
  for (chart::PlotKind kind : chart::all_plot_kinds()) {
    figures.push_back(
        {std::string("plot-") + chart::plot_kind_name(kind), [&result, &frames, preset, kind] {
           return chart::build_plot(result, kind, preset, frames);
         }});
  }
  return figures;
}

chart::DisplayList thumbnail_chart(const SimResult& result, const KeyFrame& frame) {
  const chart::ChartStyle style;
  const chart::RectMm chart = sea_area(chart::build_keyframe(result, frame));
  chart::DisplayList list;
  const double edge_mm = chart.x_mm;  // the key frame's own page edge around its chart
  list.width_mm = chart.width_mm + 2 * edge_mm;
  list.height_mm = chart.height_mm + 2 * edge_mm;
  list.background_token = style.page;
  chart::PanelContent content;
  content.inset = false;
  content.grid_labels = false;
  chart::draw_keyframe_panel(list, {edge_mm, edge_mm, chart.width_mm, chart.height_mm}, result,
                             frame, style, content, chart::default_text_metrics());
  list.sort_by_layer();
  return list;
}

std::string thumbnail_png(const SimResult& result, const KeyFrame& frame,
                          const render::RenderOptions& options, int width_px) {
  const chart::DisplayList list = thumbnail_chart(result, frame);
  render::RenderOptions small = options;
  small.dpi = width_px / (list.width_mm / 25.4);
  return render::render(list, render::ImageFormat::Png, small);
}

std::string write_figure(const Figure& figure, const std::filesystem::path& folder,
                         std::span<const FigureFormat* const> formats,
                         const render::RenderOptions& options, const FigureFormat* keep) {
  const chart::DisplayList list = figure.build();
  std::string kept;
  for (const FigureFormat* format : formats) {
    std::string bytes = format->render(list, options);
    io::write_file_atomic(folder / (figure.stem + "." + std::string(format->extension)), bytes);
    if (format == keep) kept = std::move(bytes);
  }
  if (keep && std::find(formats.begin(), formats.end(), keep) == formats.end())
    kept = keep->render(list, options);
  return kept;
}

}  // namespace vochart::pipeline
