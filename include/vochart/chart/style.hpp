#pragma once
// Chart style as data (Mapnik's rule: style is not code): what token each drawn thing uses, line
// widths, dash patterns and symbol sizes in millimetres (docs/chart-conventions.md), and the figure
// presets that scale them. Base sizes are the display sizes of those conventions; a figure preset
// multiplies every text size, symbol size and line width by its `scale` and nothing else does.

#include <string>
#include <string_view>
#include <vector>

namespace vochart::chart {

/// S-52 pen width unit (SW1).
inline constexpr double kPenUnitMm = 0.32;

struct ChartStyle {
  // Sizes at scale 1 (display): millimetres on the output.
  double text_mm = 4.81;             ///< font size; DejaVu Sans caps 0.729 em = 3.51 mm
  double own_ship_mm = 6.0;          ///< outer circle diameter
  double target_mm = 6.0;            ///< triangle height (base 4 mm)
  double dangerous_target_mm = 7.5;  ///< triangle height (base 5 mm)
  double hazard_mm = 4.0;            ///< static-target disc diameter
  double past_dot_mm = 1.2;
  double thin_mm = kPenUnitMm;        ///< SW1
  double medium_mm = 2 * kPenUnitMm;  ///< SW2
  double bold_mm = 3 * kPenUnitMm;
  std::vector<double> dash_mm{3.6, 1.8};
  std::vector<double> dot_mm{0.6, 1.2};
  std::vector<double> vector_dash_mm{1.6, 1.3};  ///< short dashes, gaps about twice the width
  double beam_line_mm = 10.0;
  double heading_line_mm = 40.0;    ///< own heading line, at least past the vector end
  double time_mark_mm = 1.2;        ///< half length of a one-minute cross bar
  double time_mark_major_mm = 2.4;  ///< six-minute bar
  double rose_radius_mm = 18.0;
  double rose_band_mm = 1.8;
  double margin_mm = 6.0;  ///< around the fitted encounter
  double gap_mm = 1.5;     ///< between label and what it names

  // Times, seconds of the world.
  double vector_time_s = 360.0;  ///< own and target vectors (ECDIS: typically 6 min)
  double past_dot_interval_s = 60.0;
  double track_tolerance_mm = 0.05;  ///< polylines thinned to this (below any output's pixel)

  // Tokens (docs/chart-conventions.md "Colours").
  std::string page = "UIBCK";
  std::string sea = "DEPDW";
  std::string border = "UIBDR";
  std::string grid = "CHBLK";
  std::string own = "SHIPS";
  std::string own_track = "PSTRK";
  std::string target = "ARPAT";
  std::string danger = "DNGHL";
  std::string neutral = "CHGRF";
  std::string cone_clear = "CONEC";   ///< figure tokens: S-52 colours chosen per palette to keep
  std::string cone_danger = "CONED";  ///< a contrast on the sea (docs/chart-conventions.md)
  std::string paper = "PAPER";        ///< plots' page: white in day and print
  std::string circle = "CHGRD";
  std::string admissible = "UINFG";
  std::string mariner = "NINFO";
  std::string scale_bar_a = "SCLBR";
  std::string scale_bar_b = "CHGRD";
  std::string text = "UINFD";
  std::string text_secondary = "UINFF";

  /// Every text size, symbol size and line width multiplied by `factor`; times and tokens kept.
  ChartStyle scaled(double factor) const;
  /// Every token the style names.
  std::vector<std::string> tokens() const;
};

/// A figure preset: page sizes for the composite and the plots, and the one scale factor that
/// turns the display sizes into the figure's. Capital height = 3.5 mm × scale.
struct FigurePreset {
  std::string name;
  double scale = 1.0;
  double composite_width_mm = 175.0;
  double composite_height_mm = 150.0;
  double plot_width_mm = 175.0;
  double plot_height_mm = 70.0;
  bool panel_inset = true;  ///< composite panels carry a small velocity inset
  bool fit_height = false;  ///< the composite's height follows the encounter's aspect (journals)
  double png_dpi = 127.0;   ///< default PNG resolution of the composite and plots (print: 300)
};

/// Key frames on their own: a 320 × 240 mm page, the size of a 1600 × 1200 display at
/// 127 DPI (5 px/mm), ECDIS sizes (scale 1).
inline constexpr double kKeyFrameWidthMm = 320.0;
inline constexpr double kKeyFrameHeightMm = 240.0;
inline constexpr double kDefaultDpi = 127.0;
/// PNG resolution of the print presets' figures (journals ask 300 DPI for line art with text).
inline constexpr double kPrintDpi = 300.0;
inline constexpr double kPointsPerMm = 72.0 / 25.4;
/// The smallest text of a print figure, in points (journals ask at least 7 pt).
inline constexpr double kMinPrintTextPt = 7.0;

/// The preset scale that makes the style's text `text_pt` points high (font size).
double scale_for_text_pt(double text_pt);

/// `single` (85 mm journal column, text 7 pt), `double` (175 mm, text 8 pt), both with PNGs at
/// 300 DPI; `slide` (338.7 × 190.5 mm 16:9, scale 1, 127 DPI); or "WxHmm" (e.g. "120x90mm",
/// W 40 to 2000, H 30 to 2000) with scale = W / 320 but never under 7 pt text nor over 1, at
/// 300 DPI when it scales text down (a print figure), else 127. Throws InputError naming
/// `option` for anything else.
FigurePreset figure_preset(std::string_view name, std::string_view option = "--size");

}  // namespace vochart::chart
