#pragma once
// Tait equation of state, P = B ((rho/rho0)^gamma - 1) with B = c0^2 rho0 / gamma, and the local
// sound speed c = c0 (rho/rho0)^((gamma-1)/2) that follows from dP/drho.
#include <array>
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
  // Elastic energy per unit mass, the integral of P/rho^2 from rho0 to rho (closed form):
  //   e = B/rho0 ((x^(gamma-1) - 1)/(gamma-1) + 1/x - 1),  x = rho/rho0,
  // evaluated as B/rho0 (g((gamma-1) u)/(gamma-1) + g(-u)) with u = ln x and
  // g(y) = e^y - 1 - y >= 0: the same function, but a sum of two positive terms. The first form
  // cancels near rho0, where e ~ gamma/2 (B/rho0) (x-1)^2 while its terms are ~ (B/rho0)|x-1|
  // (a relative error of ~1e-16/(x-1)^2: 1e-10 at |x-1| = 1e-3, as in water at rest, 1e-4 at
  // 1e-6, near its surface); this one keeps full precision at any density.
  double internalEnergy(double rho) const {
    const double u = std::log1p((rho - rho0) / rho0);
    const double a = gamma - 1.0;
    return B / rho0 * ((a != 0.0 ? expm1MinusLinear(a * u) / a : 0.0) + expm1MinusLinear(-u));
  }

  // e^y - 1 - y without cancellation: its Taylor series for |y| <= 1/2 (terms to y^20, the
  // next below 1e-23 relative), else directly (e^y - 1 and y cancel by a factor 5 at most).
  static double expm1MinusLinear(double y) {
    if (std::abs(y) > 0.5) return std::expm1(y) - y;
    // Horner for sum_{k>=2} y^k / k! = y^2 (1/2! + y (1/3! + y (...))).
    static constexpr auto inverseFactorial = [] {
      std::array<double, 21> c{};
      double f = 1.0;
      for (int k = 1; k <= 20; ++k) {
        f *= k;  // exact up to 18!; 19! and 20! round at 1e-16
        c[k] = 1.0 / f;
      }
      return c;
    }();
    double s = 0.0;
    for (int k = 20; k >= 2; --k) s = inverseFactorial[k] + y * s;
    return y * y * s;
  }
};

}  // namespace sph
