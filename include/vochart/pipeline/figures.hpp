#pragma once
// The figures of a run (key frames, composite, plots) and the formats they are written in. A
// figure's display list is built once and rendered in every format asked for; a format is one
// entry of the registry (figure_formats()).

#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vochart/chart/display_list.hpp"
#include "vochart/chart/style.hpp"
#include "vochart/render/cairo_render.hpp"
#include "vochart/sim/result.hpp"

namespace vochart::pipeline {

/// An output format of figures.
struct FigureFormat {
  std::string_view name;       ///< as `--format` names it: png, svg, pdf
  std::string_view extension;  ///< file name extension, without the dot
  std::string_view mime;       ///< for data URIs in reports
  std::string (*render)(const chart::DisplayList& list, const render::RenderOptions& options);
};

/// Every format, in a stable order (PNG, SVG, PDF).
std::span<const FigureFormat> figure_formats();
/// The format of that name; InputError naming the known ones otherwise.
const FigureFormat& figure_format(std::string_view name);
/// "png,svg" → those formats, in the order given; InputError for an unknown or repeated one.
std::vector<const FigureFormat*> parse_figure_formats(std::string_view comma_list);

/// A figure of a run, built on demand.
struct Figure {
  std::string stem;  ///< file stem: frame-a, composite, plot-course, …
  std::function<chart::DisplayList()> build;
};

/// frame-<label> for each key frame, composite (when there are frames), plot-<kind> for each
/// plot. The result and frames must outlive the figures.
std::vector<Figure> scenario_figures(const SimResult& result, const std::vector<KeyFrame>& frames,
                                     const chart::FigurePreset& preset);

/// A batch index's thumbnail of key frame `frame`: the key frame's chart alone (the same area,
/// view and symbols as frame-<label>, without the sidebar's inset, data box and legend and
/// without the border labels, which a thumbnail cannot show; docs/reports.md "Thumbnails").
chart::DisplayList thumbnail_chart(const SimResult& result, const KeyFrame& frame);
/// thumbnail_chart as PNG, `width_px` wide.
std::string thumbnail_png(const SimResult& result, const KeyFrame& frame,
                          const render::RenderOptions& options, int width_px);

/// Builds the figure once and writes folder/<stem>.<ext> in every format; returns the bytes of
/// the format `keep` when it is given (rendered once more when it is not among `formats`).
std::string write_figure(const Figure& figure, const std::filesystem::path& folder,
                         std::span<const FigureFormat* const> formats,
                         const render::RenderOptions& options, const FigureFormat* keep = nullptr);

}  // namespace vochart::pipeline
