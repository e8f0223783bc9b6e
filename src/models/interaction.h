#pragma once
// The particle interaction loop: continuity (optionally with density diffusion), momentum with
// the pressure gradient and (optionally) Monaghan's artificial viscosity or laminar viscosity,
// XSPH, and the pair quantity that limits the time step. It gathers: each particle sums over
// its own neighbour list and writes only its own rates, so threads never write to the same
// particle, and the sum order (by neighbour id) is fixed. The pair terms themselves are
// models/pairTerms.h. For a fluid particle it runs in three stages (gather the list's pair
// values, the pair terms over contiguous arrays without a branch, the sums in list order),
// which give the one-pass loop's results to the bit without its branches (doc/design.md
// section 7.6).
//
// The loop is a template over dimension, kernel and the on/off models (Models: FixedModels, a
// specialisation whose tests of the models are constants, so an inactive model is not even
// compiled into it; or RuntimeModels, the generic loop for every other combination, with the
// same arithmetic in the same order). selectRates() picks the function once per run from the
// table of specialised combinations (ratesTable.h, from the list of models/compiledModels.h).
// The instantiations live in interaction<Dim>D<Kernel>.cpp, one file per dimension and kernel
// so that they compile in parallel.
#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

#include "core/vector.h"
#include "kernels/kernels.h"
#include "kernels/withKernel.h"
#include "models/artificialViscosity.h"
#include "models/compiledModels.h"
#include "models/modelSettings.h"
#include "models/pairState.h"
#include "models/pairTerms.h"
#include "models/rates.h"
#include "neighbours/neighbourList.h"
#include "particles/particleSet.h"


// The processors a vectorised loop is compiled for (x86-64 with g++: chosen at run time).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SPH_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define SPH_VECTOR_CLONES
#endif

namespace sph {

template <int Dim>
using RatesLoop = void (*)(const std::vector<PairState<Dim>>&, const std::vector<Kind>&,
                           const NeighbourList<Dim>&, const InteractionCoefficients&,
                           const compiled::RuntimeModels&, const Vec<Dim>& gravity, Rates<Dim>&);

// The interaction loop of a run: its function and, for the generic loop, the models it runs.
template <int Dim>
class RatesFunction {
 public:
  RatesFunction(RatesLoop<Dim> loop, compiled::RuntimeModels models)
      : loop_(loop), models_(models) {}
  void operator()(const std::vector<PairState<Dim>>& state, const std::vector<Kind>& kind,
                  const NeighbourList<Dim>& list, const InteractionCoefficients& coeff,
                  const Vec<Dim>& gravity, Rates<Dim>& out) const {
    loop_(state, kind, list, coeff, models_, gravity, out);
  }
  RatesLoop<Dim> loop() const { return loop_; }

 private:
  RatesLoop<Dim> loop_;
  compiled::RuntimeModels models_;
};

// The models a loop runs: a specialisation's own (constants), or the generic loop's from the run.
template <typename Models>
Models modelsOf(const compiled::RuntimeModels& runtime) {
  if constexpr (std::is_same_v<Models, compiled::RuntimeModels>) {
    return runtime;
  } else {
    return Models{};
  }
}

// The pair values of one fluid particle's list, gathered into contiguous arrays (structure of
// arrays) for the pair terms' loop; grown to the longest list and reused. The pair terms are
// computed for whole vectors of `lanes` pairs, the lanes past the last pair on whatever the
// buffer holds there (finite values: the skin's entries, or a neighbour of water at rest as
// the arrays start out) and never summed: a vector loop's scalar remainder would bring back
// the branches that stage 2 is there to avoid.
template <int Dim>
struct PairBuffer {
  static constexpr std::size_t lanes = 8;  // AVX-512's doubles

  // n rounded up to whole vectors.
  static std::size_t padded(std::size_t n) { return (n + lanes - 1) / lanes * lanes; }

  std::array<std::vector<double>, Dim> x, v;  // x_ij, v_ij
  std::vector<double> r2, vDotX, mass, density, pOverRho2, soundSpeed, fluid, hydrostatic;
  std::vector<double> continuity, mu, pressure, laminar, diffusion, xsph;  // the pair terms

  void reserve(std::size_t entries) {
    const std::size_t size = padded(entries);
    if (r2.size() >= size) return;
    for (int a = 0; a < Dim; ++a) {
      x[a].resize(size);
      v[a].resize(size);
    }
    // New lanes as a neighbour at rest beyond the support: finite terms, all zero.
    r2.resize(size, 1.0);
    density.resize(size, 1.0);
    mass.resize(size, 1.0);
    for (std::vector<double>* array : {&vDotX, &pOverRho2, &soundSpeed, &fluid, &hydrostatic,
                                       &continuity, &mu, &pressure, &laminar, &diffusion, &xsph})
      array->resize(size);
  }
};

// The fluid particle's own values that its pair terms read.
struct PairTermsOwn {
  double density, pressureOverRho2, soundSpeed;
};

// Stage 2 of the pair loop (computeRates): the pair terms of one fluid particle's `pairs`
// gathered neighbours, a loop without branches that the compiler vectorises. On x86-64 it is
// compiled for AVX-512, AVX2 and the baseline (SSE2), and the processor's best is chosen at run
// time (g++'s target_clones): wider vectors of the same IEEE operations, the same bits
// (doc/design.md section 7.6).
template <int Dim, typename Kernel, typename Models>
SPH_VECTOR_CLONES void pairTermsOf(PairBuffer<Dim>& buffer, std::size_t pairs, const PairTermsOwn i,
                                   const Kernel& kernel, const ArtificialViscosity& av,
                                   const Models& models, double nu) {
  // (Restrict: the arrays do not overlap, which lets the compiler vectorise the loop.)
  const double* __restrict const r2s = buffer.r2.data();
  const double* __restrict const vDotXs = buffer.vDotX.data();
  const double* __restrict const masses = buffer.mass.data();
  const double* __restrict const densities = buffer.density.data();
  const double* __restrict const pOverRho2s = buffer.pOverRho2.data();
  const double* __restrict const soundSpeeds = buffer.soundSpeed.data();
  const double* __restrict const fluids = buffer.fluid.data();
  const double* __restrict const hydrostatics = buffer.hydrostatic.data();
  double* __restrict const continuityTerm = buffer.continuity.data();
  double* __restrict const muTerm = buffer.mu.data();
  double* __restrict const pressureTerm = buffer.pressure.data();
  double* __restrict const laminarTerm = buffer.laminar.data();
  double* __restrict const diffusionTerm = buffer.diffusion.data();
  double* __restrict const xsphTerm = buffer.xsph.data();
  const double rhoI = i.density, pOverRho2I = i.pressureOverRho2, cI = i.soundSpeed;
  const std::size_t vectors = PairBuffer<Dim>::padded(pairs);
#pragma omp simd
  for (std::size_t k = 0; k < vectors; ++k) {
    const double r2 = r2s[k], vDotX = vDotXs[k], mj = masses[k];
    const double r = std::sqrt(r2);
    const double F = kernel.gradFactor(r);  // grad_i W_ij = x_ij F
    continuityTerm[k] = pairTerms::continuity(mj, vDotX, F);
    const double mu = av.mu(vDotX, r2);
    muTerm[k] = std::abs(mu);
    const double invRhoMean = pairTerms::inverseMeanDensity(rhoI, densities[k]);
    const double momentum = pairTerms::momentum(models, pOverRho2I, pOverRho2s[k], cI,
                                                soundSpeeds[k], av, vDotX, mu, invRhoMean);
    pressureTerm[k] = pairTerms::pressureForce(mj, momentum, F);
    [[maybe_unused]] const double laplacian = pairTerms::laplacian(r2, F, av.eta2);
    // With boundary neighbours too: no slip on walls moving with their prescribed velocity.
    if (models.viscosity == ViscosityModel::laminar)
      laminarTerm[k] = pairTerms::laminar(mj, nu, invRhoMean, laplacian);
    if (models.diffusion != DensityDiffusion::none) {
      // Molteni & Colagrossi (2009): 2 (rho_i - rho_j) weighted by V_j r^2 F / (r^2 + eta^2),
      // over fluid neighbours (dynamic boundary particles carry no meaningful density
      // gradient); Fourtakas et al. take the hydrostatic difference out, so that water at
      // rest is not diffused towards uniform density.
      double difference = rhoI - densities[k];
      if (models.diffusion == DensityDiffusion::fourtakas) difference -= hydrostatics[k];
      diffusionTerm[k] = fluids[k] * (mj / densities[k]) * difference * laplacian;
    }
    if (models.xsph == XsphMode::all) xsphTerm[k] = mj * invRhoMean * kernel.W(r);
    // A weight of 0 or 1 for boundary neighbours, not a select around W.
    if (models.xsph == XsphMode::fluid)
      xsphTerm[k] = mj * invRhoMean * (fluids[k] * kernel.W(r));
  }
}

// Models: compiled::FixedModels<...> (models.x are constants; `runtime` is not read) or
// compiled::RuntimeModels (models = runtime).
template <int Dim, typename Kernel, typename Models>
void computeRates(const std::vector<PairState<Dim>>& state, const std::vector<Kind>& kind,
                  const NeighbourList<Dim>& list, const InteractionCoefficients& coeff,
                  const compiled::RuntimeModels& runtime, const Vec<Dim>& gravity,
                  Rates<Dim>& out) {
  const Models models = modelsOf<Models>(runtime);
  const Kernel kernel(coeff.h);
  const ArtificialViscosity av(coeff.alpha, coeff.beta, coeff.h);
  const long n = static_cast<long>(state.size());
  out.resize(state.size(), models.xsph != XsphMode::off);
  // Fourtakas et al. (2019): the hydrostatic part of a density difference, rho0 g.x_ij / c0^2
  // (the Tait difference linearised: within the support the two differ by < 1e-5 relative).
  const Vec<Dim> hydrostaticGradient = coeff.hydrostatic * gravity;

#pragma omp parallel
  {
  PairBuffer<Dim> buffer;  // this thread's
#pragma omp for schedule(dynamic, 256)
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
        drho += pairTerms::continuity(pj.mass, vDotX, F);
        // Only pairs within the support limit the step (the list also holds the skin).
        maxMu = std::max(maxMu, r2 < kernel.support2 ? std::abs(av.mu(vDotX, r2)) : 0.0);
      }
      out.densityRate[i] = drho;
      out.maxMu[i] = maxMu;
      out.acceleration[i].setZero();
      if (models.xsph != XsphMode::off) out.xsph[i].setZero();
      continue;
    }

    // Three stages, each the same arithmetic as one pass over the pairs would do, so the
    // results are those of that pass to the bit (doc/design.md section 7.6):
    // 1. gather: each entry's pair values, the neighbours within the support kept without a
    //    branch (in a disordered flow a test per entry mispredicts at random; on the lattice
    //    of water at rest, as at a benchmark's start, it predicts perfectly);
    // 2. the pair terms over contiguous arrays: a loop without branches, which the compiler
    //    vectorises (the kernel's and the viscosity's selects become blends);
    // 3. the sums, in list order (by neighbour id).
    const std::uint32_t* const first = list.begin(i);
    const std::size_t entries = static_cast<std::size_t>(list.end(i) - first);
    buffer.reserve(entries);
    std::size_t pairs = 0;
    for (std::size_t k = 0; k < entries; ++k) {
      const std::uint32_t e = first[k];
      const PairState<Dim>& pj = state[NeighbourList<Dim>::index(e)];
      const Vec<Dim> xij = pi.position - (pj.position + list.shift(e));
      const Vec<Dim> vij = pi.velocity - pj.velocity;
      const double r2 = xij.squaredNorm();
      for (int a = 0; a < Dim; ++a) {
        buffer.x[a][pairs] = xij[a];
        buffer.v[a][pairs] = vij[a];
      }
      buffer.r2[pairs] = r2;
      buffer.vDotX[pairs] = vij.dot(xij);
      buffer.mass[pairs] = pj.mass;
      buffer.density[pairs] = pj.density;
      buffer.pOverRho2[pairs] = pj.pressureOverRho2;
      buffer.soundSpeed[pairs] = pj.soundSpeed;
      // A 0/1 weight from the list entry: fluid-only models skip boundary neighbours.
      buffer.fluid[pairs] = NeighbourList<Dim>::isBoundary(e) ? 0.0 : 1.0;
      if (models.diffusion == DensityDiffusion::fourtakas)
        buffer.hydrostatic[pairs] = hydrostaticGradient.dot(xij);
      pairs += r2 < kernel.support2;
    }

    pairTermsOf<Dim, Kernel, Models>(buffer, pairs, {pi.density, pi.pressureOverRho2, pi.soundSpeed},
                                     kernel, av, models, coeff.nu);

    Vec<Dim> acc = Vec<Dim>::Zero();
    Vec<Dim> xs = Vec<Dim>::Zero();
    double diffusion = 0.0;
    for (std::size_t k = 0; k < pairs; ++k) {
      Vec<Dim> xij, vij;
      for (int a = 0; a < Dim; ++a) {
        xij[a] = buffer.x[a][k];
        vij[a] = buffer.v[a][k];
      }
      drho += buffer.continuity[k];
      maxMu = std::max(maxMu, buffer.mu[k]);
      acc -= buffer.pressure[k] * xij;
      if (models.viscosity == ViscosityModel::laminar) acc += buffer.laminar[k] * vij;
      if (models.diffusion != DensityDiffusion::none) diffusion += buffer.diffusion[k];
      if (models.xsph != XsphMode::off) xs -= buffer.xsph[k] * vij;
    }
    if (models.diffusion != DensityDiffusion::none) drho += 2.0 * coeff.diffusion * diffusion;
    out.densityRate[i] = drho;
    out.maxMu[i] = maxMu;
    out.acceleration[i] = acc + gravity;
    if (models.xsph != XsphMode::off) out.xsph[i] = coeff.xsphEpsilon * xs;
  }
  }
}

// The instantiation for the models of s with one kernel: the table of every compiled
// combination (defined in ratesTable.h, instantiated in interaction<Dim>D<Kernel>.cpp).
template <int Dim, typename Kernel>
RatesFunction<Dim> selectRatesFor(const ModelSettings& s);

// The instantiation for the kernel and models of a run, chosen once per run.
template <int Dim>
RatesFunction<Dim> selectRates(const ModelSettings& s) {
  compiled::requireCompiled(s);  // this build's models (a model-removed benchmark build)
  return withKernelType<Dim>(s.kernel,
                             [&]<typename Kernel>() { return selectRatesFor<Dim, Kernel>(s); });
}

extern template RatesFunction<2> selectRatesFor<2, CubicSpline<2>>(const ModelSettings&);
extern template RatesFunction<2> selectRatesFor<2, WendlandC2<2>>(const ModelSettings&);
extern template RatesFunction<3> selectRatesFor<3, CubicSpline<3>>(const ModelSettings&);
extern template RatesFunction<3> selectRatesFor<3, WendlandC2<3>>(const ModelSettings&);

}  // namespace sph
