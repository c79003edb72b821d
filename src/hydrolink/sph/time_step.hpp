// Time step stage: the CFL condition dt = cfl * 2r / max(|v_i + dt a_i|, |v_b|) within the model's
// bounds, and the divergence check (a NaN, or a speed the minimum time step cannot follow).
#pragma once

#include "hydrolink/sph/step_context.hpp"

#include <stdexcept>
#include <string>

namespace hydrolink::sph {

// A run that has blown up: thrown by the time step stage (a NaN, or a speed the minimum time
// step cannot follow) and by the driver's DivergenceWatch. what() says when, where and which
// check caught it.
class DivergenceError : public std::runtime_error {
 public:
  // check: a short name of the check ("speed", "wall", "energy", "time step"); detail: what it
  // found, naming the particle or body and where.
  DivergenceError(double time, std::string check, const std::string &detail);
  double time;
  std::string check;
};

// Returns the new time step and records in ctx.stats which bound decided it; `bound` is the
// pressure solver's own limit and `limit` the caller's (e.g. to land on the next output frame).
// Throws DivergenceError.
float choose_time_step(const StepContext &ctx, float bound, float limit, double time);

}  // namespace hydrolink::sph
