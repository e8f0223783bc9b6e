#pragma once
// The power that the moving boundary particles deliver to the fluid: the boundaryWork column of
// postProcessing/energy (integrated over time by the solver).
//
// The momentum equation (doc/design.md section 4.1) gives fluid particle i, from boundary
// particle j, the pair force
//   f_ij = -m_i m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij  (Pi_ij: artificial or riemann)
//          (+ m_i m_j 4 nu / (rho_i + rho_j) x_ij.grad_i W_ij / (r^2 + eta^2) v_ij, laminar).
// With continuity for both particles, the work of the pressure terms on the velocities and on
// the internal energies of i and j cancels except for f_ij . v_j, so
//   d/dt (kinetic + potential + internal energy of the fluid, + internal energy of the
//         boundary particles) = sum_ij f_ij . v_j - (viscous dissipation, >= 0):
// the power of the boundaries is P = sum over boundary j, fluid i of f_ij . v_j, that is
// -F_j . v_j summed over j, with F_j = -sum_i f_ij the force of the fluid on j. Fixed boundaries
// (v_j = 0) do no work; a boundary pushing into the water does positive work on it.
//
// A pass over the moving boundary particles only (their lists hold their fluid neighbours), so
// a scene without them pays nothing and the interaction loop is untouched. Each boundary
// particle sums its pairs in the order of its list (by neighbour id), and the particles' sums go
// into an exact sum: the result does not depend on the memory order or on threads.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/exactSum.h"
#include "kernels/withKernel.h"
#include "models/artificialViscosity.h"
#include "models/compiledModels.h"
#include "models/modelSettings.h"
#include "models/pairState.h"
#include "models/pairTerms.h"
#include "neighbours/neighbourList.h"
#include "particles/particleSet.h"

namespace sph {

// P (W; per metre of width in 2D) at the state packed for an evaluation. In parallel only for
// many moving particles: a gate's few dozen cost less than the threads' meeting (which, on a
// busy machine, waits for a descheduled thread).
// The exact sum of the moving particles' powers, of those counted only where counted is given
// (a parallel run's own particles, not its halo: design.md section 7.4, doc/parallel.md).
template <int Dim, typename Kernel, ViscosityModel Viscosity>
ExactSum movingBoundaryPower(const std::vector<PairState<Dim>>& state, const std::vector<Kind>& kind,
                             const NeighbourList<Dim>& list, const InteractionCoefficients& coeff,
                             bool parallel, const std::uint8_t* counted) {
  const Kernel kernel(coeff.h);
  const ArtificialViscosity av(coeff.alpha, coeff.beta, coeff.h, coeff.penetrationBeta);
  const long n = static_cast<long>(state.size());
  ExactSum total;
#pragma omp parallel if (parallel)
  {
    ExactSum local;
#pragma omp for schedule(static)
    for (long jj = 0; jj < n; ++jj) {
      const std::size_t j = static_cast<std::size_t>(jj);
      if (kind[j] != Kind::movingBoundary || (counted && !counted[j])) continue;
      const PairState<Dim>& pj = state[j];
      double powerOfJ = 0.0;  // summed in list order (by neighbour id): deterministic
      for (const std::uint32_t* e = list.begin(j); e != list.end(j); ++e) {
        const PairState<Dim>& pi = state[NeighbourList<Dim>::index(*e)];  // fluid
        // x_ij = x_i - x_j as the fluid particle sees it (the shift is that of i's image).
        const Vec<Dim> xij = (pi.position + list.shift(*e)) - pj.position;
        const double r2 = xij.squaredNorm();
        if (r2 >= kernel.support2) continue;                // in the list's skin only
        const double F = kernel.gradFactor(std::sqrt(r2));  // grad_i W_ij = x_ij F
        const Vec<Dim> vij = pi.velocity - pj.velocity;
        const double vDotX = vij.dot(xij);
        const double invRhoMean = pairTerms::inverseMeanDensity(pi, pj);
        const double mu = av.mu(vDotX, r2);
        const double riemann =
            Viscosity == ViscosityModel::riemann
                ? pairTerms::riemannDissipation(coeff.riemannEta, mu, std::sqrt(r2), coeff.h,
                                                pi.soundSpeed, pj.soundSpeed, pi.density,
                                                pj.density)
                : 0.0;
        const double momentum = pairTerms::momentum(
            compiled::FixedModels<Viscosity, XsphMode::off, DensityDiffusion::none>{}, pi, pj, av,
            vDotX, mu, invRhoMean, av.quadratic(0.0), riemann);  // j: boundary
        const double mm = pi.mass * pj.mass;
        // f_ij . v_j
        double power = pairTerms::pressureForce(-mm, momentum, F) * xij.dot(pj.velocity);
        if constexpr (Viscosity == ViscosityModel::laminar) {
          const double laplacian = pairTerms::laplacian(r2, F, av.eta2);
          power += pairTerms::laminar(mm, coeff.nu, invRhoMean, laplacian) * vij.dot(pj.velocity);
        }
        powerOfJ += power;
      }
      local.add(powerOfJ);
    }
#pragma omp critical(sphMovingBoundaryPower)
    total.merge(local);  // exact: the order the threads arrive in does not matter
  }
  return total;
}

// The power function for the kernel and viscosity of a run; inactive (and free) without moving
// boundary particles.
template <int Dim>
class BoundaryPower {
 public:
  BoundaryPower(const ModelSettings& models, const std::vector<Kind>& kind)
      : moving_(
            static_cast<std::size_t>(std::count(kind.begin(), kind.end(), Kind::movingBoundary))) {
    if (moving_ == 0) return;
    function_ = withKernelType<Dim>(models.kernel, [&]<typename Kernel>() -> Function {
      switch (models.viscosity) {
        case ViscosityModel::artificial:
          return &movingBoundaryPower<Dim, Kernel, ViscosityModel::artificial>;
        case ViscosityModel::laminar:
          return &movingBoundaryPower<Dim, Kernel, ViscosityModel::laminar>;
        case ViscosityModel::riemann:
          return &movingBoundaryPower<Dim, Kernel, ViscosityModel::riemann>;
        case ViscosityModel::none: break;
      }
      return &movingBoundaryPower<Dim, Kernel, ViscosityModel::none>;
    });
  }

  bool active() const { return function_ != nullptr; }

  // The power as an exact sum over the counted moving particles (all without counted).
  ExactSum sum(const std::vector<PairState<Dim>>& state, const std::vector<Kind>& kind,
               const NeighbourList<Dim>& list, const InteractionCoefficients& coeff,
               const std::uint8_t* counted) const {
    return function_ ? function_(state, kind, list, coeff, moving_ >= parallelFrom, counted) : ExactSum{};
  }

 private:
  using Function = ExactSum (*)(const std::vector<PairState<Dim>>&, const std::vector<Kind>&,
                                const NeighbourList<Dim>&, const InteractionCoefficients&, bool,
                                const std::uint8_t*);
  static constexpr std::size_t parallelFrom = 2000;  // moving particles: from here in parallel
  std::size_t moving_ = 0;                           // moving boundary particles (never removed)
  Function function_ = nullptr;
};

}  // namespace sph
