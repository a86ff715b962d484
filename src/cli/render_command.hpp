#pragma once
// `vochart render`: key frames, the composite figure and the time-series plots as PNG/SVG/PDF,
// and the 3D space-time view.

#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>

#include "options.hpp"

namespace vochart::cli {

struct RenderCommandOptions {
  InputOptions inputs;
  std::filesystem::path output_dir = "output";
  std::string frames = "auto";  ///< "auto" (the run's key frames) or "T1,T2,..." seconds
  std::string formats = "png,svg,pdf";
  std::string palette = "day";
  /// PNG; unset: key frames at 127 DPI (1600 × 1200 px), the composite and plots at their
  /// preset's (300 for single, double and print-sized WxHmm).
  std::optional<double> dpi;
  std::string size = "double";           ///< composite and plots: single, double, slide, WxHmm
  std::string png_compression = "fast";  ///< fast or max
  bool spacetime = false;                ///< also write spacetime.png (the 3D view)
  std::string spacetime_size = "1600x1200";
  std::optional<double> azimuth_deg;  ///< camera bearing; default: astern of the own ship
  double elevation_deg = 24.0;
};

CLI::App* add_render_subcommand(CLI::App& app, RenderCommandOptions& options);
/// One line per scenario on stdout. Every option is checked before anything runs.
int run_render(const RenderCommandOptions& options);

}  // namespace vochart::cli
