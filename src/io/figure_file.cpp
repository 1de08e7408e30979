#include "taut/io/figure_file.hpp"

#include <cairo-pdf.h>
#include <cairo.h>
#include <librsvg/rsvg.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace taut::io {
namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

struct HandleDeleter {
  void operator()(RsvgHandle* h) const { g_object_unref(h); }
};
struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

// Draws the document onto a surface of its size times `scale`.
void draw(RsvgHandle* handle, cairo_surface_t* surface, double width, double height, double scale, bool white) {
  std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(surface));
  if (white) {
    cairo_set_source_rgb(cr.get(), 1, 1, 1);
    cairo_paint(cr.get());
  }
  cairo_scale(cr.get(), scale, scale);
  const RsvgRectangle viewport{0, 0, width, height};
  GError* error = nullptr;
  if (!rsvg_handle_render_document(handle, cr.get(), &viewport, &error)) {
    const std::string why = error ? error->message : "unknown error";
    if (error) g_error_free(error);
    throw std::invalid_argument("the figure could not be drawn: " + why);
  }
}

}  // namespace

FigureFormat figure_format_from_path(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".svg") return FigureFormat::svg;
  if (ext == ".pdf") return FigureFormat::pdf;
  if (ext == ".png") return FigureFormat::png;
  throw std::invalid_argument(path + ": expected a figure file ending in .svg, .pdf or .png");
}

std::string render_figure(const std::string& svg, FigureFormat format) {
  if (format == FigureFormat::svg) return svg;
  GError* error = nullptr;
  std::unique_ptr<RsvgHandle, HandleDeleter> handle(
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error));
  if (!handle) {
    const std::string why = error ? error->message : "unknown error";
    if (error) g_error_free(error);
    throw std::invalid_argument("the figure's SVG could not be read: " + why);
  }
  rsvg_handle_set_dpi(handle.get(), 96);
  double width = 0, height = 0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &width, &height) || !(width > 0) || !(height > 0))
    throw std::invalid_argument("the figure's SVG has no width and height");
  std::string out;
  if (format == FigureFormat::pdf) {  // points: 72 per inch
    const double scale = 72.0 / 96.0;
    std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
        cairo_pdf_surface_create_for_stream(append, &out, width * scale, height * scale));
    draw(handle.get(), surface.get(), width, height, scale, false);
    cairo_surface_finish(surface.get());
  } else {
    const double scale = 300.0 / 96.0;
    std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(cairo_image_surface_create(
        CAIRO_FORMAT_ARGB32, static_cast<int>(std::ceil(width * scale)), static_cast<int>(std::ceil(height * scale))));
    draw(handle.get(), surface.get(), width, height, scale, true);
    cairo_surface_flush(surface.get());
    if (cairo_surface_write_to_png_stream(surface.get(), append, &out) != CAIRO_STATUS_SUCCESS)
      throw std::invalid_argument("the figure could not be written as PNG");
  }
  return out;
}

}  // namespace taut::io
