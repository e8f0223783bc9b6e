#pragma once
// The sub-particle-scale (SPS) turbulence model of Dalrymple & Rogers (2006): a Smagorinsky
// eddy viscosity on the particle spacing, whose stress adds to the momentum equation
// (doc/design.md section 4.3). Two passes over the neighbour lists after the interaction loop,
// run only where system/sphSchemes selects `turbulence.model: sps`, so the loop of every other
// scene is untouched:
// 1. each fluid particle's velocity gradient, grad v_i = -sum_j V_j v_ij (x) x_ij F over all its
//    neighbours (boundary particles carry the wall's velocity: the wall's shear is seen), and
//    from it the SPS stress per unit of density,
//      tau_i / rho_i = 2 nu_t (S_i - tr(S_i) I / 3) - (2/3) C_I dx^2 |S_i|^2 I,
//      nu_t = (C_s dx)^2 |S_i|,  |S| = sqrt(2 S:S);
// 2. its divergence, dv_i/dt += sum_j m_j (tau_i / rho_i^2 + tau_j / rho_j^2) . grad_i W_ij over
//    fluid neighbours (the form of the pressure term, which conserves momentum pair by pair).
// Each particle sums over its own list in list order and writes only its own values: the
// results do not depend on the thread count.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "core/vector.h"
#include "kernels/withKernel.h"
#include "models/pairState.h"
#include "models/rates.h"
#include "neighbours/neighbourList.h"
#include "particles/particleSet.h"

namespace sph {

struct SpsCoefficients {
  double smagorinsky = 0.12;  // C_s (Dalrymple & Rogers 2006)
  double isotropic = 0.0066;  // C_I, the isotropic part's (Dalrymple & Rogers 2006)
  double filterWidth = 0.0;   // the particle spacing dx (m)
};

template <int Dim>
class SpsTurbulence {
 public:
  using Tensor = Eigen::Matrix<double, Dim, Dim>;

  SpsTurbulence(KernelType kernel, double h, SpsCoefficients c) : kernel_(kernel), h_(h), c_(c) {}

  // Adds the SPS stress's acceleration to the fluid particles' rates at the packed state.
  // counted (or nullptr: all): the particles whose eddy viscosity maxEddyViscosity() takes (a
  // parallel run's own, not its halo's).
  void operator()(const std::vector<PairState<Dim>>& state, const std::vector<Kind>& kind,
                  const NeighbourList<Dim>& list, Rates<Dim>& rates,
                  const std::uint8_t* counted = nullptr) {
    withKernelType<Dim>(kernel_, [&]<typename Kernel>() {
      const Kernel kernel(h_);
      stress(kernel, state, kind, list, counted);
      addDivergence(kernel, state, kind, list, rates);
    });
  }

  // The velocity gradient of particle i at the last evaluation (d v_a / d x_b at (a, b)).
  const Tensor& velocityGradient(std::size_t i) const { return gradient_[i]; }
  // tau / rho^2 of particle i at the last evaluation (zero for boundary particles).
  const Tensor& stressOverRho2(std::size_t i) const { return stress_[i]; }
  // The largest eddy viscosity nu_t at the last evaluation (m^2/s), for the viscous step limit.
  double maxEddyViscosity() const { return maxEddyViscosity_; }

  // The eddy viscosity and the stress per unit of density of a velocity gradient.
  static double eddyViscosity(const Tensor& gradient, const SpsCoefficients& c) {
    const double cs = c.smagorinsky * c.filterWidth;
    return cs * cs * strainRateNorm(gradient);
  }
  static Tensor stressOverRho(const Tensor& gradient, const SpsCoefficients& c) {
    const Tensor S = 0.5 * (gradient + gradient.transpose());
    const double norm = strainRateNorm(gradient);
    const double nuT = eddyViscosity(gradient, c);
    const double isotropic = 2.0 / 3.0 * c.isotropic * c.filterWidth * c.filterWidth * norm * norm;
    return 2.0 * nuT * (S - S.trace() / 3.0 * Tensor::Identity()) - isotropic * Tensor::Identity();
  }

 private:
  // |S| = sqrt(2 S:S), S the strain rate (the symmetric part of the gradient).
  static double strainRateNorm(const Tensor& gradient) {
    const Tensor S = 0.5 * (gradient + gradient.transpose());
    return std::sqrt(2.0 * S.squaredNorm());
  }

  template <typename Kernel>
  void stress(const Kernel& kernel, const std::vector<PairState<Dim>>& state,
              const std::vector<Kind>& kind, const NeighbourList<Dim>& list,
              const std::uint8_t* counted) {
    const long n = static_cast<long>(state.size());
    gradient_.resize(state.size());
    stress_.resize(state.size());
    double maxNuT = 0.0;
#pragma omp parallel for schedule(dynamic, 256) reduction(max : maxNuT)
    for (long ii = 0; ii < n; ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      Tensor g = Tensor::Zero();
      if (kind[i] == Kind::fluid) {
        const PairState<Dim>& pi = state[i];
        for (const std::uint32_t* e = list.begin(i); e != list.end(i); ++e) {
          const PairState<Dim>& pj = state[NeighbourList<Dim>::index(*e)];
          const Vec<Dim> xij = pi.position - (pj.position + list.shift(*e));
          const double F = kernel.gradFactor(xij.norm());  // 0 beyond the support
          const Vec<Dim> vij = pi.velocity - pj.velocity;
          g.noalias() -= (pj.mass / pj.density * F) * (vij * xij.transpose());
        }
        stress_[i] = stressOverRho(g, c_) / pi.density;
        if (!counted || counted[i]) maxNuT = std::max(maxNuT, eddyViscosity(g, c_));
      } else {
        stress_[i].setZero();
      }
      gradient_[i] = g;
    }
    maxEddyViscosity_ = maxNuT;
  }

  template <typename Kernel>
  void addDivergence(const Kernel& kernel, const std::vector<PairState<Dim>>& state,
                     const std::vector<Kind>& kind, const NeighbourList<Dim>& list,
                     Rates<Dim>& rates) const {
    const long n = static_cast<long>(state.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (long ii = 0; ii < n; ++ii) {
      const std::size_t i = static_cast<std::size_t>(ii);
      if (kind[i] != Kind::fluid) continue;
      const PairState<Dim>& pi = state[i];
      Vec<Dim> acc = Vec<Dim>::Zero();
      for (const std::uint32_t* e = list.begin(i); e != list.end(i); ++e) {
        if (NeighbourList<Dim>::isBoundary(*e)) continue;
        const std::uint32_t j = NeighbourList<Dim>::index(*e);
        const PairState<Dim>& pj = state[j];
        const Vec<Dim> xij = pi.position - (pj.position + list.shift(*e));
        const double F = kernel.gradFactor(xij.norm());
        acc.noalias() += (pj.mass * F) * ((stress_[i] + stress_[j]) * xij);
      }
      rates.acceleration[i] += acc;
    }
  }

  KernelType kernel_;
  double h_;
  SpsCoefficients c_;
  std::vector<Tensor> gradient_, stress_;
  double maxEddyViscosity_ = 0.0;
};

}  // namespace sph
