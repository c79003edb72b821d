#include "hydrolink/io/frames.hpp"

namespace hydrolink::io {

FluidFrame fluid_frame(const sph::FluidParticles &particles, double time, double particle_radius) {
  FluidFrame f{time,
               particle_radius,
               particles.x,
               particles.v,
               particles.density,
               particles.pressure,
               particles.id,
               std::vector<std::int32_t>(particles.phase.begin(), particles.phase.end())};
  return f;
}

}  // namespace hydrolink::io
