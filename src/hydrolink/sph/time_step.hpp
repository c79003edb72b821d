// Time step stage: the CFL condition dt = cfl * 2r / max(|v_i + dt a_i|, |v_b|) within the model's
// bounds, and the divergence check (a NaN, or a speed the minimum time step cannot follow).
//
// Under gravity the step is also bounded by kGravityStepFactor sqrt(2r / |g|), the force
// condition of explicit SPH (Monaghan 1992, "Smoothed particle hydrodynamics", ARA&A 30:
// dt <= lambda sqrt(h / |a|)) with the acceleration a fluid at rest is held against. The CFL
// condition alone lets a still fluid take max_time_step whatever the particle size, and a still
// tank blows up above about 0.15 sqrt(2r / g) (5 ms at r = 5 mm, 4.5 ms at r = 2.5 mm), while
// 0.1 and 0.125 sqrt(2r / g) kept tanks at r = 2.5, 5 and 10 mm at rest (docs/reliability.md).
// 0.125 is the larger of the two: at 0.1 the validation figures moved (the held sphere's
// buoyancy by 3.5 %, through the per-step XSPH smoothing and tolerances).
#pragma once

#include "hydrolink/sph/step_context.hpp"

#include <stdexcept>
#include <string>

namespace hydrolink::sph {

// A run that has blown up: thrown by the time step stage (a NaN, or a speed the minimum time
// step cannot follow) and by the driver's DivergenceWatch. what() says when, where and which
// check caught it.
inline constexpr float kGravityStepFactor = 0.125f;

class DivergenceError : public std::runtime_error {
 public:
  // check: a short name of the check ("speed", "wall", "energy", "energy budget", "time step");
  // detail: what it found, naming the particle or body and where.
  DivergenceError(double time, std::string check, const std::string &detail);
  double time;
  std::string check;
};

// kGravityStepFactor sqrt(2r / |g|); infinity without gravity.
float gravity_time_step(const FluidModel &model);
// The capillary condition of explicit surface tension (Brackbill, Kothe & Zemach 1992):
// sqrt(rho0 (2r)^3 / (2 pi sigma)), the shortest over the fluids with a <surface_tension>;
// infinity without one.
float capillary_time_step(const FluidModel &model);

// Returns the new time step and records in ctx.stats which bound decided it; `bound` is the
// pressure solver's own limit and `limit` the caller's, of kind `limit_kind` (output: to land
// on the next output frame; solids). Throws DivergenceError.
float choose_time_step(const StepContext &ctx, float bound, float limit, TimeStepBound limit_kind,
                       double time);

}  // namespace hydrolink::sph
