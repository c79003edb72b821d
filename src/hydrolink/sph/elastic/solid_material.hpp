// A solid's material: the parameters of one <solid> element (sph/elastic/elastic_solids.hpp).
#pragma once

#include "hydrolink/parameter.hpp"

namespace hydrolink::sph {

inline constexpr Parameter kSolidDensity{"density", "kg/m³", 1000, kPositive,
                                         "Density of the solid at rest."};
inline constexpr Parameter kYoungModulus{
    "young_modulus", "Pa", std::numeric_limits<double>::quiet_NaN(), kPositive,
    "Young's modulus E (soft rubber: 1e6 to 1e7, silicone: 1e5 to 1e6)."};
inline constexpr Parameter kPoissonRatio{
    "poisson_ratio", "", 0.3, {-1, 0.5, true, true}, "Poisson's ratio nu (rubber: 0.45 to 0.49)."};
inline constexpr Parameter kSolidDamping{
    "damping", "1/s", 0, kNonNegative,
    "Mass-proportional damping c: each particle's velocity decays as exp(-c t) when nothing else "
    "acts. 0: none besides the implicit time step's."};
inline constexpr Parameter kGridDamping{
    "grid_damping", "", 0.5, kNonNegative,
    "Damping ratio, by stiffness-proportional (Rayleigh) damping, of the fastest vibration "
    "the particles carry: angular frequency 2 c / (2 r), c the solid's P-wave speed, r the "
    "particle radius. A vibration of angular frequency w is damped at this ratio times w over "
    "that frequency, so a solid's bending and swinging, resolved by many particles, barely "
    "feel it, while the particle-scale vibrations that the fluid's impacts excite die out in a "
    "few steps."};
inline constexpr Parameter kStepDissipation{
    "step_dissipation",
    "",
    0.2,
    {0, 1, false, true},
    "Fraction of its amplitude that a vibration too fast for the time step loses in each step "
    "(the theta method's, theta = 1 / (2 - this)). Stiff solids landing on a wall excite such "
    "vibrations, and undamped they grew. A bending resolved by 100 steps a period loses about 2 "
    "% of its swing a period to it; 0 keeps the energy-conserving trapezoidal rule."};
inline constexpr Parameter kZeroEnergyStiffness{
    "zero_energy_stiffness", "", 0.1, kNonNegative,
    "Weight, relative to E, of the energy that holds each neighbour where the particle's "
    "deformation gradient puts it (Kugelstadt et al. 2021): it suppresses the zigzag modes "
    "that the SPH deformation gradient does not see."};
inline constexpr Parameter kSolidTolerance{
    "solver_tolerance",
    "",
    1e-6,
    {0, 1, true, true},
    "Relative residual at which the implicit elastic solve (conjugate gradients) stops."};

inline constexpr Parameter kSolidFriction{
    "friction", "", 0, kNonNegative,
    "Coulomb friction coefficient mu of the solid against the static walls, the links and "
    "other solids: the tangential impulse at a contact is at most mu times the normal one. A "
    "contact takes the smaller of this and its collision's <surface><friction><ode><mu> (1 "
    "unless given), or the other solid's <friction>, as DART combines two surfaces'. 0: "
    "frictionless (the contact Hertz's theory assumes)."};
inline constexpr Parameter kCreepSpeed{
    "creep_speed", "m/s", 1e-3, kPositive,
    "Slip speed below which the friction is proportional to the slip instead of mu times the "
    "normal force (a regularised Coulomb law): a contact that should stick creeps at less than "
    "this."};

inline constexpr Parameter kSolidParameters[] = {
    kSolidDensity,    kYoungModulus,        kPoissonRatio,   kSolidDamping,  kGridDamping,
    kStepDissipation, kZeroEnergyStiffness, kSolidTolerance, kSolidFriction, kCreepSpeed};

}  // namespace hydrolink::sph
