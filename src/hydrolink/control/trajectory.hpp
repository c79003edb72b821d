// A joint's path through time-stamped waypoints: before the first it holds the first position,
// after the last the last one.
//  - linear: straight between waypoints (the velocity jumps at each).
//  - cubic: piecewise cubic Hermite, C1, with the monotone slopes of Fritsch & Carlson (1980,
//    "Monotone piecewise cubic interpolation", SIAM J. Numer. Anal. 17(2)) in the weighted
//    harmonic-mean form of Fritsch & Butland (1984): it never overshoots a waypoint, so a path
//    whose waypoints respect the joint's limits respects them throughout, and it starts and
//    stops at rest (zero slope at the first and last waypoints).
#pragma once

#include <vector>

namespace hydrolink::control {

enum class Interpolation { linear, cubic };

class Trajectory {
 public:
  // times strictly increasing, as many as positions, at least one.
  Trajectory(std::vector<double> times, std::vector<double> positions, Interpolation interpolation);
  double position(double t) const;  // rad or m
  double velocity(double t) const;  // rad/s or m/s

 private:
  // The segment [k, k + 1] holding t, or -1 before the first waypoint and n - 1 after the last.
  int segment(double t) const;

  std::vector<double> t_, q_;
  std::vector<double> slope_;  // dq/dt at each waypoint
  Interpolation interpolation_;
};

}  // namespace hydrolink::control
