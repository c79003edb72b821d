// The pressure solvers a world can name in <solver>. Adding one: a class in this folder with
// kName, kDoc, kTable (its parameters) and a constructor (const FluidModel &, const
// FluidParticles &), and one line in registry.cpp.
#pragma once

#include "hydrolink/sph/solvers/pressure_solver.hpp"

#include <memory>
#include <span>
#include <string_view>
#include <vector>

namespace hydrolink::sph {

struct PressureSolverEntry {
  std::string_view name;
  std::string_view doc;
  ParameterTable parameters;
  std::unique_ptr<PressureSolver> (*make)(const FluidModel &, const FluidParticles &);
};

std::span<const PressureSolverEntry> pressure_solvers();
std::vector<std::string_view> pressure_solver_names();
// Throws std::out_of_range for a name not registered (the world reader checks names first).
const PressureSolverEntry &pressure_solver(std::string_view name);

}  // namespace hydrolink::sph
