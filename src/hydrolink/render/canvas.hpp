// A colour image with a depth buffer and the two primitives a frame is drawn with: shaded
// spheres (particles) and flat-shaded triangles (body surfaces), opaque or glass. One
// light, fixed to the camera (from above left, behind the viewer), so every view is lit alike.
#pragma once

#include "hydrolink/render/camera.hpp"

#include <array>
#include <vector>

namespace hydrolink::render {

using Rgb = Eigen::Vector3f;  // linear 0..1

class Canvas {
 public:
  // A vertical background gradient from `top` to `bottom`.
  Canvas(int width, int height, const Rgb &top, const Rgb &bottom);

  int width() const { return width_; }
  int height() const { return height_; }
  const Rgb &at(int x, int y) const { return color_[index(x, y)]; }

  void sphere(const Projection &projection, const Vec3 &centre, double radius, const Rgb &color);
  void triangle(const Projection &projection, const std::array<Vec3, 3> &corners, const Rgb &color);
  // A see-through triangle (glass): only the nearest glass in front of the opaque picture shows,
  // blended over it by glaze(), so that walls do not darken where several overlap.
  void glass(const Projection &projection, const std::array<Vec3, 3> &corners, const Rgb &color);
  void glaze(float opacity);
  // A line `thickness` pixels wide, blended where nothing opaque is in front of it.
  void line(const Projection &projection, const Vec3 &a, const Vec3 &b, const Rgb &color,
            float opacity, int thickness);

  // The average of each factor x factor block: a supersampled picture at its final size.
  Canvas downsampled(int factor) const;

 private:
  Canvas(int width, int height);
  std::size_t index(int x, int y) const { return std::size_t(y) * width_ + x; }
  // Clips a triangle at the near plane and fills it into one colour and depth buffer.
  void draw(const Projection &projection, const std::array<Vec3, 3> &corners, const Rgb &color,
            std::vector<Rgb> &colors, std::vector<float> &depths);
  // One triangle already in camera coordinates, in front of the near plane.
  void fill(const Projection &projection, const std::array<Vec3, 3> &c, const Rgb &shade,
            std::vector<Rgb> &colors, std::vector<float> &depths);

  int width_, height_;
  std::vector<Rgb> color_, glass_color_;
  std::vector<float> depth_, glass_depth_;
};

}  // namespace hydrolink::render
