// Unit tests of the interaction loop's optional terms (src/models/interaction.h): XSPH (which
// neighbours it counts in each mode, and that a run without it carries no correction at all),
// laminar viscosity and density diffusion, each against its formula evaluated by hand.
#include <gtest/gtest.h>

#include "kernels/kernels.h"
#include "models/interaction.h"
#include "neighbours/neighbourList.h"

namespace {

using namespace sph;

// Two fluid particles side by side and a boundary particle below the first; only the first
// moves, so XSPH pulls it towards its neighbours' (zero) velocity.
struct ThreeParticles {
  static constexpr double dx = 0.01, h = 0.013, rho = 1000.0, mass = 0.1, epsilon = 0.5;
  ParticleSet<2> p;
  Domain<2> domain;
  NeighbourList<2> list{makeDomain(), 2.0 * h, 0.2 * 2.0 * h};
  std::vector<PairState<2>> state;

  static Domain<2> makeDomain() {
    Domain<2> d;
    d.min = Vec<2>(-0.1, -0.1);
    d.max = Vec<2>(0.1, 0.1);
    return d;
  }

  ThreeParticles() {
    p.resize(3);
    p.position = {Vec<2>(0.0, 0.0), Vec<2>(dx, 0.0), Vec<2>(0.0, -dx)};
    p.velocity = {Vec<2>(1.0, 0.0), Vec<2>(0.0, 0.0), Vec<2>(0.0, 0.0)};
    p.density = {rho, rho, rho};
    p.mass = {mass, mass, mass};
    p.kind = {Kind::fluid, Kind::fluid, Kind::fixedBoundary};
    p.id = {0, 1, 2};
    list.build(p.position, p.id, p.kind);
    packState(p.position, p.velocity, p.density, p, Tait(rho, 7.0, 20.0), state);
  }

  Rates<2> rates(XsphMode mode) const {
    ModelSettings s;
    s.xsph = mode;
    return rates(s, {h, 0.08, 0.0, epsilon});
  }

  Rates<2> rates(const ModelSettings& s, const InteractionCoefficients& coeff) const {
    Rates<2> out;
    selectRates<2>(s)(state, list, coeff, Vec<2>(0.0, -9.81), out);
    return out;
  }

  // x_ij . grad W / (r^2 + 0.01 h^2) for a neighbour at distance dx: dx^2 F / (dx^2 + 0.01 h^2).
  static double laplacianWeight() {
    return dx * dx * CubicSpline<2>(h).gradFactor(dx) / (dx * dx + 0.01 * h * h);
  }

  // -epsilon m_j 2 / (rho_i + rho_j) W(dx) v_ij of one neighbour at distance dx, for particle 0.
  static double oneNeighbour() {
    return -epsilon * mass * (2.0 / (rho + rho)) * CubicSpline<2>(h).W(dx) * 1.0;
  }
};

TEST(InteractionXsph, FluidModeSkipsBoundaryNeighbours) {
  const ThreeParticles c;
  const Rates<2> r = c.rates(XsphMode::fluid);
  ASSERT_EQ(r.xsph.size(), 3u);
  EXPECT_NEAR(r.xsph[0].x(), ThreeParticles::oneNeighbour(), 1e-15);
  EXPECT_EQ(r.xsph[0].y(), 0.0);
  EXPECT_EQ(r.xsph[2], Vec<2>::Zero()) << "boundary particles get no correction";
}

TEST(InteractionXsph, AllModeCountsBoundaryNeighbours) {
  const ThreeParticles c;
  const Rates<2> r = c.rates(XsphMode::all);
  ASSERT_EQ(r.xsph.size(), 3u);
  // The boundary particle is at the same distance and at rest: the same pull once more.
  EXPECT_NEAR(r.xsph[0].x(), 2.0 * ThreeParticles::oneNeighbour(), 1e-15);
}

TEST(InteractionXsph, OffCarriesNoCorrection) {
  const ThreeParticles c;
  const Rates<2> off = c.rates(XsphMode::off);
  EXPECT_TRUE(off.xsph.empty());
  // Everything else is the same as with XSPH on.
  const Rates<2> on = c.rates(XsphMode::fluid);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(off.acceleration[i], on.acceleration[i]);
    EXPECT_EQ(off.densityRate[i], on.densityRate[i]);
  }
}

// Lo & Shao laminar viscosity: particle 0 (moving at 1 m/s along x) is slowed by both its
// fluid and its boundary neighbour (no slip), by m_j 4 nu x.gradW / ((rho_i + rho_j)(r^2 + eta^2))
// v_ij each; particle 1 is dragged along by the same amount with the opposite sign.
TEST(InteractionLaminar, MatchesLoAndShaoByHand) {
  const ThreeParticles c;
  ModelSettings s;
  s.viscosity = ViscosityModel::laminar;
  s.xsph = XsphMode::off;
  const double nu = 1e-3;
  InteractionCoefficients coeff{ThreeParticles::h, 0.0, 0.0, 0.0};
  coeff.nu = nu;
  const Rates<2> r = c.rates(s, coeff);
  ModelSettings inviscid = s;
  inviscid.viscosity = ViscosityModel::none;
  const Rates<2> base = c.rates(inviscid, coeff);
  const double rho = ThreeParticles::rho, m = ThreeParticles::mass;
  const double onePair = m * 4.0 * nu * ThreeParticles::laplacianWeight() / (2.0 * rho) * 1.0;
  EXPECT_LT(onePair, 0.0) << "viscosity must oppose the relative velocity";
  EXPECT_NEAR(r.acceleration[0].x() - base.acceleration[0].x(), 2.0 * onePair, 1e-15);
  EXPECT_NEAR(r.acceleration[1].x() - base.acceleration[1].x(), -onePair, 1e-15);
  EXPECT_EQ(r.acceleration[0].y(), base.acceleration[0].y());
  EXPECT_EQ(r.densityRate, base.densityRate) << "viscosity leaves continuity alone";
}

// Molteni & Colagrossi: a denser particle loses density to its fluid neighbours at the rate
// 2 delta h c0 V_j (rho_i - rho_j) x.gradW / (r^2 + eta^2), and never to boundary neighbours.
TEST(InteractionDensityDiffusion, MolteniColagrossiByHand) {
  ThreeParticles c;
  c.p.velocity[0].setZero();
  c.p.density = {1010.0, 1000.0, 1020.0};
  packState(c.p.position, c.p.velocity, c.p.density, c.p, Tait(1000.0, 7.0, 20.0), c.state);
  ModelSettings s;
  s.xsph = XsphMode::off;
  s.viscosity = ViscosityModel::none;
  s.densityDiffusion = DensityDiffusion::molteniColagrossi;
  InteractionCoefficients coeff{ThreeParticles::h, 0.0, 0.0, 0.0};
  coeff.diffusion = 0.1 * ThreeParticles::h * 20.0;
  const Rates<2> r = c.rates(s, coeff);
  ModelSettings plain = s;
  plain.densityDiffusion = DensityDiffusion::none;
  const Rates<2> base = c.rates(plain, coeff);
  const double m = ThreeParticles::mass;
  const double expected0 =
      2.0 * coeff.diffusion * (m / 1000.0) * (1010.0 - 1000.0) * ThreeParticles::laplacianWeight();
  EXPECT_LT(expected0, 0.0);
  EXPECT_NEAR(r.densityRate[0] - base.densityRate[0], expected0, 1e-12);
  const double expected1 =
      2.0 * coeff.diffusion * (m / 1010.0) * (1000.0 - 1010.0) * ThreeParticles::laplacianWeight();
  EXPECT_NEAR(r.densityRate[1] - base.densityRate[1], expected1, 1e-12);
  EXPECT_EQ(r.densityRate[2], base.densityRate[2]) << "boundary particles are not diffused";
  EXPECT_EQ(r.acceleration, base.acceleration);
}

// Fourtakas et al.: a column at hydrostatic density (rho0 g dz / c0^2 per metre) is left
// alone, where Molteni & Colagrossi diffuse it.
TEST(InteractionDensityDiffusion, FourtakasLeavesHydrostaticWaterAlone) {
  ThreeParticles c;
  const double rho0 = 1000.0, c0 = 20.0, g = 9.81;
  c.p.kind[2] = Kind::fluid;  // a vertical pair of fluid particles: 0 above 2
  c.list.build(c.p.position, c.p.id, c.p.kind);
  c.p.velocity[0].setZero();
  const double dz = ThreeParticles::dx;
  c.p.density = {rho0, rho0, rho0 + rho0 * g * dz / (c0 * c0)};
  packState(c.p.position, c.p.velocity, c.p.density, c.p, Tait(rho0, 7.0, c0), c.state);
  ModelSettings s;
  s.xsph = XsphMode::off;
  s.viscosity = ViscosityModel::none;
  InteractionCoefficients coeff{ThreeParticles::h, 0.0, 0.0, 0.0};
  coeff.diffusion = 0.1 * ThreeParticles::h * c0;
  coeff.hydrostatic = rho0 / (c0 * c0);
  s.densityDiffusion = DensityDiffusion::none;
  const Rates<2> base = c.rates(s, coeff);
  s.densityDiffusion = DensityDiffusion::fourtakas;
  const Rates<2> fourtakas = c.rates(s, coeff);
  s.densityDiffusion = DensityDiffusion::molteniColagrossi;
  const Rates<2> molteni = c.rates(s, coeff);
  for (std::size_t i : {0u, 2u}) {
    const double diffused = std::abs(molteni.densityRate[i] - base.densityRate[i]);
    EXPECT_GT(diffused, 1e-3) << i;
    // Left alone up to the round-off of rho_i - rho_j (1e-13 of 1000 kg/m^3).
    EXPECT_LT(std::abs(fourtakas.densityRate[i] - base.densityRate[i]), 1e-9 * diffused) << i;
  }
}

}  // namespace
