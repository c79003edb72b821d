#include "hydrolink/render/picture.hpp"

#include "hydrolink/io/atomic_file.hpp"
#include "hydrolink/io/output_error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <ostream>

namespace hydrolink::render {
namespace {

std::uint8_t to_byte(float c) {
  return std::uint8_t(std::lround(255.0f * std::clamp(c, 0.0f, 1.0f)));
}

using Context = std::unique_ptr<cairo_t, void (*)(cairo_t *)>;

// On a pale backing, so that it reads over the particles too.
void text(cairo_t *cr, double x, double y, const std::string &s, double align = 0.0) {
  cairo_text_extents_t extents;
  cairo_text_extents(cr, s.c_str(), &extents);
  const double left = x - align * extents.x_advance, pad = 0.15 * extents.height;
  cairo_save(cr);
  cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.65);
  cairo_rectangle(cr, left + extents.x_bearing - pad, y + extents.y_bearing - pad,
                  extents.width + 2 * pad, extents.height + 2 * pad);
  cairo_fill(cr);
  cairo_restore(cr);
  cairo_move_to(cr, left, y);
  cairo_show_text(cr, s.c_str());
}

cairo_status_t to_stream(void *closure, const unsigned char *data, unsigned int length) {
  auto *out = static_cast<std::ostream *>(closure);
  out->write(reinterpret_cast<const char *>(data), length);
  return *out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

}  // namespace

Picture::Picture(const Canvas &canvas)
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, canvas.width(), canvas.height()),
               cairo_surface_destroy) {
  cairo_surface_flush(surface_.get());
  unsigned char *data = cairo_image_surface_get_data(surface_.get());
  const int stride = cairo_image_surface_get_stride(surface_.get());
  for (int y = 0; y < canvas.height(); ++y) {
    auto *row = reinterpret_cast<std::uint32_t *>(data + std::size_t(y) * stride);
    for (int x = 0; x < canvas.width(); ++x) {
      const Rgb &c = canvas.at(x, y);
      row[x] =
          std::uint32_t(to_byte(c.x())) << 16 | std::uint32_t(to_byte(c.y())) << 8 | to_byte(c.z());
    }
  }
  cairo_surface_mark_dirty(surface_.get());
}

int Picture::width() const { return cairo_image_surface_get_width(surface_.get()); }
int Picture::height() const { return cairo_image_surface_get_height(surface_.get()); }

void Picture::draw(const Overlay &overlay) {
  const Context cr(cairo_create(surface_.get()), cairo_destroy);
  const double font = std::max(10.0, height() / 36.0);
  cairo_select_font_face(cr.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr.get(), font);
  cairo_set_source_rgb(cr.get(), 0.15, 0.15, 0.18);
  text(cr.get(), font, 1.6 * font, fmt::format("t = {:.3f} s", overlay.time));
  text(cr.get(), font, 3.0 * font, fmt::format("{} particles", overlay.particles));
  // The legend is the fluid's: a frame without fluid (only solids) has nothing for it.
  if (overlay.particles > 0) {
    if (overlay.color_by == ColorBy::phase)
      phase_legend(cr.get(), overlay, font);
    else
      colour_bar(cr.get(), overlay, font);
  }
  cairo_surface_flush(surface_.get());
}

// A vertical bar at the right edge, the range's ends and middle beside it, the label above.
void Picture::colour_bar(cairo_t *cr, const Overlay &overlay, double font) const {
  const double w = 0.9 * font, h = 0.4 * height();
  const double x = width() - 1.5 * font - w, y = 2.6 * font;
  cairo_pattern_t *ramp = cairo_pattern_create_linear(0.0, y + h, 0.0, y);
  for (int k = 0; k <= 16; ++k) {
    const Rgb c = map_color(overlay.color_by, k / 16.0);
    cairo_pattern_add_color_stop_rgb(ramp, k / 16.0, c.x(), c.y(), c.z());
  }
  cairo_rectangle(cr, x, y, w, h);
  cairo_set_source(cr, ramp);
  cairo_fill_preserve(cr);
  cairo_pattern_destroy(ramp);
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.18);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  text(cr, x + w, y - 1.0 * font, label_of(overlay.color_by), 1.0);
  for (int k = 0; k <= 2; ++k) {
    const double value = overlay.lo + 0.5 * k * (overlay.hi - overlay.lo);
    text(cr, x - 0.4 * font, y + h - 0.5 * k * h + 0.35 * font, fmt::format("{:.4g}", value), 1.0);
  }
}

void Picture::phase_legend(cairo_t *cr, const Overlay &overlay, double font) const {
  const double x = width() - 1.5 * font;
  for (int phase = 0; phase <= int(overlay.hi); ++phase) {
    const double y = 1.6 * font + 1.4 * font * phase;
    const Rgb c = phase_color(phase);
    cairo_set_source_rgb(cr, c.x(), c.y(), c.z());
    cairo_rectangle(cr, x - 0.8 * font, y - 0.8 * font, 0.8 * font, 0.8 * font);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.18);
    text(cr, x - 1.2 * font, y, fmt::format("fluid {}", phase), 1.0);
  }
}

std::vector<std::uint8_t> Picture::rgb24() const {
  const unsigned char *data = cairo_image_surface_get_data(surface_.get());
  const int stride = cairo_image_surface_get_stride(surface_.get());
  std::vector<std::uint8_t> out;
  out.reserve(std::size_t(3) * width() * height());
  for (int y = 0; y < height(); ++y) {
    const auto *row = reinterpret_cast<const std::uint32_t *>(data + std::size_t(y) * stride);
    for (int x = 0; x < width(); ++x)
      for (int shift : {16, 8, 0}) out.push_back(std::uint8_t(row[x] >> shift));
  }
  return out;
}

void Picture::write_png(const std::filesystem::path &file) const {
  io::write_atomically(file, [&](std::ostream &out) {
    // A failed write is reported by write_atomically from the stream's state.
    if (cairo_surface_write_to_png_stream(surface_.get(), to_stream, &out) !=
            CAIRO_STATUS_SUCCESS &&
        out)
      throw io::OutputError(file.string() + ": PNG encoding failed");
  });
}

}  // namespace hydrolink::render
