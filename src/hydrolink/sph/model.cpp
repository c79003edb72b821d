#include "hydrolink/sph/model.hpp"

#include "hydrolink/sph/forces/force.hpp"
#include "hydrolink/sph/solvers/registry.hpp"

#include <algorithm>

namespace hydrolink::sph {

namespace {

void append_new(std::vector<Parameter> &out, ParameterTable table) {
  for (const Parameter &p : table)
    if (std::none_of(out.begin(), out.end(), [&](const Parameter &o) { return o.name == p.name; }))
      out.push_back(p);
}

}  // namespace

std::vector<std::string_view> kernel_names() { return {"cubic", "wendland"}; }

std::vector<Parameter> plugin_parameters() {
  std::vector<Parameter> out;
  append_new(out, kStepParameters);
  for (const PressureSolverEntry &s : pressure_solvers()) append_new(out, s.parameters);
  for (const ForceEntry &f : forces()) append_new(out, f.parameters);
  return out;
}

std::vector<Parameter> parameters_used(std::string_view solver) {
  std::vector<Parameter> out;
  append_new(out, kStepParameters);
  append_new(out, pressure_solver(solver).parameters);
  for (const ForceEntry &f : forces()) append_new(out, f.parameters);
  return out;
}

FluidModel make_fluid_model(const ParameterValues &values, const Vec3f &gravity) {
  FluidModel m;
  m.particle_radius = static_cast<float>(values.number(kParticleRadius));
  const float support = m.support();
  const std::string kernel = values.choice(kKernel);
  m.kernel = kernel == "wendland" ? AnyKernel(WendlandKernel(support)) : CubicKernel(support);
  m.solver = values.choice(kSolver);
  m.cfl = static_cast<float>(values.number(kCfl));
  m.min_time_step = static_cast<float>(values.number(kMinTimeStep));
  m.max_time_step = static_cast<float>(values.number(kMaxTimeStep));
  m.gravity = gravity;
  m.parameters = values;
  return m;
}

}  // namespace hydrolink::sph
