// The generic interaction loop (the models chosen at run time, for the combinations that are not
// specialised: models/compiledModels.h) gives the same rates, to the bit, as a specialisation
// of the same models, for every combination of viscosity, XSPH and density diffusion: both
// evaluate the same pair terms in the same order; only the tests of the models differ
// (constants in a specialisation, branches in the generic loop). Both give the rates of the
// one-pass loop that their three stages replaced, to the bit. And selectRates picks a
// specialisation where there is one (and the generic loop for boundary.penetrationBeta).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "kernels/kernels.h"
#include "models/interaction.h"
#include "neighbours/neighbourList.h"

namespace {

using namespace sph;

// A block of water over a floor, every particle moving and compressed differently (random,
// seeded): every pair term is non-zero somewhere; the fluid particles' lists of many lengths.
struct RandomBlock {
  static constexpr double dx = 0.01, h = 0.013;
  ParticleSet<2> p;
  NeighbourList<2> list{makeDomain(), 2.0 * h, 0.2 * 2.0 * h};
  std::vector<PairState<2>> state;

  static Domain<2> makeDomain() {
    Domain<2> d;
    d.min = Vec<2>(-0.05, -0.05);
    d.max = Vec<2>(0.25, 0.25);
    return d;
  }

  RandomBlock() {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> jitter(-0.2 * dx, 0.2 * dx), speed(-1.0, 1.0),
        compression(0.99, 1.02);
    for (int k = 0; k < 20; ++k) {  // the floor: two rows of boundary particles
      for (int row = 0; row < 2; ++row) {
        p.position.push_back(Vec<2>(k * dx, -row * dx));
        p.kind.push_back(Kind::fixedBoundary);
        p.velocity.push_back(Vec<2>::Zero());
      }
    }
    for (int k = 0; k < 20; ++k) {
      for (int row = 1; row <= 10; ++row) {
        p.position.push_back(Vec<2>(k * dx + jitter(random), row * dx + jitter(random)));
        p.kind.push_back(Kind::fluid);
        p.velocity.push_back(Vec<2>(speed(random), speed(random)));
      }
    }
    // Three more: 203 fluid particles, so that the loop's last group of 8 is short of lanes;
    // one of them alone, out of everyone's reach (an empty list).
    for (const Vec<2>& x : {Vec<2>(0.055, 0.113), Vec<2>(0.14, 0.108), Vec<2>(0.22, 0.22)}) {
      p.position.push_back(x);
      p.kind.push_back(Kind::fluid);
      p.velocity.push_back(Vec<2>(speed(random), speed(random)));
    }
    const std::size_t n = p.position.size();
    for (std::size_t i = 0; i < n; ++i) {
      p.density.push_back(1000.0 * compression(random));
      p.mass.push_back(0.1);
      p.id.push_back(i);
    }
    list.build(p.position, p.id, p.kind);
    packState(p.position, p.velocity, p.density, p, Tait(1000.0, 7.0, 20.0), state);
  }

  // penetrationBeta: boundary.penetrationBeta, which only the generic loop runs.
  static InteractionCoefficients coefficients(double penetrationBeta = 0.0) {
    return {h, 0.08, 0.1, 0.5, 1e-6, 0.1 * h * 20.0, 1000.0 / 400.0, penetrationBeta};
  }
  static Vec<2> gravity() { return Vec<2>(0.0, -9.81); }

  template <typename Models>
  Rates<2> rates(const compiled::RuntimeModels& runtime, double penetrationBeta = 0.0) const {
    Rates<2> out;
    computeRates<2, CubicSpline<2>, Models>(state, list, coefficients(penetrationBeta),
                                             runtime, gravity(), out);
    return out;
  }
};

// f.template operator()<V, X, D>() for every combination of the models, with the combination
// in the failure messages.
template <typename F>
void forEachCombination(F&& f) {
  compiled::forEachValue(compiled::Viscosities{}, [&]<ViscosityModel V>() {
    compiled::forEachValue(compiled::XsphModes{}, [&]<XsphMode X>() {
      compiled::forEachValue(compiled::DensityDiffusions{}, [&]<DensityDiffusion D>() {
        SCOPED_TRACE(::testing::Message() << "viscosity " << static_cast<int>(V) << ", xsph "
                                          << static_cast<int>(X) << ", diffusion "
                                          << static_cast<int>(D));
        f.template operator()<V, X, D>();
      });
    });
  });
}

template <ViscosityModel V, XsphMode X, DensityDiffusion D>
void expectGenericEqualsSpecialised(const RandomBlock& block) {
  const compiled::RuntimeModels runtime{V, X, D};
  const Rates<2> fixed = block.rates<compiled::FixedModels<V, X, D>>(runtime);
  const Rates<2> generic = block.rates<compiled::RuntimeModels>(runtime);
  ASSERT_EQ(fixed.xsph.size(), generic.xsph.size());
  EXPECT_EQ(fixed.xsph.empty(), X == XsphMode::off);
  for (std::size_t i = 0; i < block.p.size(); ++i) {
    ASSERT_EQ(fixed.acceleration[i], generic.acceleration[i]) << "particle " << i;
    ASSERT_EQ(fixed.densityRate[i], generic.densityRate[i]) << "particle " << i;
    ASSERT_EQ(fixed.maxMu[i], generic.maxMu[i]) << "particle " << i;
    if (!fixed.xsph.empty()) {
      ASSERT_EQ(fixed.xsph[i], generic.xsph[i]) << "particle " << i;
    }
  }
}

TEST(InteractionFallback, GenericLoopEqualsEverySpecialisationToTheBit) {
  const RandomBlock block;
  forEachCombination([&]<ViscosityModel V, XsphMode X, DensityDiffusion D>() {
    expectGenericEqualsSpecialised<V, X, D>(block);
  });
}

// The one-pass pair loop that the interaction loop's three stages replaced (doc/design.md
// section 7.6), scalar, for the fluid particles: each pair's terms evaluated and summed in list
// order. The three stages must give its rates to the bit, whatever vector width the processor
// picked for their pair terms.
template <typename Models>
void onePassFluidRates(const RandomBlock& block, const compiled::RuntimeModels& runtime,
                       std::size_t i, double& drho, double& maxMu, Vec<2>& acc, Vec<2>& xs,
                       double penetrationBeta = 0.0) {
  const Models models = modelsOf<Models>(runtime);
  const InteractionCoefficients coeff = RandomBlock::coefficients(penetrationBeta);
  const CubicSpline<2> kernel(coeff.h);
  const ArtificialViscosity av(coeff.alpha, coeff.beta, coeff.h, coeff.penetrationBeta);
  const Vec<2> hydrostaticGradient = coeff.hydrostatic * RandomBlock::gravity();
  const PairState<2>& pi = block.state[i];
  drho = 0.0;
  maxMu = 0.0;
  acc = xs = Vec<2>::Zero();
  double diffusion = 0.0;
  for (const std::uint32_t* e = block.list.begin(i); e != block.list.end(i); ++e) {
    const PairState<2>& pj = block.state[NeighbourList<2>::index(*e)];
    const Vec<2> xij = pi.position - (pj.position + block.list.shift(*e));
    const double r2 = xij.squaredNorm();
    if (r2 >= kernel.support2) continue;
    const double r = std::sqrt(r2);
    const double F = kernel.gradFactor(r);
    const Vec<2> vij = pi.velocity - pj.velocity;
    const double vDotX = vij.dot(xij);
    drho += pairTerms::continuity(pj.mass, vDotX, F);
    const double mu = av.mu(vDotX, r2);
    maxMu = std::max(maxMu, std::abs(mu));
    const double invRhoMean = pairTerms::inverseMeanDensity(pi, pj);
    const double fluidNeighbour = NeighbourList<2>::isBoundary(*e) ? 0.0 : 1.0;
    // boundary.penetrationBeta: the generic loop's only (the specialisations are not chosen for it).
    const double quadratic =
        std::is_same_v<Models, compiled::RuntimeModels> ? av.quadratic(fluidNeighbour) : av.beta;
    const double riemann =
        models.viscosity == ViscosityModel::riemann
            ? pairTerms::riemannDissipation(coeff.riemannEta, mu, r, coeff.h, pi.soundSpeed,
                                            pj.soundSpeed, pi.density, pj.density)
            : 0.0;
    const double momentum =
        pairTerms::momentum(models, pi, pj, av, vDotX, mu, invRhoMean, quadratic, riemann);
    acc -= pairTerms::pressureForce(pj.mass, momentum, F) * xij;
    const double laplacian = pairTerms::laplacian(r2, F, av.eta2);
    if (models.viscosity == ViscosityModel::laminar)
      acc += pairTerms::laminar(pj.mass, coeff.nu, invRhoMean, laplacian) * vij;
    if (models.diffusion != DensityDiffusion::none) {
      double difference = pi.density - pj.density;
      if (models.diffusion == DensityDiffusion::fourtakas)
        difference -= hydrostaticGradient.dot(xij);
      diffusion += fluidNeighbour * (pj.mass / pj.density) * difference * laplacian;
    }
    if (models.xsph == XsphMode::all) xs -= (pj.mass * invRhoMean * kernel.W(r)) * vij;
    if (models.xsph == XsphMode::fluid)
      xs -= (pj.mass * invRhoMean * (fluidNeighbour * kernel.W(r))) * vij;
  }
  if (models.diffusion != DensityDiffusion::none) drho += 2.0 * coeff.diffusion * diffusion;
  acc += RandomBlock::gravity();
  xs *= coeff.xsphEpsilon;
}

template <ViscosityModel V, XsphMode X, DensityDiffusion D>
void expectOnePassBits(const RandomBlock& block) {
  const compiled::RuntimeModels runtime{V, X, D};
  const Rates<2> rates = block.rates<compiled::FixedModels<V, X, D>>(runtime);
  int fluid = 0;
  for (std::size_t i = 0; i < block.p.size(); ++i) {
    if (block.p.kind[i] != Kind::fluid) continue;
    ++fluid;
    double drho, maxMu;
    Vec<2> acc, xs;
    onePassFluidRates<compiled::FixedModels<V, X, D>>(block, runtime, i, drho, maxMu, acc, xs);
    ASSERT_EQ(rates.densityRate[i], drho) << "particle " << i;
    ASSERT_EQ(rates.maxMu[i], maxMu) << "particle " << i;
    ASSERT_EQ(rates.acceleration[i], acc) << "particle " << i;
    if (X != XsphMode::off) ASSERT_EQ(rates.xsph[i], xs) << "particle " << i;
  }
  EXPECT_EQ(fluid, 203);
}

// On the disordered block (jittered positions, random velocities and densities), where every
// select of the pair terms goes both ways.
TEST(InteractionFallback, ThreeStagesGiveTheOnePassLoopsBits) {
  const RandomBlock block;
  forEachCombination([&]<ViscosityModel V, XsphMode X, DensityDiffusion D>() {
    expectOnePassBits<V, X, D>(block);
  });
}

// boundary.penetrationBeta (Monaghan's beta on fluid-boundary pairs), which only the generic loop
// runs: its three stages give the one-pass loop's bits with it too, and it changes the rates of
// the water next to the floor and nothing else, with either viscosity model it goes with.
TEST(InteractionFallback, PenetrationBetaInTheGenericLoopGivesTheOnePassBits) {
  const RandomBlock block;
  // With the artificial viscosity and with the Riemann dissipation (where it is the same term
  // on its own).
  for (const ViscosityModel viscosity : {ViscosityModel::artificial, ViscosityModel::riemann}) {
    compiled::forEachValue(compiled::XsphModes{}, [&]<XsphMode X>() {
      SCOPED_TRACE(::testing::Message() << "viscosity " << static_cast<int>(viscosity));
      const compiled::RuntimeModels runtime{viscosity, X, DensityDiffusion::fourtakas};
      const Rates<2> with = block.rates<compiled::RuntimeModels>(runtime, 0.7);
      const Rates<2> without = block.rates<compiled::RuntimeModels>(runtime);
      int changed = 0, floorNeighbours = 0;
      for (std::size_t i = 0; i < block.p.size(); ++i) {
        if (block.p.kind[i] != Kind::fluid) continue;
        double drho, maxMu;
        Vec<2> acc, xs;
        onePassFluidRates<compiled::RuntimeModels>(block, runtime, i, drho, maxMu, acc, xs, 0.7);
        ASSERT_EQ(with.acceleration[i], acc) << "particle " << i;
        ASSERT_EQ(with.densityRate[i], drho) << "particle " << i;
        bool nearFloor = false;
        for (const std::uint32_t* e = block.list.begin(i); e != block.list.end(i); ++e)
          nearFloor = nearFloor || NeighbourList<2>::isBoundary(*e);
        floorNeighbours += nearFloor;
        if (!nearFloor) ASSERT_EQ(with.acceleration[i], without.acceleration[i]) << "particle " << i;
        changed += with.acceleration[i] != without.acceleration[i];
        ASSERT_EQ(with.densityRate[i], without.densityRate[i]) << "momentum only";
      }
      EXPECT_GT(changed, 10) << "the term acts on water approaching the floor";
      EXPECT_LE(changed, floorNeighbours);
    });
  }
}

// selectRates: the seed's models and the deltaSPH setting run their specialisations (the
// latter ran the generic loop before it had one), a combination no tutorial selects (laminar
// viscosity, XSPH over all neighbours, Molteni-Colagrossi diffusion) the generic loop.
TEST(InteractionFallback, SelectsASpecialisationWhereThereIsOne) {
  ModelSettings seed;  // artificial viscosity, XSPH over fluid neighbours, no diffusion
  EXPECT_EQ(selectRates<2>(seed).loop(),
            (&computeRates<2, CubicSpline<2>,
                           compiled::FixedModels<ViscosityModel::artificial, XsphMode::fluid,
                                                 DensityDiffusion::none>>));
  ModelSettings deltaSph;  // the studies' deltaSPH setting: Wendland C2, XSPH off, Fourtakas
  deltaSph.kernel = KernelType::wendlandC2;
  deltaSph.xsph = XsphMode::off;
  deltaSph.densityDiffusion = DensityDiffusion::fourtakas;
  EXPECT_EQ(selectRates<2>(deltaSph).loop(),
            (&computeRates<2, WendlandC2<2>,
                           compiled::FixedModels<ViscosityModel::artificial, XsphMode::off,
                                                 DensityDiffusion::fourtakas>>));
  ModelSettings rare;
  rare.viscosity = ViscosityModel::laminar;
  rare.xsph = XsphMode::all;
  rare.densityDiffusion = DensityDiffusion::molteniColagrossi;
  EXPECT_EQ(selectRates<2>(rare).loop(),
            (&computeRates<2, CubicSpline<2>, compiled::RuntimeModels>));
  ModelSettings penetration;  // the seed's models with boundary.penetrationBeta
  penetration.penetrationBeta = 2.0;
  EXPECT_EQ(selectRates<2>(penetration).loop(),
            (&computeRates<2, CubicSpline<2>, compiled::RuntimeModels>));
}

}  // namespace
