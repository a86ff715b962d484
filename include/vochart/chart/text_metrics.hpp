#pragma once
// Text sizes for layout without a backend. The chart builders place labels from these boxes,
// and the legibility tests check the same boxes, so what is measured is what is laid out.
// The default metrics are DejaVu Sans' advance widths (the one font the charts use, installed by
// scripts/setup.sh), unhinted; a backend may supply its own measurement through the interface.

#include <string>
#include <string_view>

#include "vochart/chart/display_list.hpp"

namespace vochart::chart {

/// Vertical font metrics in em (DejaVu Sans).
inline constexpr double kCapHeightEm = 0.729;
inline constexpr double kAscentEm = 0.76;  ///< tallest lower-case ascender used for boxes
inline constexpr double kDescentEm = 0.236;

class TextMetrics {
 public:
  virtual ~TextMetrics() = default;
  /// Advance width in millimetres of `utf8` at font size `size_mm`.
  virtual double width_mm(std::string_view utf8, double size_mm, bool bold) const = 0;
};

/// DejaVu Sans (Book and Bold) advance widths for ASCII and the symbols the charts use
/// (° ψ δ − · × Δ …), other characters as 0.6 em.
class DejaVuSansMetrics final : public TextMetrics {
 public:
  double width_mm(std::string_view utf8, double size_mm, bool bold) const override;
};

/// The metrics the builders use unless told otherwise.
const TextMetrics& default_text_metrics();

/// `text` at most `room_mm` wide: itself when it fits, else its longest prefix of whole UTF-8
/// characters that fits with "…" after it.
std::string fitted_text(const TextMetrics& metrics, const std::string& text, double size_mm,
                        bool bold, double room_mm);

/// The box a text occupies on the page: from ascender to descender, advance width wide, placed by
/// its anchor; with a backing, the padded backing box.
RectMm text_box(const Text& text, const TextMetrics& metrics);

/// Where the baseline starts for a text of `width_mm`, given its anchor.
PointMm text_origin(const Text& text, double width_mm);

/// The bounding box of a shape on the page, strokes included (half the width outside).
RectMm shape_bounds(const Shape& shape, const TextMetrics& metrics);

}  // namespace vochart::chart
