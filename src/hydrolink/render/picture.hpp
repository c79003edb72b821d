// A finished picture: the canvas in 8 bits plus the overlay (time, particle count, colour bar or
// phase legend) that cairo draws; written as PNG, or handed to the video encoder as RGB24.
#pragma once

#include "hydrolink/render/canvas.hpp"
#include "hydrolink/render/colors.hpp"

#include <cairo.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace hydrolink::render {

struct Overlay {
  double time = 0.0;
  std::size_t particles = 0;
  ColorBy color_by = ColorBy::speed;
  double lo = 0.0, hi = 1.0;  // the colour bar's range; for phases, the phases 0..hi
};

class Picture {
 public:
  explicit Picture(const Canvas &canvas);
  void draw(const Overlay &overlay);
  int width() const;
  int height() const;
  std::vector<std::uint8_t> rgb24() const;  // rows top to bottom, 3 bytes a pixel
  // Atomically (io::write_atomically); throws io::OutputError.
  void write_png(const std::filesystem::path &file) const;

 private:
  void colour_bar(cairo_t *cr, const Overlay &overlay, double font) const;
  void phase_legend(cairo_t *cr, const Overlay &overlay, double font) const;
  std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t *)> surface_;
};

}  // namespace hydrolink::render
