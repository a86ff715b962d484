#include "render_command.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <iostream>

#include "app.hpp"
#include "vochart/chart/palette.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/size.hpp"
#include "vochart/image/png_encoder.hpp"
#include "vochart/io/safe_write.hpp"
#include "vochart/pipeline/runs.hpp"
#include "vochart/render3d/gl_context.hpp"

namespace vochart::cli {

namespace {

std::vector<double> parse_frame_times(const std::string& spec) {
  std::vector<double> times;
  std::size_t start = 0;
  while (start <= spec.size()) {
    const std::size_t comma = std::min(spec.find(',', start), spec.size());
    const std::string part = spec.substr(start, comma - start);
    start = comma + 1;
    double t = 0.0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), t);
    if (part.empty() || ec != std::errc{} || end != part.data() + part.size() ||
        !std::isfinite(t) || t < 0.0) {
      throw InputError("--frames: '" + part +
                       "' is not a time in seconds (want auto or T1,T2,...)");
    }
    if (!times.empty() && t <= times.back()) throw InputError("--frames: times must increase");
    times.push_back(t);
  }
  if (times.size() > 26) throw InputError("--frames: at most 26 key frames");
  return times;
}

scene3d::SpacetimeOptions spacetime_options(const RenderCommandOptions& o) {
  render3d::require_available();
  const ParsedSize px = parse_size(o.spacetime_size, "--spacetime-size", kPixelSizeRule);
  scene3d::SpacetimeOptions st;
  st.width_px = static_cast<int>(px.width);
  st.height_px = static_cast<int>(px.height);
  st.azimuth_deg = o.azimuth_deg;
  st.elevation_deg = o.elevation_deg;
  scene3d::validate(st);  // its messages name the view already
  return st;
}

}  // namespace

CLI::App* add_render_subcommand(CLI::App& app, RenderCommandOptions& o) {
  auto* cmd = app.add_subcommand(
      "render", "Draw ECDIS-like key frames, the 2x2 composite and time-series plots");
  add_input_options(cmd, o.inputs);
  cmd->add_option("-o,--output", o.output_dir, "Output folder (default: output)");
  cmd->add_option("--frames", o.frames,
                  "auto (the run's key frames) or times in seconds, T1,T2,...");
  cmd->add_option("--format", o.formats, "Comma-separated: png, svg, pdf (default: all three)");
  cmd->add_option("--palette", o.palette, "day, dusk, night or print (default: day)");
  cmd->add_option("--dpi", o.dpi,
                  "PNG resolution (default: key frames 127, 1600x1200 px; composite and plots "
                  "300 for single, double and print-sized WxHmm, else 127)");
  cmd->add_option("--size", o.size,
                  "Composite and plots: single (85 mm), double (175 mm), slide (16:9) or WxHmm");
  cmd->add_option("--png-compression", o.png_compression, "fast (default) or max");
  cmd->add_flag("--spacetime", o.spacetime,
                "Also write spacetime.png, the 3D space-time view (OSMesa)");
  cmd->add_option("--spacetime-size", o.spacetime_size,
                  "Space-time view size in pixels, WxH (default 1600x1200)");
  cmd->add_option("--azimuth", o.azimuth_deg,
                  "Space-time camera bearing in degrees (default: astern of the own ship)");
  cmd->add_option("--elevation", o.elevation_deg,
                  "Space-time camera elevation in degrees, (0, 90] (default 24; 90 looks straight "
                  "down, north up unless --azimuth)");
  return cmd;
}

int run_render(const RenderCommandOptions& o) {
  pipeline::RenderSettings s;
  s.output_dir = o.output_dir;
  s.formats = pipeline::parse_figure_formats(o.formats);
  s.render.palette = chart::palette(o.palette).name();
  if (o.dpi && !(*o.dpi >= 10.0 && *o.dpi <= 2400.0))
    throw InputError(fmt::format("--dpi {} is out of range (10 to 2400)", *o.dpi));
  s.render.dpi = o.dpi;
  if (o.png_compression == "max")
    s.render.png = image::PngCompression::Max;
  else if (o.png_compression != "fast")
    throw InputError("--png-compression: want fast or max, got '" + o.png_compression + "'");
  s.preset = chart::figure_preset(o.size);
  if (o.spacetime) s.spacetime = spacetime_options(o);
  if (o.frames != "auto") s.frame_times_s = parse_frame_times(o.frames);

  const std::vector<pipeline::ScenarioInput> inputs = o.inputs.load();
  const io::OutputLock lock(o.output_dir);
  for (const pipeline::ScenarioInput& input : inputs) {
    const pipeline::RenderOutcome r = pipeline::render_scenario(input, s);
    std::cout << fmt::format("{}: {} key frames, composite, {} plots{} ({}, {}, {}) -> {}/\n",
                             r.name, r.keyframes, r.plots, r.spacetime ? ", space-time view" : "",
                             o.formats, s.render.palette, s.preset.name, r.folder.string());
  }
  return kExitOk;
}

}  // namespace vochart::cli
