#include "vochart/render/cairo_render.hpp"

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "support/display_list.hpp"
#include "support/png_decode.hpp"
#include "support/runs.hpp"
#include "vochart/chart/composite.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/chart/plots.hpp"

using namespace vochart;
using namespace vochart::chart;
using image::Raster;

namespace {

constexpr double kDpi = 127.0;

struct Pixel {
  int x, y;
};
Pixel to_pixel(const DisplayList& list, const Raster& r, PointMm p) {
  return {static_cast<int>(std::floor(p.x_mm / list.width_mm * r.width_px)),
          static_cast<int>(std::floor(p.y_mm / list.height_mm * r.height_px))};
}

// The raster's pixel as a palette colour, to compare with tokens.
Rgb colour_at(const Raster& r, Pixel p) {
  const image::Pixel c = r.at(p.x, p.y);
  return {c[0], c[1], c[2]};
}

int distance(Rgb a, Rgb b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

Rgb blend(Rgb top, double alpha, Rgb under) {
  auto ch = [&](std::uint8_t t, std::uint8_t u) {
    return static_cast<std::uint8_t>(std::lround(alpha * t + (1 - alpha) * u));
  };
  return {ch(top.r, under.r), ch(top.g, under.g), ch(top.b, under.b)};
}

double segment_distance(PointMm p, PointMm a, PointMm b) {
  const double dx = b.x_mm - a.x_mm, dy = b.y_mm - a.y_mm, len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0 ? std::clamp(((p.x_mm - a.x_mm) * dx + (p.y_mm - a.y_mm) * dy) / len2, 0.0, 1.0)
               : 0.0;
  return std::hypot(p.x_mm - a.x_mm - t * dx, p.y_mm - a.y_mm - t * dy);
}

bool inside_polygon(const std::vector<PointMm>& poly, PointMm p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if ((poly[i].y_mm > p.y_mm) != (poly[j].y_mm > p.y_mm) &&
        p.x_mm < (poly[j].x_mm - poly[i].x_mm) * (p.y_mm - poly[i].y_mm) /
                         (poly[j].y_mm - poly[i].y_mm) +
                     poly[i].x_mm) {
      in = !in;
    }
  }
  return in;
}

// Whether anything but the items named could paint the pixels around p (strokes by distance,
// fills by area, text and symbols by their boxes).
bool only_under(const DisplayList& list, PointMm p,
                const std::vector<std::string>& allowed_prefixes) {
  constexpr double kReach = 0.8;  // mm: a few pixels plus antialiasing
  const RectMm probe{p.x_mm - kReach, p.y_mm - kReach, 2 * kReach, 2 * kReach};
  for (const Item& item : list.items) {
    bool allowed = false;
    for (const std::string& a : allowed_prefixes) allowed = allowed || item.role.starts_with(a);
    if (allowed || !shape_bounds(item.shape, default_text_metrics()).intersects(probe)) continue;
    if (const auto* path = std::get_if<Path>(&item.shape)) {
      if (path->fill && path->points.size() >= 3 && inside_polygon(path->points, p)) return false;
      const double w = path->stroke ? path->stroke->width_mm / 2 : 0.0;
      const std::size_t n = path->points.size();
      for (std::size_t k = 0; k + 1 < n + (path->closed ? 1 : 0); ++k) {
        if (segment_distance(p, path->points[k], path->points[(k + 1) % n]) < kReach + w)
          return false;
      }
      continue;
    }
    if (const auto* arc = std::get_if<Arc>(&item.shape)) {
      const double d = std::hypot(p.x_mm - arc->centre.x_mm, p.y_mm - arc->centre.y_mm);
      if (arc->fill && d < arc->radius_mm + kReach) return false;
      if (arc->stroke && std::abs(d - arc->radius_mm) < kReach + arc->stroke->width_mm / 2)
        return false;
      continue;
    }
    return false;
  }
  return true;
}

// A point inside the cone polygon touched by nothing but the sea, the grid and the cone.
std::optional<PointMm> free_point_in(const DisplayList& list, const Path& cone,
                                     const std::string& cone_role) {
  RectMm box = shape_bounds(cone, default_text_metrics());
  for (double fy = 0.05; fy < 1.0; fy += 0.03) {
    for (double fx = 0.05; fx < 1.0; fx += 0.03) {
      const PointMm p{box.x_mm + fx * box.width_mm, box.y_mm + fy * box.height_mm};
      if (inside_polygon(cone.points, p) && only_under(list, p, {"sea", "grid", cone_role}))
        return p;
    }
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE(
    "PNG pixels: sea background, own-ship colour at its position, red cone while the course lies "
    "inside",
    "[render][png]") {
  const SimResult& run = test::paper_run(1);
  for (const char* palette_name : {"day", "dusk", "night", "print"}) {
    const Palette& pal = palette(palette_name);
    int hot_cones = 0, cold_cones = 0;
    for (const KeyFrame& f : run.keyframes) {
      const DisplayList list = build_keyframe(run, f);
      const Raster r = render::rasterize(list, pal, kDpi);
      INFO(palette_name << " frame " << f.label);
      REQUIRE(r.width_px == render::pixels_for(kKeyFrameWidthMm, kDpi));
      // The sea: a free point of the chart area.
      const RectMm sea = shape_bounds(list.find("sea")->shape, default_text_metrics());
      std::optional<PointMm> free;
      for (double fx = 0.1; fx < 0.9 && !free; fx += 0.05) {
        for (double fy = 0.1; fy < 0.9 && !free; fy += 0.05) {
          const PointMm p{sea.x_mm + fx * sea.width_mm, sea.y_mm + fy * sea.height_mm};
          if (only_under(list, p, {"sea"})) free = p;
        }
      }
      REQUIRE(free);
      const Pixel bg = to_pixel(list, r, *free);
      CHECK(colour_at(r, bg) == pal.colour("DEPDW"));
      // The own ship: its outer ring, on the beam (the heading line runs along the course).
      const Symbol& own = *test::shapes_of<Symbol>(list, "own-ship").at(0);
      const PointMm ring =
          offset(own.centre, page_direction(own.heading_deg + 135.0), own.size_mm / 2);
      const Pixel op = to_pixel(list, r, ring);
      CHECK(distance(colour_at(r, op), pal.colour("SHIPS")) <= 48);
      // Each cone: CONED at transparency 2 while the course lies inside, CONEC at 3 otherwise,
      // each raised to the palette's least fill opacity.
      const Decision& dec = run.instants[f.instant].decision;
      for (std::size_t i = 0; i < dec.targets.size(); ++i) {
        const std::string role = "cone:" + run.scenario.targets[i].name;
        const auto cones = test::shapes_of<Path>(list, role);
        // An ignored target's cone is an outline without fill (beyond the action range).
        if (cones.empty() || !dec.targets[i].considered) continue;
        const auto p = free_point_in(list, *cones[0], role);
        if (!p) continue;
        const bool hot = dec.targets[i].conflict;
        const Rgb expected =
            hot ? blend(pal.colour("CONED"), pal.fill_opacity("CONED", 0.5), pal.colour("DEPDW"))
                : blend(pal.colour("CONEC"), pal.fill_opacity("CONEC", 0.25), pal.colour("DEPDW"));
        const Pixel px = to_pixel(list, r, *p);
        INFO(role << " at " << p->x_mm << ", " << p->y_mm << " mm");
        CHECK(distance(colour_at(r, px), expected) <= 2);
        (hot ? hot_cones : cold_cones) += 1;
      }
    }
    CHECK(hot_cones >= 1);
    CHECK(cold_cones >= 1);
  }
}

TEST_CASE("identical input gives identical PNG, SVG and PDF bytes", "[render][determinism]") {
  const SimResult& run = test::paper_run(2);
  const DisplayList a = build_composite(run, run.keyframes, figure_preset("double"));
  const DisplayList b = build_composite(run, run.keyframes, figure_preset("double"));
  for (render::ImageFormat format :
       {render::ImageFormat::Png, render::ImageFormat::Svg, render::ImageFormat::Pdf}) {
    INFO(render::file_extension(format));
    const std::string first = render::render(a, format, {});
    CHECK(first.size() > 1000);
    CHECK(first == render::render(b, format, {}));
  }
  const std::string pdf = render::render(a, render::ImageFormat::Pdf, {});
  CHECK(pdf.find("/CreationDate (20000101000000Z)") != std::string::npos);
}

TEST_CASE("a PNG drawn straight from Cairo's surface decodes to exactly the rasterized pixels",
          "[render][png]") {
  const SimResult& run = test::paper_run(1);
  const DisplayList list = build_plot(run, PlotKind::Range, figure_preset("single"), run.keyframes);
  const Raster r = render::rasterize(list, palette("day"), 200.0);
  for (image::PngCompression c : {image::PngCompression::Fast, image::PngCompression::Max}) {
    const test::DecodedPng png =
        test::decode_png(render::render_png(list, palette("day"), 200.0, c));
    CHECK(png.width_px == r.width_px);
    CHECK(png.height_px == r.height_px);
    CHECK(png.pixels == r.rgb);
  }
}

TEST_CASE("the builders' DejaVu Sans text estimate matches Cairo's layout of the installed font",
          "[render][text]") {
  // Fails when fontconfig substitutes another font for DejaVu Sans (scripts/setup.sh installs it).
  const SimResult& run = test::paper_run(2);
  const DisplayList list = build_keyframe(run, run.keyframes.at(1));
  const render::CairoTextMetrics cairo;
  int n = 0;
  for (const Item& item : list.items) {
    if (const auto* t = std::get_if<Text>(&item.shape)) {
      INFO(t->text);
      CHECK_THAT(default_text_metrics().width_mm(t->text, t->size_mm, t->bold),
                 Catch::Matchers::WithinRel(cairo.width_mm(t->text, t->size_mm, t->bold), 0.005));
      ++n;
    }
  }
  CHECK(n > 20);
  std::array<char, 256> buffer{};
  FILE* pipe = popen("fc-match 'DejaVu Sans' 2>/dev/null", "r");
  REQUIRE(pipe != nullptr);
  const std::string match = std::fgets(buffer.data(), buffer.size(), pipe) ? buffer.data() : "";
  pclose(pipe);
  CHECK_THAT(match, Catch::Contains("DejaVuSans"));
}

TEST_CASE("an SVG is a complete document sized in points of the page's millimetres",
          "[render][svg]") {
  const SimResult& run = test::paper_run(1);
  const DisplayList list =
      build_plot(run, PlotKind::Course, figure_preset("double"), run.keyframes);
  const std::string svg = render::render_svg(list, palette("print"));
  CHECK(svg.starts_with("<?xml"));
  CHECK(svg.find("</svg>") != std::string::npos);
  char width[64];
  std::snprintf(width, sizeof width, "width=\"%fpt\"", list.width_mm * 72.0 / 25.4);
  CHECK(svg.find(width) != std::string::npos);
}

TEST_CASE("print presets' PNGs are 300 DPI by default and say so in pHYs, key frames 127",
          "[render][png]") {
  const SimResult& run = test::paper_run(2);
  // IHDR width and the pHYs pixels per metre (0 when the file has none).
  auto size_and_density = [](const std::string& png) {
    std::uint32_t width = 0, per_metre = 0;
    for (const test::PngChunk& c : test::png_chunks(png)) {
      if (c.type == "IHDR") width = test::be32(c.data, 0);
      if (c.type == "pHYs") {
        CHECK(test::be32(c.data, 0) == test::be32(c.data, 4));
        CHECK(c.data[8] == 1);  // unit: metre
        per_metre = test::be32(c.data, 0);
      }
    }
    return std::pair{width, per_metre};
  };
  const render::RenderOptions defaults;
  const auto composite =
      size_and_density(render::render(build_composite(run, run.keyframes, figure_preset("single")),
                                      render::ImageFormat::Png, defaults));
  CHECK(composite.first >= 1000);
  CHECK(composite.first == static_cast<std::uint32_t>(render::pixels_for(85.0, 300.0)));
  CHECK(composite.second == 11811);  // 300 / 0.0254, rounded
  const auto plot = size_and_density(
      render::render(build_plot(run, PlotKind::Tcpa, figure_preset("double"), run.keyframes),
                     render::ImageFormat::Png, defaults));
  CHECK(plot.first == static_cast<std::uint32_t>(render::pixels_for(175.0, 300.0)));
  const auto frame = size_and_density(
      render::render(build_keyframe(run, run.keyframes.at(0)), render::ImageFormat::Png, defaults));
  CHECK(frame.first == 1600);
  CHECK(frame.second == 5000);
  render::RenderOptions explicit_dpi;
  explicit_dpi.dpi = 150.0;
  const auto chosen =
      size_and_density(render::render(build_composite(run, run.keyframes, figure_preset("single")),
                                      render::ImageFormat::Png, explicit_dpi));
  CHECK(chosen.first == static_cast<std::uint32_t>(render::pixels_for(85.0, 150.0)));
  CHECK(chosen.second == 5906);
}

namespace {

// Count of "<path" elements after the SVG's glyph definitions.
std::size_t svg_paths(const std::string& svg) {
  std::size_t n = 0, from = svg.find("</defs>");
  if (from == std::string::npos) from = 0;
  for (std::size_t at = svg.find("<path", from); at != std::string::npos;
       at = svg.find("<path", at + 1))
    ++n;
  return n;
}

// A page of short strokes in one style, `gap_mm` apart; with `breaks`, an empty text between
// each two, which paints nothing but keeps the painter from stroking them together.
DisplayList strokes(int count, double gap_mm, double opacity, std::vector<double> dash,
                    bool breaks = false) {
  DisplayList list;
  list.width_mm = 40;
  list.height_mm = 20;
  list.background_token = "DEPDW";
  for (int k = 0; k < count; ++k) {
    const double x = 2.0 + k * gap_mm;
    list.add(Layer::Graticule, "tick",
             Path{{{x, 2.0}, {x + 1.0, 12.0}},
                  false,
                  StrokeStyle{"CHBLK", 0.32, dash, opacity},
                  std::nullopt});
    if (breaks) {
      Text nothing;
      nothing.text = "";
      list.add(Layer::Graticule, "break", nothing);
    }
  }
  return list;
}

}  // namespace

TEST_CASE("strokes of one style are drawn as one path, with the pixels of separate strokes",
          "[render][svg]") {
  const Palette& day = palette("day");
  SECTION("disjoint translucent strokes: one SVG path, the same raster as one stroke each") {
    const DisplayList run = strokes(12, 3.0, 0.6, {});
    CHECK(svg_paths(render::render_svg(run, day)) == 2);  // the background and the run
    CHECK(svg_paths(render::render_svg(strokes(12, 3.0, 0.6, {}, true), day)) == 13);
    const Raster joined = render::rasterize(run, day, 300);
    const Raster apart = render::rasterize(strokes(12, 3.0, 0.6, {}, true), day, 300);
    CHECK(joined.rgb == apart.rgb);
  }
  SECTION("translucent strokes that overlap are drawn one by one, so the overlap darkens") {
    // Two strokes on the same line: drawn together, the overlap would be as light as one.
    DisplayList list = strokes(2, 0.0, 0.5, {});
    CHECK(svg_paths(render::render_svg(list, day)) == 3);
    const Raster twice = render::rasterize(list, day, 300);
    const Raster once = render::rasterize(strokes(1, 0.0, 0.5, {}), day, 300);
    const Pixel p = to_pixel(list, twice, {2.5, 7.0});
    CHECK(distance(colour_at(twice, p), day.colour("CHBLK")) <
          distance(colour_at(once, p), day.colour("CHBLK")));
  }
  SECTION("opaque strokes join even when they cross; dashed ones never join") {
    CHECK(svg_paths(render::render_svg(strokes(5, 0.2, 1.0, {}), day)) == 2);
    CHECK(svg_paths(render::render_svg(strokes(5, 3.0, 1.0, {0.6, 0.6}), day)) == 6);
  }
}
