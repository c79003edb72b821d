// A non-pressure force: a stage of the step that owns its parameters (kTable) and data, and
// reports its own reaction on boundary owners when it acts on fluid-boundary pairs (see
// Stage). forces/registry.cpp lists them in the order the step applies them.
#pragma once

#include "hydrolink/parameter.hpp"
#include "hydrolink/sph/stage.hpp"

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hydrolink::sph {

class Force : public Stage {
 public:
  // Adds the force's acceleration to particles.a (integrated by the velocity prediction), or
  // changes particles.v directly (a velocity filter such as XSPH).
  virtual void apply(StepContext &ctx) = 0;
  // After the velocity prediction, with this step's dt: where an implicit force solves for the
  // new velocities (implicit viscosity).
  virtual void correct_velocity(StepContext &) {}
  // What the force derived from its parameters, for `info`; empty when nothing.
  virtual std::string describe() const { return {}; }

 protected:
  using Stage::Stage;
};

struct ForceEntry {
  std::string_view name;
  std::string_view doc;
  ParameterTable parameters;
  // Null when the world leaves the force off.
  std::unique_ptr<Force> (*make)(const FluidModel &);
};

std::span<const ForceEntry> forces();
// The forces the world turns on, in the order of forces().
std::vector<std::unique_ptr<Force>> make_forces(const FluidModel &model);

}  // namespace hydrolink::sph
