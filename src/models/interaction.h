#pragma once
// The particle interaction loop: continuity (optionally with density diffusion), momentum with
// the pressure gradient and (optionally) Monaghan's artificial viscosity, laminar viscosity or
// the Riemann solver's dissipation,
// XSPH, and the pair quantity that limits the time step. It gathers: each particle sums over
// its own neighbour list and writes only its own rates, so threads never write to the same
// particle, and the sum order (by neighbour id) is fixed. The pair terms themselves are
// models/pairTerms.h. It takes the fluid particles 8 at a time, one per vector lane, in three
// stages (gather the lists' pair values, the pair terms over contiguous arrays without a
// branch, the sums in list order), which give the one-pass loop's results to the bit without
// its branches (doc/design.md section 7.6).
//
// The loop is a template over dimension, kernel and the on/off models (Models: FixedModels, a
// specialisation whose tests of the models are constants, so an inactive model is not even
// compiled into it; or RuntimeModels, the generic loop for every other combination, with the
// same arithmetic in the same order). selectRates() picks the function once per run from the
// table of specialised combinations (ratesTable.h, from the list of models/compiledModels.h).
// The instantiations live in interaction<Dim>D<Kernel>.cpp, one file per dimension and kernel
// so that they compile in parallel.
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "core/vector.h"
#include "kernels/kernels.h"
#include "kernels/withKernel.h"
#include "models/artificialViscosity.h"
#include "models/compiledModels.h"
#include "models/modelSettings.h"
#include "models/pairBuffer.h"
#include "models/pairGather.h"
#include "models/pairState.h"
#include "models/pairTerms.h"
#include "models/rates.h"
#include "neighbours/neighbourList.h"
#include "particles/particleSet.h"

namespace sph {

template <int Dim>
using RatesLoop = void (*)(const std::vector<PairState<Dim>>&, const NeighbourList<Dim>&,
                           const InteractionCoefficients&, const compiled::RuntimeModels&,
                           const Vec<Dim>& gravity, Rates<Dim>&);

// The interaction loop of a run: its function and, for the generic loop, the models it runs.
template <int Dim>
class RatesFunction {
 public:
  RatesFunction(RatesLoop<Dim> loop, compiled::RuntimeModels models)
      : loop_(loop), models_(models) {}
  // (The list's build knows which particles are fluid.)
  void operator()(const std::vector<PairState<Dim>>& state, const NeighbourList<Dim>& list,
                  const InteractionCoefficients& coeff, const Vec<Dim>& gravity,
                  Rates<Dim>& out) const {
    loop_(state, list, coeff, models_, gravity, out);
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

// The own values that the pair terms of a group's 8 fluid particles read, one per lane.
struct PairTermsOwn {
  static constexpr std::size_t lanes = LaneGroup::lanes;
  double density[lanes], pressureOverRho2[lanes], soundSpeed[lanes];

  template <int Dim>
  SPH_VECTOR_STAGE PairTermsOwn(const PairState<Dim>* state, const LaneGroup& group) {
    for (std::size_t l = 0; l < lanes; ++l) {
      const PairState<Dim>& own = state[group.particle[l]];
      density[l] = own.density;
      pressureOverRho2[l] = own.pressureOverRho2;
      soundSpeed[l] = own.soundSpeed;
    }
  }
};

// Stage 2 of the pair loop (groupSums): the pair terms of the buffer's first `blocks` blocks,
// a loop without branches that the compiler vectorises.
template <int Dim, typename Kernel, typename Models>
SPH_VECTOR_STAGE void pairTermsOf(PairBuffer<Dim>& buffer, std::size_t blocks,
                                  const PairTermsOwn& own, const Kernel& kernel,
                                  const ArtificialViscosity& av, const Models& models, double nu,
                                  double riemannEta) {
  using B = PairBuffer<Dim>;
  constexpr std::size_t L = B::lanes;
  // The generic loop computes every term, the inactive ones never summed: a test of a run-time
  // setting around a term left it scalar.
  constexpr bool generic = std::is_same_v<Models, compiled::RuntimeModels>;
  for (std::size_t block = 0; block < blocks; ++block) {
    // (Restrict: the fields do not overlap, which lets the compiler vectorise the loop.)
    double* __restrict const p = buffer.block(block);
    const double* __restrict const in = p;
    double* __restrict const out = p;
#pragma omp simd
    for (std::size_t l = 0; l < L; ++l) {
      const double rhoI = own.density[l], pOverRho2I = own.pressureOverRho2[l],
                   cI = own.soundSpeed[l];
      // r^2 and v_ij . x_ij in the order of Eigen's squaredNorm() and dot() (the one-pass loop's).
      double r2 = 0.0, vDotX = 0.0;
      for (int a = 0; a < Dim; ++a) {
        const double xa = in[(B::x + a) * L + l], va = in[(B::v + a) * L + l];
        r2 = a == 0 ? xa * xa : r2 + xa * xa;
        vDotX = a == 0 ? va * xa : vDotX + va * xa;
      }
      const double mj = in[B::mass * L + l], rhoJ = in[B::density * L + l];
      const double r = std::sqrt(r2);
      // The skin's entries (beyond the support) get terms of exactly 0: a weight of 0 or 1, not
      // a select around a value (g++ then moved the division into a branch and left the loop
      // scalar where nothing else needed mu).
      const double inside = r2 < kernel.support2 ? 1.0 : 0.0;
      const double F = kernel.gradFactor(r) * inside;  // grad_i W_ij = x_ij F
      out[B::continuity * L + l] = pairTerms::continuity(mj, vDotX, F);
      const double mu = av.mu(vDotX, r2);
      out[B::mu * L + l] = std::abs(mu) * inside;
      const double invRhoMean = pairTerms::inverseMeanDensity(rhoI, rhoJ);
      // boundary.penetrationBeta runs in the generic loop only (selectCombination): the
      // specialisations' coefficient is beta, with no operation for it.
      const double quadratic = generic ? av.quadratic(in[B::fluid * L + l]) : av.beta;
      const double cJ = in[B::soundSpeed * L + l];
      const double riemann =
          generic || models.viscosity == ViscosityModel::riemann
              ? pairTerms::riemannDissipation(riemannEta, mu, r, av.h, cI, cJ, rhoI, rhoJ)
              : 0.0;
      const double momentum =
          pairTerms::momentum(models, pOverRho2I, in[B::pOverRho2 * L + l], cI, cJ, av, vDotX, mu,
                              invRhoMean, quadratic, riemann);
      // The vector terms' products here, so that stage 3 only adds.
      const double pressure = pairTerms::pressureForce(mj, momentum, F);
      for (int a = 0; a < Dim; ++a)
        out[(B::pressure + a) * L + l] = pressure * in[(B::x + a) * L + l];
      [[maybe_unused]] const double laplacian = pairTerms::laplacian(r2, F, av.eta2);
      // With boundary neighbours too: no slip on walls moving with their prescribed velocity.
      if (generic || models.viscosity == ViscosityModel::laminar) {
        const double laminar = pairTerms::laminar(mj, nu, invRhoMean, laplacian);
        for (int a = 0; a < Dim; ++a)
          out[(B::laminar + a) * L + l] = laminar * in[(B::v + a) * L + l];
      }
      if (generic || models.diffusion != DensityDiffusion::none) {
        // Molteni & Colagrossi (2009): 2 (rho_i - rho_j) weighted by V_j r^2 F / (r^2 + eta^2),
        // over fluid neighbours (dynamic boundary particles carry no meaningful density
        // gradient); Fourtakas et al. take the hydrostatic difference out, so that water at
        // rest is not diffused towards uniform density.
        const double difference =
            rhoI - rhoJ -
            (models.diffusion == DensityDiffusion::fourtakas ? in[B::hydrostatic * L + l] : 0.0);
        out[B::diffusion * L + l] = in[B::fluid * L + l] * (mj / rhoJ) * difference * laplacian;
      }
      if (generic || models.xsph != XsphMode::off) {
        const double W = kernel.W(r) * inside;
        // Fluid-only: a weight of 0 or 1 for boundary neighbours, not a select around W.
        const double xsph = models.xsph == XsphMode::all
                                ? mj * invRhoMean * W
                                : mj * invRhoMean * (in[B::fluid * L + l] * W);
        for (int a = 0; a < Dim; ++a) out[(B::xsph + a) * L + l] = xsph * in[(B::v + a) * L + l];
      }
    }
  }
}

// The sums of a group's 8 fluid particles, one per lane.
template <int Dim>
struct LaneSums {
  static constexpr std::size_t lanes = LaneGroup::lanes;
  double densityRate[lanes] = {}, maxMu[lanes] = {}, diffusion[lanes] = {};
  double acceleration[Dim][lanes] = {}, xsph[Dim][lanes] = {};
};

// Stage 3 of the pair loop: each lane adds its particle's terms in its list's order (by
// neighbour id), 8 particles in one vector addition; past a list's end the terms are 0, which
// change no bit (x + 0 = x, and a sum that starts at +0 never becomes -0).
template <int Dim, typename Models>
SPH_VECTOR_STAGE void sumPairTerms(const PairBuffer<Dim>& buffer, std::size_t blocks,
                                   const Models& models, LaneSums<Dim>& sums) {
  using B = PairBuffer<Dim>;
  constexpr std::size_t L = B::lanes;
  for (std::size_t block = 0; block < blocks; ++block) {
    const double* __restrict const p = buffer.block(block);
#pragma omp simd
    for (std::size_t l = 0; l < L; ++l) {
      sums.densityRate[l] += p[B::continuity * L + l];
      sums.maxMu[l] = std::max(sums.maxMu[l], p[B::mu * L + l]);
      for (int a = 0; a < Dim; ++a) {
        sums.acceleration[a][l] -= p[(B::pressure + a) * L + l];
        if (models.viscosity == ViscosityModel::laminar)
          sums.acceleration[a][l] += p[(B::laminar + a) * L + l];
        if (models.xsph != XsphMode::off) sums.xsph[a][l] -= p[(B::xsph + a) * L + l];
      }
      if (models.diffusion != DensityDiffusion::none) sums.diffusion[l] += p[B::diffusion * L + l];
    }
  }
}

// What the pair terms of a run read besides the pairs.
template <int Dim, typename Kernel>
struct PairConstants {
  Kernel kernel;
  ArtificialViscosity av;
  double nu, riemannEta;
  // Fourtakas et al. (2019): the hydrostatic part of a density difference, rho0 g.x_ij / c0^2
  // (the Tait difference linearised: within the support the two differ by < 1e-5 relative).
  Vec<Dim> hydrostaticGradient;
  double far;  // beyond the support on every axis: the x_ij of a lane past its list's end
};

// The sums of a group of 8 fluid particles: its blocks through the three stages `chunk` blocks
// at a time, each the same arithmetic as one pass over a particle's pairs would do, so the
// results are those of that pass to the bit (doc/design.md section 7.6):
// 1. gather: block k holds each lane's entry k and its pair values, a loop whose iterations do
//    not depend on each other (keeping only the pairs within the support made each store wait
//    for the last entry's distance);
// 2. the pair terms, a loop without branches, which the compiler vectorises (the kernel's and
//    the viscosity's selects become blends; the skin's entries, beyond the support, get terms
//    of exactly 0 instead of a test per entry, which in a disordered flow mispredicts at
//    random);
// 3. the sums, each lane in its list's order (by neighbour id).
// On x86-64 it is compiled for AVX-512, AVX2 and the baseline (SSE2), and the processor's best
// is chosen at run time (g++'s target_clones): wider vectors of the same IEEE operations, the
// same bits.
template <int Dim, typename Kernel, typename Models>
SPH_VECTOR_CLONES void groupSums(const PairState<Dim>* state, const LaneGroup& group,
                                 const NeighbourList<Dim>& list,
                                 const PairConstants<Dim, Kernel>& c, const Models& models,
                                 PairBuffer<Dim>& buffer, LaneSums<Dim>& sums) {
  using B = PairBuffer<Dim>;
  constexpr std::size_t L = B::lanes;
  const GatherOwn<Dim> own(state, group);
  const PairTermsOwn ownTerms(state, group);
  for (std::size_t from = 0; from < group.blocks; from += B::chunk) {
    const std::size_t count = std::min(B::chunk, group.blocks - from);
    gatherBlocks<Dim>(state, group, own, list, c.far, from, count, buffer);
    if (models.diffusion == DensityDiffusion::fourtakas) {
      for (std::size_t block = 0; block < count; ++block) {
        double* __restrict const p = buffer.block(block);
#pragma omp simd
        for (std::size_t l = 0; l < L; ++l) {
          // hydrostaticGradient.dot(x_ij), in Eigen's order.
          double dot = c.hydrostaticGradient[0] * p[B::x * L + l];
          for (int a = 1; a < Dim; ++a)
            dot = dot + c.hydrostaticGradient[a] * p[(B::x + a) * L + l];
          p[B::hydrostatic * L + l] = dot;
        }
      }
    }
    pairTermsOf<Dim, Kernel, Models>(buffer, count, ownTerms, c.kernel, c.av, models, c.nu,
                                     c.riemannEta);
    sumPairTerms<Dim, Models>(buffer, count, models, sums);
  }
}

// Models: compiled::FixedModels<...> (models.x are constants; `runtime` is not read) or
// compiled::RuntimeModels (models = runtime).
template <int Dim, typename Kernel, typename Models>
void computeRates(const std::vector<PairState<Dim>>& state, const NeighbourList<Dim>& list,
                  const InteractionCoefficients& coeff, const compiled::RuntimeModels& runtime,
                  const Vec<Dim>& gravity, Rates<Dim>& out) {
  const Models models = modelsOf<Models>(runtime);
  const Kernel kernel(coeff.h);
  const ArtificialViscosity av(coeff.alpha, coeff.beta, coeff.h, coeff.penetrationBeta);
  const PairConstants<Dim, Kernel> constants{kernel,
                                             av,
                                             coeff.nu,
                                             coeff.riemannEta,
                                             coeff.hydrostatic * gravity,
                                             2.0 * std::sqrt(kernel.support2)};
  out.resize(state.size(), models.xsph != XsphMode::off);
  const std::vector<std::uint32_t>& fluid = list.fluidParticles();
  const std::vector<std::uint32_t>& boundary = list.boundaryParticles();
  const long groups = static_cast<long>((fluid.size() + LaneGroup::lanes - 1) / LaneGroup::lanes);
  const long boundaries = static_cast<long>(boundary.size());

#pragma omp parallel
  {
    PairBuffer<Dim> buffer;  // this thread's

    // Fluid particles, 8 at a time in memory order.
#pragma omp for schedule(dynamic, 32) nowait
    for (long g = 0; g < groups; ++g) {
      const std::size_t from = static_cast<std::size_t>(g) * LaneGroup::lanes;
      const std::size_t count = std::min(LaneGroup::lanes, fluid.size() - from);
      const LaneGroup group(list, fluid.data() + from, count);
      LaneSums<Dim> sums;
      groupSums<Dim, Kernel, Models>(state.data(), group, list, constants, models, buffer, sums);
      for (std::size_t l = 0; l < count; ++l) {
        const std::size_t i = group.particle[l];
        double drho = sums.densityRate[l];
        if (models.diffusion != DensityDiffusion::none)
          drho += 2.0 * coeff.diffusion * sums.diffusion[l];
        out.densityRate[i] = drho;
        out.maxMu[i] = sums.maxMu[l];
        Vec<Dim> acc, xs;
        for (int a = 0; a < Dim; ++a) {
          acc[a] = sums.acceleration[a][l];
          xs[a] = sums.xsph[a][l];
        }
        out.acceleration[i] = acc + gravity;
        if (models.xsph != XsphMode::off) out.xsph[i] = coeff.xsphEpsilon * xs;
      }
    }

    // Boundary particles: continuity only (their lists hold fluid neighbours only), one pass.
#pragma omp for schedule(dynamic, 256)
    for (long b = 0; b < boundaries; ++b) {
      const std::size_t i = boundary[static_cast<std::size_t>(b)];
      const PairState<Dim>& pi = state[i];
      double drho = 0.0, maxMu = 0.0;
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
