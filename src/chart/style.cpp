#include "vochart/chart/style.hpp"

#include <algorithm>

#include "vochart/core/errors.hpp"
#include "vochart/core/size.hpp"

namespace vochart::chart {

ChartStyle ChartStyle::scaled(double factor) const {
  ChartStyle s = *this;
  for (double* v : {&s.text_mm, &s.own_ship_mm, &s.target_mm, &s.dangerous_target_mm, &s.hazard_mm,
                    &s.past_dot_mm, &s.thin_mm, &s.medium_mm, &s.bold_mm, &s.beam_line_mm,
                    &s.heading_line_mm, &s.time_mark_mm, &s.time_mark_major_mm, &s.rose_radius_mm,
                    &s.rose_band_mm, &s.margin_mm, &s.gap_mm}) {
    *v *= factor;
  }
  for (auto* pattern : {&s.dash_mm, &s.dot_mm, &s.vector_dash_mm}) {
    for (double& d : *pattern) d *= factor;
  }
  return s;
}

std::vector<std::string> ChartStyle::tokens() const {
  return {page,           sea,        border,      grid,        own,
          own_track,      target,     danger,      neutral,     circle,
          admissible,     mariner,    scale_bar_a, scale_bar_b, text,
          text_secondary, cone_clear, cone_danger, paper};
}

double scale_for_text_pt(double text_pt) { return text_pt / (ChartStyle{}.text_mm * kPointsPerMm); }

FigurePreset figure_preset(std::string_view name, std::string_view option) {
  // Print presets are sized by their text in points, the unit journals state their rule in.
  if (name == "single")
    return {"single", scale_for_text_pt(kMinPrintTextPt), 85.0, 100.0, 85.0, 60.0, false, true,
            kPrintDpi};
  if (name == "double")
    return {"double", scale_for_text_pt(8.0), 175.0, 150.0, 175.0, 75.0, true, true, kPrintDpi};
  if (name == "slide") return {"slide", 1.0, 338.7, 190.5, 338.7, 190.5, true, false, kDefaultDpi};
  if (name.ends_with("mm")) {
    static constexpr SizeRule kFigureSize{"mm", "mm", 40, 2000, 30, 2000, false, "120x90mm"};
    const auto [w, h] = parse_size(name, option, kFigureSize);
    const double scale = std::clamp(w / kKeyFrameWidthMm, scale_for_text_pt(kMinPrintTextPt), 1.0);
    return {std::string(name),
            scale,
            w,
            h,
            w,
            h,
            w >= 120.0,
            false,
            scale < 1.0 ? kPrintDpi : kDefaultDpi};
  }
  throw InputError(std::string(option) + ": unknown size '" + std::string(name) +
                   "' (known: single, double, slide, or WxHmm such as 120x90mm)");
}

}  // namespace vochart::chart
