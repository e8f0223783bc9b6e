#pragma once
// The particle interaction loop: continuity (optionally with density diffusion), momentum with
// the pressure gradient and (optionally) Monaghan's artificial viscosity or laminar viscosity,
// XSPH, and the pair quantity that limits the time step. It gathers: each particle sums over
// its own neighbour list and writes only its own rates, so threads never write to the same
// particle, and the sum order (by neighbour id) is fixed.
//
// The loop is a template over dimension, kernel and the on/off models; selectRates() picks
// the instantiation once per run, so an inactive model is not even compiled into the loop.
// The instantiations live in interaction<Dim>D<Kernel>.cpp, one file per dimension and kernel
// so that they compile in parallel.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/vector.h"
#include "core/errors.h"
#include "kernels/kernels.h"
#include "models/artificialViscosity.h"
#include "models/compiledModels.h"
#include "models/modelSettings.h"
#include "models/tait.h"
#include "neighbours/neighbourList.h"
#include "particles/particleSet.h"

namespace sph {

// What a neighbour contributes, packed per particle so that one gather brings all of it.
template <int Dim>
struct PairState {
  Vec<Dim> position;
  Vec<Dim> velocity;
  double density;
  double mass;
  double pressureOverRho2;  // P / rho^2
  double soundSpeed;
};

// What one evaluation produces, per particle.
template <int Dim>
struct Rates {
  std::vector<Vec<Dim>> acceleration;  // dv/dt (fluid; zero for boundaries)
  std::vector<Vec<Dim>> xsph;          // XSPH velocity correction (fluid); empty if XSPH is off
  std::vector<double> densityRate;     // drho/dt
  std::vector<double> maxMu;           // max_j |h v_ij.x_ij / (r^2 + 0.01 h^2)|, for the time step

  void resize(std::size_t n, bool withXsph) {
    acceleration.resize(n);
    xsph.resize(withXsph ? n : 0);
    densityRate.resize(n);
    maxMu.resize(n);
  }
};

struct InteractionCoefficients {
  double h;
  double alpha, beta;  // artificial viscosity
  double xsphEpsilon;
  double nu = 0.0;               // laminar viscosity: kinematic viscosity (m^2/s)
  double diffusion = 0.0;        // density diffusion: delta h c0
  double hydrostatic = 0.0;      // Fourtakas: rho0 / c0^2, the hydrostatic density per pressure
};

// Packs the state an evaluation is taken at (current or predicted) for the pair loop.
template <int Dim>
void packState(const std::vector<Vec<Dim>>& x, const std::vector<Vec<Dim>>& v,
               const std::vector<double>& rho, const ParticleSet<Dim>& p, const Tait& eos,
               std::vector<PairState<Dim>>& out) {
  const long n = static_cast<long>(x.size());
  out.resize(x.size());
#pragma omp parallel for schedule(static)
  for (long ii = 0; ii < n; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const double r = rho[i];
    PairState<Dim>& s = out[i];
    s.position = x[i];
    s.velocity = v[i];
    s.density = r;
    s.mass = p.mass[i];
    s.pressureOverRho2 = eos.pressure(r) / (r * r);
    s.soundSpeed = eos.soundSpeed(r);
  }
}

template <int Dim>
using RatesFunction = void (*)(const std::vector<PairState<Dim>>&, const std::vector<Kind>&,
                               const NeighbourList<Dim>&, const InteractionCoefficients&,
                               const Vec<Dim>& gravity, Rates<Dim>&);

template <int Dim, typename Kernel, ViscosityModel Viscosity, XsphMode Xsph,
          DensityDiffusion Diffusion>
void computeRates(const std::vector<PairState<Dim>>& state, const std::vector<Kind>& kind,
                  const NeighbourList<Dim>& list, const InteractionCoefficients& coeff,
                  const Vec<Dim>& gravity, Rates<Dim>& out) {
  const Kernel kernel(coeff.h);
  const ArtificialViscosity av(coeff.alpha, coeff.beta, coeff.h);
  const long n = static_cast<long>(state.size());
  out.resize(state.size(), Xsph != XsphMode::off);
  // Fourtakas et al. (2019): the hydrostatic part of a density difference, rho0 g.x_ij / c0^2
  // (the Tait difference linearised: within the support the two differ by < 1e-5 relative).
  const Vec<Dim> hydrostaticGradient = coeff.hydrostatic * gravity;

#pragma omp parallel for schedule(dynamic, 256)
  for (long ii = 0; ii < n; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const PairState<Dim>& pi = state[i];
    double drho = 0.0, maxMu = 0.0;

    if (kind[i] != Kind::fluid) {
      // Boundary particle: continuity only (its list holds fluid neighbours only).
      for (const std::uint32_t* e = list.begin(i); e != list.end(i); ++e) {
        const PairState<Dim>& pj = state[NeighbourList<Dim>::index(*e)];
        const Vec<Dim> xij = pi.position - (pj.position + list.shift(*e));
        const double r2 = xij.squaredNorm();
        const double F = kernel.gradFactor(std::sqrt(r2));  // 0 beyond the support
        const double vDotX = (pi.velocity - pj.velocity).dot(xij);
        drho += pj.mass * vDotX * F;
        // Only pairs within the support limit the step (the list also holds the skin).
        maxMu = std::max(maxMu, r2 < kernel.support2 ? std::abs(av.mu(vDotX, r2)) : 0.0);
      }
      out.densityRate[i] = drho;
      out.maxMu[i] = maxMu;
      out.acceleration[i].setZero();
      if constexpr (Xsph != XsphMode::off) out.xsph[i].setZero();
      continue;
    }

    Vec<Dim> acc = Vec<Dim>::Zero();
    Vec<Dim> xs = Vec<Dim>::Zero();
    double diffusion = 0.0;
    for (const std::uint32_t* e = list.begin(i); e != list.end(i); ++e) {
      const PairState<Dim>& pj = state[NeighbourList<Dim>::index(*e)];
      const Vec<Dim> xij = pi.position - (pj.position + list.shift(*e));
      const double r2 = xij.squaredNorm();
      if (r2 >= kernel.support2) continue;  // in the list's skin only
      const double r = std::sqrt(r2);
      const double F = kernel.gradFactor(r);  // grad_i W_ij = x_ij F
      const Vec<Dim> vij = pi.velocity - pj.velocity;
      const double vDotX = vij.dot(xij);
      drho += pj.mass * vDotX * F;
      const double mu = av.mu(vDotX, r2);
      maxMu = std::max(maxMu, std::abs(mu));
      const double invRhoMean = 2.0 / (pi.density + pj.density);
      double pressureTerm = pi.pressureOverRho2 + pj.pressureOverRho2;
      if constexpr (Viscosity == ViscosityModel::artificial) {
        // Monaghan's term acts on approaching pairs only; a select, not a branch.
        const double viscous =
            (-av.alpha * 0.5 * (pi.soundSpeed + pj.soundSpeed) * mu + av.beta * mu * mu) *
            invRhoMean;
        pressureTerm += vDotX < 0.0 ? viscous : 0.0;
      }
      acc -= (pj.mass * pressureTerm * F) * xij;
      // x_ij . grad_i W_ij / (r^2 + eta^2) = r^2 F / (r^2 + 0.01 h^2): the Laplacian's weight,
      // shared by laminar viscosity and density diffusion.
      [[maybe_unused]] const double laplacian = r2 * F / (r2 + av.eta2);
      if constexpr (Viscosity == ViscosityModel::laminar) {
        // Lo & Shao (2002): m_j 4 nu x_ij.grad W / ((rho_i + rho_j)(r^2 + eta^2)) v_ij, with
        // boundary neighbours too (no slip on walls moving with their prescribed velocity).
        acc += (pj.mass * 2.0 * coeff.nu * invRhoMean * laplacian) * vij;
      }
      if constexpr (Diffusion != DensityDiffusion::none) {
        // Molteni & Colagrossi (2009): 2 (rho_i - rho_j) weighted by V_j r^2 F / (r^2 + eta^2),
        // over fluid neighbours (a 0/1 weight from the list entry: dynamic boundary particles
        // carry no meaningful density gradient); Fourtakas et al. take the hydrostatic
        // difference out, so that water at rest is not diffused towards uniform density.
        const double fluidNeighbour = NeighbourList<Dim>::isBoundary(*e) ? 0.0 : 1.0;
        double difference = pi.density - pj.density;
        if constexpr (Diffusion == DensityDiffusion::fourtakas) {
          difference -= hydrostaticGradient.dot(xij);
        }
        diffusion += fluidNeighbour * (pj.mass / pj.density) * difference * laplacian;
      }
      if constexpr (Xsph == XsphMode::all) xs -= (pj.mass * invRhoMean * kernel.W(r)) * vij;
      if constexpr (Xsph == XsphMode::fluid) {
        // Boundary neighbours are flagged in the list entry: no lookup of their kind. A weight
        // of 0 or 1, not a select: the compiler turns a select around W into a branch, which
        // mispredicts where boundary and fluid neighbours alternate.
        const double fluidNeighbour = NeighbourList<Dim>::isBoundary(*e) ? 0.0 : 1.0;
        xs -= (pj.mass * invRhoMean * (fluidNeighbour * kernel.W(r))) * vij;
      }
    }
    if constexpr (Diffusion != DensityDiffusion::none) drho += 2.0 * coeff.diffusion * diffusion;
    out.densityRate[i] = drho;
    out.maxMu[i] = maxMu;
    out.acceleration[i] = acc + gravity;
    if constexpr (Xsph != XsphMode::off) out.xsph[i] = coeff.xsphEpsilon * xs;
  }
}

// The instantiation for a set of models with one kernel (defined in interactionRates.h,
// instantiated in interaction<Dim>D<Kernel>.cpp).
template <int Dim, typename Kernel>
RatesFunction<Dim> selectRatesFor(const ModelSettings& s);

// The instantiation for a set of models, chosen once per run.
template <int Dim>
RatesFunction<Dim> selectRates(const ModelSettings& s) {
  if ((s.viscosity == ViscosityModel::artificial && !compiled::artificialViscosity) ||
      (s.xsph != XsphMode::off && !compiled::xsph)) {
    throw InputError(std::string("this build was compiled without ") + compiled::removedModel +
                     " (a model-removed benchmark build); switch it off in system/sphSchemes");
  }
  return s.kernel == KernelType::wendlandC2 ? selectRatesFor<Dim, WendlandC2<Dim>>(s)
                                            : selectRatesFor<Dim, CubicSpline<Dim>>(s);
}

extern template RatesFunction<2> selectRatesFor<2, CubicSpline<2>>(const ModelSettings&);
extern template RatesFunction<2> selectRatesFor<2, WendlandC2<2>>(const ModelSettings&);
extern template RatesFunction<3> selectRatesFor<3, CubicSpline<3>>(const ModelSettings&);
extern template RatesFunction<3> selectRatesFor<3, WendlandC2<3>>(const ModelSettings&);

}  // namespace sph
