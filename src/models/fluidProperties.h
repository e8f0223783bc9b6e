#pragma once
// constant/fluidProperties: reference density, Tait exponent, speed of sound, gravity,
// kinematic viscosity.
#include <array>
#include <string>

#include "core/dictionary.h"
#include "models/tait.h"

namespace sph {

struct FluidProperties {
  double rho0 = 1000.0;
  double gamma = 7.0;
  double c0 = 0.0;  // effective speed of sound (m/s)
  double nu = 1.0e-6;  // kinematic viscosity (m^2/s), for the laminar viscosity model
  std::array<double, 3> g{0.0, 0.0, -9.81};
  std::string c0Origin;  // how c0 was obtained, for the log

  Tait equationOfState() const { return Tait(rho0, gamma, c0); }
  double gravityMagnitude() const;
};

// Reads the dictionary. c0 is given directly (`c0`) or as `c0Coefficient` x sqrt(|g| H) with H
// the deepest water column of the case (referenceDepth, from the particles). In 2D (the x-z
// plane) g must have no y component.
FluidProperties readFluidProperties(const Dictionary& dict, double referenceDepth, int dimension);

}  // namespace sph
