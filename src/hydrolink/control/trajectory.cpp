#include "hydrolink/control/trajectory.hpp"

#include <algorithm>

namespace hydrolink::control {
namespace {

// Fritsch-Butland slope at an inner waypoint between secants d0 (over h0) and d1 (over h1).
double monotone_slope(double h0, double d0, double h1, double d1) {
  if (d0 * d1 <= 0.0) return 0.0;  // a local extremum or a flat side: stop there
  return 3.0 * (h0 + h1) / ((2.0 * h1 + h0) / d0 + (h1 + 2.0 * h0) / d1);
}

}  // namespace

Trajectory::Trajectory(std::vector<double> times, std::vector<double> positions,
                       Interpolation interpolation)
    : t_(std::move(times)),
      q_(std::move(positions)),
      slope_(t_.size(), 0.0),
      interpolation_(interpolation) {
  for (std::size_t k = 1; k + 1 < t_.size(); ++k) {
    const double h0 = t_[k] - t_[k - 1], h1 = t_[k + 1] - t_[k];
    slope_[k] = monotone_slope(h0, (q_[k] - q_[k - 1]) / h0, h1, (q_[k + 1] - q_[k]) / h1);
  }
}

int Trajectory::segment(double t) const {
  const auto after = std::upper_bound(t_.begin(), t_.end(), t);
  return static_cast<int>(after - t_.begin()) - 1;
}

double Trajectory::position(double t) const {
  const int k = segment(t);
  if (k < 0) return q_.front();
  if (k + 1 >= static_cast<int>(t_.size())) return q_.back();
  const double h = t_[k + 1] - t_[k], s = (t - t_[k]) / h;
  if (interpolation_ == Interpolation::linear) return q_[k] + s * (q_[k + 1] - q_[k]);
  // Cubic Hermite basis.
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * q_[k] + (s3 - 2 * s2 + s) * h * slope_[k] +
         (-2 * s3 + 3 * s2) * q_[k + 1] + (s3 - s2) * h * slope_[k + 1];
}

double Trajectory::velocity(double t) const {
  const int k = segment(t);
  if (k < 0 || k + 1 >= static_cast<int>(t_.size())) return 0.0;
  const double h = t_[k + 1] - t_[k], s = (t - t_[k]) / h;
  if (interpolation_ == Interpolation::linear) return (q_[k + 1] - q_[k]) / h;
  const double s2 = s * s;
  return ((6 * s2 - 6 * s) * q_[k] + (-6 * s2 + 6 * s) * q_[k + 1]) / h +
         (3 * s2 - 4 * s + 1) * slope_[k] + (3 * s2 - 2 * s) * slope_[k + 1];
}

}  // namespace hydrolink::control
