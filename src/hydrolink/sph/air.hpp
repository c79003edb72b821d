// The air around the fluid, one for the whole world (<air> inside the plugin element): what the
// air drag force (forces/air_drag.hpp) pushes the fluid with. Its presence turns the drag on.
#pragma once

#include "hydrolink/parameter.hpp"
#include "hydrolink/sph/types.hpp"

namespace hydrolink::sph {

inline constexpr Parameter kAirDensity{"density", "kg/m³", 1.2, kPositive,
                                       "Density of the air (1.2 at 20 °C, sea level)."};
inline constexpr Parameter kAirViscosity{"viscosity", "m²/s", 1.5e-5, kPositive,
                                         "Kinematic viscosity of the air (1.5e-5 at 20 °C)."};
inline constexpr Parameter kAirParameters[] = {kAirDensity, kAirViscosity};

struct AirModel {
  bool present = false;            // no <air>: no drag
  float density = 1.2f;            // kg/m^3
  float viscosity = 1.5e-5f;       // kinematic, m^2/s
  Vec3f velocity = Vec3f::Zero();  // the wind, m/s, the same everywhere
};

}  // namespace hydrolink::sph
