#include "hydrolink/render/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hydrolink::render {
namespace {

constexpr double kNear = 1e-3;  // m in front of the eye; nearer geometry is cut away
constexpr float kAmbient = 0.4f;

// Towards the light, in camera coordinates (x right, y up, z away from the viewer).
const Eigen::Vector3f kLight = Eigen::Vector3f(-0.35f, 0.6f, -0.72f).normalized();
const Eigen::Vector3f kHalfway = (kLight + Eigen::Vector3f(0.0f, 0.0f, -1.0f)).normalized();

// c^24, the highlight's falloff, by squaring.
float shininess(float c) {
  const float c3 = c * c * c, c6 = c3 * c3, c12 = c6 * c6;
  return c12 * c12;
}

// Sutherland-Hodgman against z = kNear: the part of a triangle in front, 0, 3 or 4 corners.
int clip_near(const std::array<Vec3, 3> &in, std::array<Vec3, 4> &out) {
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    const Vec3 &a = in[k], &b = in[(k + 1) % 3];
    const bool a_in = a.z() >= kNear, b_in = b.z() >= kNear;
    if (a_in) out[n++] = a;
    if (a_in != b_in) out[n++] = a + (b - a) * ((kNear - a.z()) / (b.z() - a.z()));
  }
  return n;
}

}  // namespace

Canvas::Canvas(int width, int height)
    : width_(width),
      height_(height),
      color_(std::size_t(width) * height),
      depth_(std::size_t(width) * height, std::numeric_limits<float>::infinity()) {}

Canvas::Canvas(int width, int height, const Rgb &top, const Rgb &bottom) : Canvas(width, height) {
  for (int y = 0; y < height_; ++y) {
    const float s = height_ > 1 ? float(y) / float(height_ - 1) : 0.0f;
    std::fill_n(color_.begin() + index(0, y), width_, Rgb((1.0f - s) * top + s * bottom));
  }
}

void Canvas::sphere(const Projection &projection, const Vec3 &centre, double radius,
                    const Rgb &color) {
  const Vec3 c = projection.to_camera(centre);
  if (c.z() - radius < kNear) return;
  const Eigen::Vector2d p = projection.to_pixel(c);
  const double r = std::max(0.5, projection.focal() * radius / c.z());  // pixels
  const int x0 = std::max(0, int(std::floor(p.x() - r))), x1 = std::min(width_ - 1, int(p.x() + r));
  const int y0 = std::max(0, int(std::floor(p.y() - r))),
            y1 = std::min(height_ - 1, int(p.y() + r));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const float a = float((x + 0.5 - p.x()) / r), b = float((y + 0.5 - p.y()) / r);
      const float s = a * a + b * b;
      if (s > 1.0f) continue;
      const float nz = std::sqrt(1.0f - s);
      const float depth = float(c.z() - nz * radius);
      float &d = depth_[index(x, y)];
      if (depth >= d) continue;
      d = depth;
      const Eigen::Vector3f normal(a, -b, -nz);
      const float diffuse = std::max(0.0f, normal.dot(kLight));
      const float specular = 0.25f * shininess(std::max(0.0f, normal.dot(kHalfway)));
      color_[index(x, y)] = (color * (kAmbient + (1.0f - kAmbient) * diffuse)).array() + specular;
    }
}

void Canvas::triangle(const Projection &projection, const std::array<Vec3, 3> &corners,
                      const Rgb &color) {
  draw(projection, corners, color, color_, depth_);
}

void Canvas::glass(const Projection &projection, const std::array<Vec3, 3> &corners,
                   const Rgb &color) {
  if (glass_depth_.empty()) {
    glass_color_.resize(color_.size());
    glass_depth_.assign(depth_.size(), std::numeric_limits<float>::infinity());
  }
  draw(projection, corners, color, glass_color_, glass_depth_);
}

void Canvas::glaze(float opacity) {
  for (std::size_t i = 0; i < glass_depth_.size(); ++i)
    if (glass_depth_[i] < depth_[i])
      color_[i] = (1.0f - opacity) * color_[i] + opacity * glass_color_[i];
}

void Canvas::line(const Projection &projection, const Vec3 &a, const Vec3 &b, const Rgb &color,
                  float opacity, int thickness) {
  Vec3 ca = projection.to_camera(a), cb = projection.to_camera(b);
  if (ca.z() < kNear && cb.z() < kNear) return;
  if (ca.z() < kNear) ca += (cb - ca) * ((kNear - ca.z()) / (cb.z() - ca.z()));
  if (cb.z() < kNear) cb += (ca - cb) * ((kNear - cb.z()) / (ca.z() - cb.z()));
  const Eigen::Vector2d pa = projection.to_pixel(ca), pb = projection.to_pixel(cb);
  const int steps = 1 + int(2.0 * (pb - pa).norm());  // half a pixel apart
  if (steps > 4 * (width_ + height_) * 8) return;     // absurdly long on screen: a glancing edge
  for (int k = 0; k <= steps; ++k) {
    const double t = double(k) / steps;
    const Eigen::Vector2d p = (1.0 - t) * pa + t * pb;
    const float depth = float(1.0 / ((1.0 - t) / ca.z() + t / cb.z()));
    const int x0 = int(std::floor(p.x() - 0.5 * thickness)),
              y0 = int(std::floor(p.y() - 0.5 * thickness));
    for (int y = std::max(0, y0); y < std::min(height_, y0 + thickness); ++y)
      for (int x = std::max(0, x0); x < std::min(width_, x0 + thickness); ++x)
        if (depth < depth_[index(x, y)]) {
          Rgb &out = color_[index(x, y)];
          out = (1.0f - opacity) * out + opacity * color;
        }
  }
}

void Canvas::draw(const Projection &projection, const std::array<Vec3, 3> &corners,
                  const Rgb &color, std::vector<Rgb> &colors, std::vector<float> &depths) {
  const std::array<Vec3, 3> c{projection.to_camera(corners[0]), projection.to_camera(corners[1]),
                              projection.to_camera(corners[2])};
  Eigen::Vector3f normal = (c[1] - c[0]).cross(c[2] - c[0]).normalized().cast<float>();
  if (!normal.allFinite()) return;                                              // degenerate
  if (normal.dot((c[0] + c[1] + c[2]).cast<float>()) > 0.0f) normal = -normal;  // face the eye
  const Rgb shade = color * (0.45f + 0.55f * std::max(0.0f, normal.dot(kLight)));
  std::array<Vec3, 4> front;
  const int n = clip_near(c, front);
  for (int k = 1; k + 1 < n; ++k)
    fill(projection, {front[0], front[k], front[k + 1]}, shade, colors, depths);
}

// Edge functions over the pixel centres in the triangle's box; depth from 1/z, which is linear
// in screen space.
void Canvas::fill(const Projection &projection, const std::array<Vec3, 3> &c, const Rgb &shade,
                  std::vector<Rgb> &colors, std::vector<float> &depths) {
  std::array<Eigen::Vector2d, 3> p;
  std::array<double, 3> w;
  for (int k = 0; k < 3; ++k) {
    p[k] = projection.to_pixel(c[k]);
    w[k] = 1.0 / c[k].z();
  }
  auto edge = [](const Eigen::Vector2d &a, const Eigen::Vector2d &b, double x, double y) {
    return (b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x());
  };
  const double area = edge(p[0], p[1], p[2].x(), p[2].y());
  if (std::abs(area) < 1e-12) return;
  const double lo_x = std::min({p[0].x(), p[1].x(), p[2].x()});
  const double hi_x = std::max({p[0].x(), p[1].x(), p[2].x()});
  const double lo_y = std::min({p[0].y(), p[1].y(), p[2].y()});
  const double hi_y = std::max({p[0].y(), p[1].y(), p[2].y()});
  const int x0 = int(std::max(0.0, std::floor(lo_x))), x1 = int(std::min(width_ - 1.0, hi_x));
  const int y0 = int(std::max(0.0, std::floor(lo_y))), y1 = int(std::min(height_ - 1.0, hi_y));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double b0 = edge(p[1], p[2], px, py) / area, b1 = edge(p[2], p[0], px, py) / area;
      const double b2 = 1.0 - b0 - b1;
      if (b0 < 0.0 || b1 < 0.0 || b2 < 0.0) continue;
      const float depth = float(1.0 / (b0 * w[0] + b1 * w[1] + b2 * w[2]));
      float &d = depths[index(x, y)];
      if (depth >= d) continue;
      d = depth;
      colors[index(x, y)] = shade;
    }
}

Canvas Canvas::downsampled(int factor) const {
  Canvas out(width_ / factor, height_ / factor);
  const float weight = 1.0f / float(factor * factor);
  for (int y = 0; y < out.height_; ++y)
    for (int x = 0; x < out.width_; ++x) {
      Rgb sum = Rgb::Zero();
      for (int j = 0; j < factor; ++j)
        for (int i = 0; i < factor; ++i) sum += at(factor * x + i, factor * y + j);
      out.color_[out.index(x, y)] = weight * sum;
    }
  return out;
}

}  // namespace hydrolink::render
