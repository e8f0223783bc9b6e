#pragma once
// Tait equation of state, P = B ((rho/rho0)^gamma - 1) with B = c0^2 rho0 / gamma, and the local
// sound speed c = c0 (rho/rho0)^((gamma-1)/2) that follows from dP/drho.
#include <cmath>

namespace sph {

struct Tait {
  double rho0, gamma, c0, B;

  Tait(double referenceDensity, double polytropicIndex, double speedOfSound)
      : rho0(referenceDensity),
        gamma(polytropicIndex),
        c0(speedOfSound),
        B(speedOfSound * speedOfSound * referenceDensity / polytropicIndex) {}

  // gamma = 7 (water) by multiplication: pow() was a tenth of the run time.
  double pressure(double rho) const {
    const double x = rho / rho0;
    if (gamma == 7.0) {
      const double x3 = x * x * x;
      return B * (x3 * x3 * x - 1.0);
    }
    return B * (std::pow(x, gamma) - 1.0);
  }
  double soundSpeed(double rho) const {
    const double x = rho / rho0;
    if (gamma == 7.0) return c0 * (x * x * x);
    return c0 * std::pow(x, 0.5 * (gamma - 1.0));
  }
  // Inverse: the density that gives pressure p (hydrostatic initialisation).
  double density(double p) const { return rho0 * std::pow(1.0 + p / B, 1.0 / gamma); }
  // Elastic energy per unit mass, integral of P/rho^2 from rho0 to rho (closed form).
  double internalEnergy(double rho) const {
    const double x = rho / rho0;
    return B / rho0 * ((std::pow(x, gamma - 1.0) - 1.0) / (gamma - 1.0) + 1.0 / x - 1.0);
  }
};

}  // namespace sph
