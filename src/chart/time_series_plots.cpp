// The run's time series as PlotSpecs: what each plot shows, from the recorded instants.
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <limits>

#include "vochart/chart/plots.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/core/check.hpp"
#include "vochart/core/units.hpp"

namespace vochart::chart {

namespace {

constexpr std::array<PlotKind, 5> kKinds{PlotKind::Course, PlotKind::Rudder, PlotKind::Range,
                                         PlotKind::Dcpa, PlotKind::Tcpa};

// Targets differ by hue and by dash, so that a greyscale print keeps them apart. Past four
// targets the hues come round again with another dash each, so that up to sixteen targets
// never share a look.
struct SeriesLook {
  const char* token;
  std::vector<double> dash_mm;
};
constexpr std::size_t kLooks = 4;
SeriesLook target_look(std::size_t i) {
  static const std::array<const char*, kLooks> tokens{"ARPAT", "RESBL", "UINFM", "CHBRN"};
  static const std::array<std::vector<double>, kLooks> dashes{
      {{}, {3.6, 1.8}, {0.6, 1.2}, {6.0, 1.5, 0.6, 1.5}}};
  return {tokens[i % kLooks], dashes[(i + i / kLooks) % kLooks]};
}

std::size_t stride_of(const SimResult& r) {
  return std::max<std::size_t>(
      1, static_cast<std::size_t>(std::lround(1.0 / r.scenario.control_period_s)));
}

template <typename Value>
PlotSeries sample(const SimResult& r, std::string label, std::string token,
                  std::vector<double> dash, const Value& value) {
  PlotSeries s{std::move(label), std::move(token), std::move(dash), {}, {}};
  const std::size_t stride = stride_of(r);
  for (std::size_t k = 0; k < r.instants.size(); k += stride) {
    s.t_s.push_back(r.instants[k].t_s);
    s.value.push_back(value(r.instants[k]));
  }
  return s;
}

PlotSpec course_spec(const SimResult& r) {
  PlotSpec spec;
  spec.y_label = "ψ, ψd (°)";
  spec.y_unit = "°";
  spec.courses = true;
  // Unwrapped, so that a turn through north stays a continuous line; ticks print 000…359.
  double previous = r.instants.front().own.course_deg;
  std::vector<double> unwrapped;
  const std::size_t stride = stride_of(r);
  for (std::size_t k = 0; k < r.instants.size(); k += stride) {
    previous += wrap_180(r.instants[k].own.course_deg - previous);
    unwrapped.push_back(previous);
  }
  std::size_t n = 0;
  PlotSeries psi = sample(r, "ψ", "SHIPS", {}, [&](const Instant&) { return unwrapped[n++]; });
  std::size_t m = 0;
  PlotSeries psi_d = sample(r, "ψd", "NINFO", {3.6, 1.8}, [&](const Instant& in) {
    return unwrapped[m++] + wrap_180(in.decision.demanded_course_deg - in.own.course_deg);
  });
  spec.series = {std::move(psi), std::move(psi_d)};
  return spec;
}

PlotSpec rudder_spec(const SimResult& r) {
  PlotSpec spec;
  spec.y_label = "δ (°), + starboard";
  spec.y_unit = "°";
  spec.series = {sample(r, "δ", "SHIPS", {}, [](const Instant& in) { return in.own.rudder_deg; }),
                 sample(r, "δd", "NINFO", {3.6, 1.8},
                        [](const Instant& in) { return in.demanded_rudder_deg; })};
  return spec;
}

PlotSpec range_like_spec(const SimResult& r, PlotKind kind) {
  PlotSpec spec;
  // NM, as the data box of the charts writes RNG and CPA.
  spec.y_label = kind == PlotKind::Range ? "RNG (NM)" : "DCPA (NM)";
  spec.y_unit = "NM";
  spec.y_min_limit = 0.0;
  for (std::size_t i = 0; i < r.scenario.targets.size(); ++i) {
    const SeriesLook look = target_look(i);
    spec.series.push_back(
        sample(r, r.scenario.targets[i].name, look.token, look.dash_mm, [&](const Instant& in) {
          const TargetAssessment& a = in.decision.targets[i];
          return m_to_nm(kind == PlotKind::Range ? a.range_m : a.cpa.dcpa_m);
        }));
    const TargetOutcome& o = r.outcomes[i];
    if (kind == PlotKind::Range && o.cpa_time_s && o.cpa_distance_m) {
      // A hue that more than one target wears does not say whose CPA it is: the name does.
      const bool shared_hue = r.scenario.targets.size() > kLooks;
      spec.markers.push_back(
          {*o.cpa_time_s, m_to_nm(*o.cpa_distance_m),
           fmt::format("{}CPA {:.2f} NM", shared_hue ? r.scenario.targets[i].name + " " : "",
                       m_to_nm(*o.cpa_distance_m)),
           look.token});
    }
  }
  // The R line (one per distinct radius).
  std::vector<double> radii;
  for (const TargetSpec& t : r.scenario.targets) {
    if (std::find(radii.begin(), radii.end(), t.radius_m) == radii.end())
      radii.push_back(t.radius_m);
  }
  for (double radius : radii)
    spec.levels.push_back(
        {m_to_nm(radius), fmt::format("R = {:.2f} NM", m_to_nm(radius)), "DNGHL"});
  return spec;
}

PlotSpec tcpa_spec(const SimResult& r) {
  PlotSpec spec;
  // Minutes, as the data box of the charts writes TCPA.
  spec.y_label = "TCPA (min)";
  spec.y_unit = "min";
  // TCPA runs away when the relative speed is small; the range is capped, lines are clipped
  // (and the plot says so at the axis).
  spec.y_min_limit = -5.0;
  spec.y_max_limit = 15.0;
  for (std::size_t i = 0; i < r.scenario.targets.size(); ++i) {
    const SeriesLook look = target_look(i);
    spec.series.push_back(
        sample(r, r.scenario.targets[i].name, look.token, look.dash_mm, [&](const Instant& in) {
          const ClosestApproach& c = in.decision.targets[i].cpa;
          return c.defined ? c.tcpa_s / 60.0 : std::numeric_limits<double>::quiet_NaN();
        }));
  }
  spec.levels.push_back({0.0, "CPA", "CHGRD"});
  return spec;
}

PlotSpec plot_spec(const SimResult& result, PlotKind kind) {
  switch (kind) {
    case PlotKind::Course:
      return course_spec(result);
    case PlotKind::Rudder:
      return rudder_spec(result);
    case PlotKind::Range:
    case PlotKind::Dcpa:
      return range_like_spec(result, kind);
    case PlotKind::Tcpa:
      break;
  }
  return tcpa_spec(result);
}

}  // namespace

std::span<const PlotKind> all_plot_kinds() { return kKinds; }

const char* plot_kind_name(PlotKind kind) {
  switch (kind) {
    case PlotKind::Course:
      return "course";
    case PlotKind::Rudder:
      return "rudder";
    case PlotKind::Range:
      return "range";
    case PlotKind::Dcpa:
      return "dcpa";
    case PlotKind::Tcpa:
      return "tcpa";
  }
  return "unknown";
}

DisplayList build_plot(const SimResult& result, PlotKind kind, const FigurePreset& preset,
                       std::span<const KeyFrame> frames, const ChartStyle& base_style,
                       const TextMetrics* metrics) {
  VOCHART_CHECK(!result.instants.empty(), "a plot needs a run with instants");
  const ChartStyle style = base_style.scaled(preset.scale);
  const TextMetrics& m = metrics ? *metrics : default_text_metrics();
  PlotSpec spec;
  double tick_column_mm = 0.0;
  for (PlotKind k : kKinds) {
    PlotSpec s = plot_spec(result, k);
    tick_column_mm = std::max(tick_column_mm, y_tick_width_mm(s, style, m));
    if (k == kind) spec = std::move(s);
  }
  for (const KeyFrame& f : frames) spec.keyframes.emplace_back(f.t_s, f.label);
  DisplayList out =
      draw_plot(spec, preset.plot_width_mm, preset.plot_height_mm, style, m, tick_column_mm);
  out.png_dpi = preset.png_dpi;
  return out;
}

}  // namespace vochart::chart
