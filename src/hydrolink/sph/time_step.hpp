// Time step stage: the CFL condition dt = cfl * 2r / max(|v_i + dt a_i|, |v_b|) within the model's
// bounds, and the divergence check (a NaN, or a speed the minimum time step cannot follow).
#pragma once

#include "hydrolink/sph/step_context.hpp"

#include <stdexcept>
#include <string>

namespace hydrolink::sph {

class DivergenceError : public std::runtime_error {
 public:
  DivergenceError(double time, std::int32_t id, const Vec3f &x, float speed, float limit);
  double time;
  std::int32_t particle;
  Vec3f position;
  float speed;
};

// Returns the new time step; `bound` is the pressure solver's own limit and `limit` the
// caller's (e.g. to land on the next output frame). Throws DivergenceError.
float choose_time_step(const StepContext &ctx, float bound, float limit, double time);

}  // namespace hydrolink::sph
