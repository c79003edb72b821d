#include "hydrolink/sph/solvers/registry.hpp"

#include "hydrolink/sph/solvers/dfsph.hpp"
#include "hydrolink/sph/solvers/iisph.hpp"
#include "hydrolink/sph/solvers/wcsph.hpp"

#include <stdexcept>
#include <string>

namespace hydrolink::sph {
namespace {

template <class Solver>
constexpr PressureSolverEntry entry() {
  return {Solver::kName, Solver::kDoc, Solver::kTable,
          [](const FluidModel &model, const FluidParticles &particles)
              -> std::unique_ptr<PressureSolver> {
            return std::make_unique<Solver>(model, particles);
          }};
}

// The first is the default.
constexpr PressureSolverEntry kSolvers[] = {entry<Dfsph>(), entry<Wcsph>(), entry<Iisph>()};

}  // namespace

std::span<const PressureSolverEntry> pressure_solvers() { return kSolvers; }

std::vector<std::string_view> pressure_solver_names() {
  std::vector<std::string_view> names;
  for (const PressureSolverEntry &e : kSolvers) names.push_back(e.name);
  return names;
}

const PressureSolverEntry &pressure_solver(std::string_view name) {
  for (const PressureSolverEntry &e : kSolvers)
    if (e.name == name) return e;
  throw std::out_of_range("no pressure solver named '" + std::string(name) + "'");
}

}  // namespace hydrolink::sph
