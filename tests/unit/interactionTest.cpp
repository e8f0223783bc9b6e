// Unit tests of the interaction loop's XSPH term (src/models/interaction.h): which neighbours it
// counts in each mode, against the formula evaluated by hand, and that a run without XSPH
// carries no correction at all.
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
    Rates<2> out;
    const InteractionCoefficients coeff{h, 0.08, 0.0, epsilon};
    selectRates<2>(s)(state, p.kind, list, coeff, Vec<2>(0.0, -9.81), out);
    return out;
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

}  // namespace
