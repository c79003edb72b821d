#include "hydrolink/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hydrolink::render {
namespace {

// Rows right, up, forward; up is as close to world z as the view direction allows.
Eigen::Matrix3d basis_looking_along(const Vec3 &direction) {
  const Vec3 forward = direction.normalized();
  Vec3 right = forward.cross(Vec3::UnitZ());
  if (right.norm() < 1e-9) right = Vec3::UnitX();  // looking straight up or down
  right.normalize();
  Eigen::Matrix3d basis;
  basis.row(0) = right;
  basis.row(1) = right.cross(forward);
  basis.row(2) = forward;
  return basis;
}

double half_fov_tangent(double fov_degrees) {
  return std::tan(0.5 * fov_degrees * std::numbers::pi / 180.0);
}

}  // namespace

Camera fit_camera(const Bounds &bounds, const Vec3 &direction, double fov_degrees, double aspect) {
  constexpr double kMargin = 0.92;  // share of the half-width the box may fill
  const Eigen::Matrix3d basis = basis_looking_along(direction);
  const Vec3 centre = 0.5 * (bounds.min + bounds.max);
  const double tan_v = kMargin * half_fov_tangent(fov_degrees), tan_h = tan_v * aspect;
  // A corner at camera offset (x, y, z) from the centre is inside when |x| <= tan_h (z + d) and
  // |y| <= tan_v (z + d), d being the eye's distance from the centre.
  double distance = 1e-3 + 0.1 * (bounds.max - bounds.min).norm();
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p((corner & 1) ? bounds.max.x() : bounds.min.x(),
                 (corner & 2) ? bounds.max.y() : bounds.min.y(),
                 (corner & 4) ? bounds.max.z() : bounds.min.z());
    const Vec3 c = basis * (p - centre);
    distance =
        std::max({distance, std::abs(c.x()) / tan_h - c.z(), std::abs(c.y()) / tan_v - c.z()});
  }
  return {centre - distance * basis.row(2).transpose(), centre, fov_degrees};
}

Projection::Projection(const Camera &camera, int width, int height)
    : basis_(basis_looking_along(camera.target - camera.eye)),
      eye_(camera.eye),
      focal_(0.5 * height / half_fov_tangent(camera.fov_degrees)),
      cx_(0.5 * width),
      cy_(0.5 * height) {}

}  // namespace hydrolink::render
