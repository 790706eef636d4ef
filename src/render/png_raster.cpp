// svg_to_png (map_picture.hpp) and rgb_to_png (png.hpp): the only file that talks to librsvg
// and cairo.
#include <librsvg/rsvg.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <vector>

#include "llmbt/render/map_picture.hpp"
#include "llmbt/render/png.hpp"

namespace llmbt::render {
namespace {

struct GObjectFree {
  void operator()(RsvgHandle* h) const { g_object_unref(h); }
};
struct SurfaceFree {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct CairoFree {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

[[noreturn]] void fail(const std::string& what, GError* error) {
  const std::string message = what + (error ? std::string(": ") + error->message : "");
  if (error) g_error_free(error);
  throw std::runtime_error("librsvg: " + message);
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string png_of(cairo_surface_t* surface) {
  std::string png;
  if (cairo_surface_write_to_png_stream(surface, append, &png) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cairo: cannot write the PNG");
  return png;
}

}  // namespace

std::string svg_to_png(const std::string& svg, int width) {
  GError* error = nullptr;
  std::unique_ptr<RsvgHandle, GObjectFree> handle(
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error));
  if (!handle) fail("cannot read the SVG", error);
  double w = 0, h = 0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &w, &h) || w <= 0)
    fail("the SVG has no size", nullptr);
  const double tall = width * h / w;
  // cairo draws images of at most 32767 pixels a side; past that rendering fails late and loud.
  if (!(tall <= 32767))
    throw std::length_error("the picture would be " + std::to_string(width) + " x " +
                            std::to_string(std::lround(tall)) +
                            " pixels; a PNG is at most 32767 high (write .svg)");
  const int height = std::max(1, static_cast<int>(std::lround(tall)));

  std::unique_ptr<cairo_surface_t, SurfaceFree> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
  std::unique_ptr<cairo_t, CairoFree> cr(cairo_create(surface.get()));
  cairo_set_source_rgb(cr.get(), 1, 1, 1);
  cairo_paint(cr.get());
  const RsvgRectangle viewport{0, 0, static_cast<double>(width), static_cast<double>(height)};
  if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &error))
    fail("cannot draw the SVG", error);
  return png_of(surface.get());
}

std::string rgb_to_png(const std::vector<std::uint8_t>& rgb, int width, int height) {
  if (width < 1 || height < 1 || width > 32767 || height > 32767 ||
      rgb.size() != static_cast<std::size_t>(width) * height * 3)
    throw std::invalid_argument("rgb_to_png: " + std::to_string(rgb.size()) +
                                " bytes are no RGB picture of " + std::to_string(width) + " x " +
                                std::to_string(height) + " pixels (1 to 32767 a side)");
  std::unique_ptr<cairo_surface_t, SurfaceFree> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cairo: cannot make a picture of " + std::to_string(width) + " x " +
                             std::to_string(height) + " pixels");
  // RGB24 keeps a pixel in a native-endian 32-bit word, 0x00RRGGBB, rows `stride` bytes apart.
  cairo_surface_flush(surface.get());
  unsigned char* rows = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  const std::uint8_t* in = rgb.data();
  for (int y = 0; y < height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(rows + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < width; ++x, in += 3)
      row[x] = std::uint32_t{in[0]} << 16 | std::uint32_t{in[1]} << 8 | in[2];
  }
  cairo_surface_mark_dirty(surface.get());
  return png_of(surface.get());
}

}  // namespace llmbt::render
