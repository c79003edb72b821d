// A pinhole camera with z up, as in Gazebo, and the projection of world points into an image.
#pragma once

#include "hydrolink/types.hpp"

#include <Eigen/Geometry>

#include <limits>

namespace hydrolink::render {

struct Camera {
  Vec3 eye{1.0, -1.0, 1.0};
  Vec3 target{0.0, 0.0, 0.0};
  double fov_degrees = 40.0;  // vertical
};

// The axis-aligned box a picture must show.
struct Bounds {
  Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max = -min;
  void add(const Vec3 &p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void add(const Bounds &b) {
    min = min.cwiseMin(b.min);
    max = max.cwiseMax(b.max);
  }
  bool empty() const { return !(min.array() <= max.array()).all(); }
};

// The camera looking along `direction` at the centre of `bounds`, as close as it can be with all
// eight corners in the picture, less a margin.
Camera fit_camera(const Bounds &bounds, const Vec3 &direction, double fov_degrees, double aspect);

// Camera coordinates: x right, y up, z the depth along the view direction. Pixel coordinates: x
// right, y down, pixel (i, j) covering [i, i + 1) x [j, j + 1).
class Projection {
 public:
  Projection(const Camera &camera, int width, int height);
  Vec3 to_camera(const Vec3 &world) const { return basis_ * (world - eye_); }
  // For z > 0 only.
  Eigen::Vector2d to_pixel(const Vec3 &c) const {
    return {cx_ + focal_ * c.x() / c.z(), cy_ - focal_ * c.y() / c.z()};
  }
  double focal() const { return focal_; }  // pixels per unit of x / z

 private:
  Eigen::Matrix3d basis_;  // rows: right, up, forward
  Vec3 eye_;
  double focal_, cx_, cy_;
};

}  // namespace hydrolink::render
