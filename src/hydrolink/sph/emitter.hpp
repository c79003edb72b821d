// Inflow: an opening that pushes fluid out along its own +z at a fixed speed, as the nozzle of a
// printer or the end of a pipe. The opening is sampled on the fluid's square lattice of spacing
// s = 2 r; a layer of those points leaves every d / v seconds, with the layer spacing
//   d = n V / A   (n points per layer, V = m / rho0 the volume of one particle, A the area)
// chosen so that the mass flux is exactly rho0 A v whatever the lattice makes of the area. Layer
// k leaves at t_k = start + k d / v; emitted at time t it is placed (t - t_k) v downstream, so
// the layers are d apart however the steps fall.
//
// Until it is two spacings (one kernel support) past the opening a layer is driven: put back on
// its path at the jet's velocity before each step, as the fluid in a nozzle is by the pump behind
// it. The fluid ahead is then pushed out of the way however it is blocked (the bead under a
// nozzle close to a plate), so the flux stays rho0 A v. The pump's reaction, like the jet's
// thrust, is not applied to the emitter's link.
#pragma once

#include "hydrolink/sph/particles.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace hydrolink::sph {

// Where the emitter is and how its frame moves (a link's, or the world's at rest).
struct EmitterMotion {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // the emitter frame, world
  Vec3 velocity = Vec3::Zero();                            // of the frame's origin
  Vec3 angular_velocity = Vec3::Zero();
};

struct EmitterModel {
  enum class Opening { circle, box };
  // The lattice points of the opening in the emitter's xy plane, centred on its origin.
  std::vector<Eigen::Vector2d> points;
  double area = 0.0;           // of the opening, m^2
  double layer_spacing = 0.0;  // d, m
  double speed = 0.0;          // v, m/s along the emitter's +z
  double start_time = 0.0, end_time = 0.0;
  float mass = 0.0f, rest_density = 0.0f, viscosity = 0.0f;
  std::uint8_t phase = 0;

  double drive_length = 0.0;  // m past the opening that a layer is driven

  // The layers that have left by `time`.
  std::uint64_t layers_due(double time) const;
  // How far layer k is past the opening at `time`, on its driven path.
  double offset(std::uint64_t k, double time) const;
  // Position and velocity, world frame, of point q of a layer `offset` past the opening.
  void place(const Eigen::Vector2d &q, double offset, const EmitterMotion &motion, Vec3 &x,
             Vec3 &v) const;
  // Appends to `out` layers first .. last - 1 as they stand at `time`.
  void emit(std::uint64_t first, std::uint64_t last, double time, const EmitterMotion &motion,
            FluidParticles &out) const;
};

// The opening's points on the lattice of spacing s: a circle of diameter size.x() (size.y()
// unused) or a size.x() by size.y() rectangle, each at least one spacing across, so that it
// holds at least one point. Particles of the phase have mass `mass` and rest density rho0.
EmitterModel make_emitter(EmitterModel::Opening opening, const Eigen::Vector2d &size, double s,
                          float mass, float rest_density);

}  // namespace hydrolink::sph
