#pragma once
// Symplectic position-Verlet scheme (Leimkuhler et al. 1996; DualSPHysics' "Symplectic"), two
// force evaluations per step, second order and time-reversible for the inviscid part:
//   predict to the half step with the rates at t:   x* = x^n + dt/2 (v^n + xsph^n),
//                                                   v* = v^n + dt/2 a^n, rho* = rho^n + dt/2 D^n
//   correct with the rates at the half step:        v^(n+1) = v^n + dt a*
//                                                   x^(n+1) = x* + dt/2 (v^(n+1) + xsph*)
//                                                   rho^(n+1) = rho^n (2 - eps) / (2 + eps),
//                                                   eps = -(D* / rho*) dt
// for fluid particles. Boundary particles integrate density the same way (never below rho0);
// their positions and velocities are placed by their bodies' poses at the half step and at the
// end of the step.
#include <algorithm>
#include <vector>

#include "models/rates.h"
#include "motion/motion.h"
#include "particles/particleSet.h"

namespace sph {

template <int Dim>
class Symplectic {
 public:
  static constexpr int evaluationsPerStep = 2;
  static constexpr const char* name = "symplectic";

  // Advances p by dt; rates are the rates at the current state on entry, and evaluate(x, v,
  // rho, rates) replaces them with those at the half step.
  template <typename Evaluate>
  void advance(ParticleSet<Dim>& p, Rates<Dim>& rates, double dt,
               const BoundaryStep<Dim>& boundaries, Evaluate&& evaluate) {
    const std::size_t n = p.size();
    xp_.resize(n);
    vp_.resize(n);
    rhop_.resize(n);
    if (rates.xsph.empty()) {
      predict<false>(p, rates, 0.5 * dt, boundaries);
    } else {
      predict<true>(p, rates, 0.5 * dt, boundaries);
    }
    evaluate(xp_, vp_, rhop_, rates);
    if (rates.xsph.empty()) {
      correct<false>(p, rates, dt, boundaries);
    } else {
      correct<true>(p, rates, dt, boundaries);
    }
  }

 private:
  template <bool WithXsph>
  void predict(const ParticleSet<Dim>& p, const Rates<Dim>& rates, double half,
               const BoundaryStep<Dim>& boundaries) {
    const long n = static_cast<long>(p.size());
#pragma omp parallel for schedule(static)
    for (long ii = 0; ii < n; ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const double rho = p.density[i] + half * rates.densityRate[i];
      if (p.kind[i] == Kind::fluid) {
        Vec<Dim> drift = p.velocity[i];
        if constexpr (WithXsph) drift += rates.xsph[i];
        xp_[i] = p.position[i] + half * drift;
        vp_[i] = p.velocity[i] + half * rates.acceleration[i];
        rhop_[i] = rho;
      } else {
        rhop_[i] = std::max(rho, boundaries.rho0);
        boundaries.half.place(p.body[i], p.referencePosition[i], xp_[i], vp_[i]);
      }
    }
  }

  // Each particle reads its own predicted values and writes its own state.
  template <bool WithXsph>
  void correct(ParticleSet<Dim>& p, const Rates<Dim>& ratesHalf, double dt,
               const BoundaryStep<Dim>& boundaries) {
    const long n = static_cast<long>(p.size());
    const double half = 0.5 * dt;
#pragma omp parallel for schedule(static)
    for (long ii = 0; ii < n; ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const double eps = -ratesHalf.densityRate[i] / rhop_[i] * dt;
      const double rho = p.density[i] * (2.0 - eps) / (2.0 + eps);
      if (p.kind[i] == Kind::fluid) {
        const Vec<Dim> v = p.velocity[i] + dt * ratesHalf.acceleration[i];
        Vec<Dim> drift = v;
        if constexpr (WithXsph) drift += ratesHalf.xsph[i];
        p.position[i] = xp_[i] + half * drift;
        p.velocity[i] = v;
        p.density[i] = rho;
      } else {
        p.density[i] = std::max(rho, boundaries.rho0);
        boundaries.end.place(p.body[i], p.referencePosition[i], p.position[i], p.velocity[i]);
      }
    }
  }

  std::vector<Vec<Dim>> xp_, vp_;
  std::vector<double> rhop_;
};

}  // namespace sph
