#include "vochart/render/cairo_render.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string_view>

#include "cairo_painter.hpp"
#include "vochart/core/check.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/image/large_buffer.hpp"
#include "vochart/render/cairo_text.hpp"

namespace vochart::render {

namespace {

using chart::kPointsPerMm;

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check_status(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw InputError(std::string("cairo: ") + what + ": " + cairo_status_to_string(status));
  }
}

// Draws into a vector surface, in its points, and finishes it.
void paint_vector(cairo_surface_t* surface, const chart::DisplayList& list,
                  const chart::Palette& palette) {
  check_status(cairo_surface_status(surface), "cannot create the surface");
  Context cr(cairo_create(surface));
  detail::paint_display_list(cr.get(), list, palette, kPointsPerMm);
  check_status(cairo_status(cr.get()), "drawing failed");
  cr.reset();
  cairo_surface_finish(surface);
  check_status(cairo_surface_status(surface), "cannot finish the document");
}

// Cairo numbers SVG surfaces and glyph groups from process-wide counters, so the second SVG of a
// process would differ from the first; renumber them in order of appearance per document.
std::string renumber_svg_ids(const std::string& svg) {
  static constexpr std::string_view kWord = "surface";
  std::string out;
  out.reserve(svg.size());
  std::vector<std::string_view> seen;
  std::size_t from = 0;
  for (std::size_t at = svg.find(kWord); at != std::string::npos; at = svg.find(kWord, at)) {
    std::size_t digits_end = at + kWord.size();
    while (digits_end < svg.size() && svg[digits_end] >= '0' && svg[digits_end] <= '9')
      ++digits_end;
    if (digits_end == at + kWord.size()) {
      at = digits_end;
      continue;
    }
    const std::string_view number(svg.data() + at + kWord.size(), digits_end - at - kWord.size());
    auto found = std::find(seen.begin(), seen.end(), number);
    if (found == seen.end()) found = seen.insert(seen.end(), number);
    out.append(svg, from, at - from);
    out += kWord;
    out += std::to_string(found - seen.begin() + 1);
    from = at = digits_end;
  }
  out.append(svg, from, std::string::npos);
  return out;
}

}  // namespace

int pixels_for(double length_mm, double dpi) {
  return std::max(1, static_cast<int>(std::lround(length_mm / 25.4 * dpi)));
}

image::Pixel pixel_of(chart::Rgb colour) { return {colour.r, colour.g, colour.b}; }

namespace {

// One pixel buffer per thread, grown to the largest image painted so far and reused for every
// size: every pixel is repainted (the page background is opaque), and fresh memory for a 7.7 MB
// image costs more in page faults than the drawing (image/large_buffer.hpp). The view is valid
// until the thread paints again. It starts with room for a double-column composite at 300 dpi
// (2067 × 2886 px is 23 MB): only the pages painted are ever touched, and a canvas that grew
// from a key frame's 7.7 MB left those pages behind (the default job peaked 24 MB higher).
class ThreadCanvas {
  static constexpr std::size_t kFirstRoom = std::size_t{32} << 20;

 public:
  cairo_surface_t* surface(int width, int height) {
    if (surface_ && cairo_image_surface_get_width(surface_.get()) == width &&
        cairo_image_surface_get_height(surface_.get()) == height)
      return surface_.get();
    surface_.reset();
    const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_RGB24, width);
    check_status(stride > 0 ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_INVALID_STRIDE,
                 "cannot create a raster surface");
    const std::size_t bytes = static_cast<std::size_t>(stride) * static_cast<std::size_t>(height);
    if (pixels_.capacity() == 0) pixels_.resize(std::max(bytes, kFirstRoom));
    surface_.reset(cairo_image_surface_create_for_data(pixels_.resize(bytes).data(),
                                                       CAIRO_FORMAT_RGB24, width, height, stride));
    check_status(cairo_surface_status(surface_.get()), "cannot create a raster surface");
    return surface_.get();
  }

 private:
  image::LargeBuffer pixels_;
  Surface surface_;
};

image::ImageView paint_image(const chart::DisplayList& list, const chart::Palette& palette,
                             double dpi) {
  VOCHART_CHECK(dpi >= 10.0 && dpi <= 2400.0, "DPI out of range: " + std::to_string(dpi));
  const int width = pixels_for(list.width_mm, dpi);
  const int height = pixels_for(list.height_mm, dpi);
  thread_local ThreadCanvas canvas;
  cairo_surface_t* surface = canvas.surface(width, height);
  {
    Context cr(cairo_create(surface));
    cairo_scale(cr.get(), width / list.width_mm, height / list.height_mm);
    detail::paint_display_list(cr.get(), list, palette);
    check_status(cairo_status(cr.get()), "drawing failed");
  }
  cairo_surface_flush(surface);
  // RGB24 is Cairo's native-endian xRGB word per pixel.
  return {cairo_image_surface_get_data(surface), width, height,
          cairo_image_surface_get_stride(surface), image::PixelLayout::Xrgb32};
}

}  // namespace

void rasterize_into(const chart::DisplayList& list, const chart::Palette& palette, double dpi,
                    image::Raster& out) {
  image::copy_to_raster(paint_image(list, palette, dpi), out);
}

image::Raster rasterize(const chart::DisplayList& list, const chart::Palette& palette, double dpi) {
  image::Raster r;
  rasterize_into(list, palette, dpi, r);
  return r;
}

std::string render_png(const chart::DisplayList& list, const chart::Palette& palette, double dpi,
                       image::PngCompression compression) {
  return image::encode_png(paint_image(list, palette, dpi), compression, dpi);
}

std::string render_svg(const chart::DisplayList& list, const chart::Palette& palette) {
  std::string svg;
  Surface surface(cairo_svg_surface_create_for_stream(
      append_to_string, &svg, list.width_mm * kPointsPerMm, list.height_mm * kPointsPerMm));
  cairo_svg_surface_restrict_to_version(surface.get(), CAIRO_SVG_VERSION_1_1);
  cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PT);
  paint_vector(surface.get(), list, palette);
  surface.reset();
  return renumber_svg_ids(svg);
}

std::string render_pdf(const chart::DisplayList& list, const chart::Palette& palette) {
  std::string pdf;
  Surface surface(cairo_pdf_surface_create_for_stream(
      append_to_string, &pdf, list.width_mm * kPointsPerMm, list.height_mm * kPointsPerMm));
  // Fixed dates: identical input gives identical bytes.
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE,
                                 "2000-01-01T00:00:00Z");
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_MOD_DATE,
                                 "2000-01-01T00:00:00Z");
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "vochart");
  paint_vector(surface.get(), list, palette);
  surface.reset();
  return pdf;
}

std::string render(const chart::DisplayList& list, ImageFormat format,
                   const RenderOptions& options) {
  const chart::Palette& palette = chart::palette(options.palette);
  switch (format) {
    case ImageFormat::Png:
      return render_png(list, palette, options.dpi.value_or(list.png_dpi), options.png);
    case ImageFormat::Svg:
      return render_svg(list, palette);
    case ImageFormat::Pdf:
      return render_pdf(list, palette);
  }
  return {};
}

double CairoTextMetrics::width_mm(std::string_view utf8, double size_mm, bool bold) const {
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1));
  Context cr(cairo_create(surface.get()));
  set_text_options(cr.get());
  select_font(cr.get(), bold, size_mm);
  cairo_text_extents_t ext;
  const std::string text(utf8);
  cairo_text_extents(cr.get(), text.c_str(), &ext);
  return ext.x_advance;
}

}  // namespace vochart::render
