#pragma once
// Predictor-corrector time scheme as in SPHysics (two force evaluations per step):
//   predict a half step with the rates at t:      y* = y^n + dt/2 f(y^n)
//   correct with the rates at the half step:      y^ = y^n + dt/2 f(y*)
//   and extrapolate:                              y^(n+1) = 2 y^ - y^n
// for position (velocity plus XSPH correction), velocity and density of fluid particles.
// Boundary particles integrate density only (never below rho0); their positions and
// velocities are placed by their bodies' poses at the half step and at the end of the step.
#include <algorithm>
#include <vector>

#include "models/rates.h"
#include "motion/motion.h"
#include "particles/particleSet.h"

namespace sph {

template <int Dim>
class PredictorCorrector {
 public:
  static constexpr int evaluationsPerStep = 2;
  static constexpr const char* name = "predictorCorrector";

  // Advances p by dt. rates are the rates at the current state (the evaluation that chose dt)
  // on entry; evaluate(x, v, rho, rates) replaces them with those at the predicted state.
  template <typename Evaluate>
  void advance(ParticleSet<Dim>& p, Rates<Dim>& rates, double dt,
               const BoundaryStep<Dim>& boundaries, Evaluate&& evaluate) {
    const std::size_t n = p.size();
    xp_.resize(n);
    vp_.resize(n);
    rhop_.resize(n);
    const double half = 0.5 * dt;
    update(p, rates, p.velocity, half, boundaries.half, boundaries.rho0, xp_, vp_, rhop_, false);
    evaluate(xp_, vp_, rhop_, rates);
    update(p, rates, vp_, half, boundaries.end, boundaries.rho0, p.position, p.velocity,
           p.density, true);
  }

 private:
  // Without XSPH the rates carry no correction (empty), and the update loop has no term for it.
  static void update(const ParticleSet<Dim>& p, const Rates<Dim>& rates,
                     const std::vector<Vec<Dim>>& vAtRates, double step,
                     const BodyPoses<Dim>& poses, double rho0, std::vector<Vec<Dim>>& xOut,
                     std::vector<Vec<Dim>>& vOut, std::vector<double>& rhoOut, bool extrapolate) {
    if (rates.xsph.empty()) {
      update<false>(p, rates, vAtRates, step, poses, rho0, xOut, vOut, rhoOut, extrapolate);
    } else {
      update<true>(p, rates, vAtRates, step, poses, rho0, xOut, vOut, rhoOut, extrapolate);
    }
  }

  // y_out = y^n + step f, or with extrapolate 2 (y^n + step f) - y^n. vAtRates is the velocity
  // of the state the rates were taken at; poses place the boundary particles at the time of the
  // output. Each particle reads and writes only its own entries, so the outputs may alias p's
  // arrays (boundary particles are placed from their reference positions).
  template <bool WithXsph>
  static void update(const ParticleSet<Dim>& p, const Rates<Dim>& rates,
                     const std::vector<Vec<Dim>>& vAtRates, double step,
                     const BodyPoses<Dim>& poses, double rho0, std::vector<Vec<Dim>>& xOut,
                     std::vector<Vec<Dim>>& vOut, std::vector<double>& rhoOut, bool extrapolate) {
    const long n = static_cast<long>(p.size());
#pragma omp parallel for schedule(static)
    for (long ii = 0; ii < n; ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      const double rhoHalf = p.density[i] + step * rates.densityRate[i];
      if (p.kind[i] == Kind::fluid) {
        Vec<Dim> drift = vAtRates[i];
        if constexpr (WithXsph) drift += rates.xsph[i];
        const Vec<Dim> xHalf = p.position[i] + step * drift;
        const Vec<Dim> vHalf = p.velocity[i] + step * rates.acceleration[i];
        if (extrapolate) {
          xOut[i] = 2.0 * xHalf - p.position[i];
          vOut[i] = 2.0 * vHalf - p.velocity[i];
          rhoOut[i] = 2.0 * rhoHalf - p.density[i];
        } else {
          xOut[i] = xHalf;
          vOut[i] = vHalf;
          rhoOut[i] = rhoHalf;
        }
      } else {
        const double rho = extrapolate ? 2.0 * rhoHalf - p.density[i] : rhoHalf;
        rhoOut[i] = std::max(rho, rho0);
        poses.place(p.body[i], p.referencePosition[i], xOut[i], vOut[i]);
      }
    }
  }

  std::vector<Vec<Dim>> xp_, vp_;
  std::vector<double> rhop_;
};

}  // namespace sph
