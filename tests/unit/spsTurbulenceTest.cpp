// Unit tests of the SPS turbulence model (src/models/spsTurbulence.h) on a lattice of water,
// against the continuum's values worked out by hand: the eddy viscosity of a uniform shear, no
// force from a uniform stress, and the divergence of the stress of a parabolic profile.
//
// On the lattice, the SPH gradient of a linear or quadratic field is exact but for one factor,
// the kernel's lattice moment m = -sum_j V_j z_ij^2 F_ij (1 for the continuum's integral; 1.0105
// for the cubic spline at h = 1.3 dx in 2D): the odd moments vanish by symmetry. A gradient is m
// times the continuum's, a stress quadratic in it m^2 times, its divergence m^3 times. The tests
// compute m from the lattice and hold the model to the continuum's values times it, to 1e-9.
#include <gtest/gtest.h>

#include <cmath>

#include "latticeBlock.h"
#include "models/spsTurbulence.h"

namespace {

using namespace sph;

using test::Block;
using test::dx;
using test::h;
using test::rho;

const SpsCoefficients coefficients{0.12, 0.0066, dx};

// The SPS acceleration alone (the rates start at zero).
template <int Dim>
Rates<Dim> spsRates(const Block<Dim>& b, SpsTurbulence<Dim>& sps) {
  Rates<Dim> r;
  r.resize(b.p.size(), false);
  for (auto& a : r.acceleration) a.setZero();
  sps(b.state, b.p.kind, b.list, r);
  return r;
}

// Uniform shear v_x = gamma z: S_xz = gamma / 2, |S| = sqrt(2 S:S) = gamma, so nu_t =
// (C_s dx)^2 gamma = (0.0012)^2 * 4 = 5.76e-6 m^2/s and tau_xz / rho = nu_t gamma; the stress
// is the same everywhere, so it exerts no force where the support is full.
template <int Dim>
void uniformShear() {
  constexpr double gamma = 4.0;
  Block<Dim> b(0.1, [](const Vec<Dim>& x) {
    Vec<Dim> v = Vec<Dim>::Zero();
    v[0] = gamma * x[Dim - 1];
    return v;
  });
  SpsTurbulence<Dim> sps(KernelType::cubicSpline, h, coefficients);
  const Rates<Dim> r = spsRates(b, sps);
  const std::size_t i = b.middle;
  const double m = b.latticeMoment(CubicSpline<Dim>(h));
  EXPECT_NEAR(m, 1.0, 0.02) << "the lattice moment of a full support";
  const double nuT = 0.12 * dx * 0.12 * dx * gamma * m;
  EXPECT_NEAR(sps.velocityGradient(i)(0, Dim - 1), gamma * m, 1e-9 * gamma);
  // Particles near the block's edges see less of the shear: the largest nu_t is the interior's.
  EXPECT_NEAR(sps.maxEddyViscosity(), nuT, 1e-9 * nuT);
  EXPECT_NEAR(sps.stressOverRho2(i)(0, Dim - 1) * rho, nuT * gamma * m, 1e-9 * nuT * gamma);
  // The force of the stress's own size, m_j tau / rho^2 grad W summed one-sidedly, is about
  // nu_t gamma / (2h) = 2.2e-3 m/s^2; the symmetric sum cancels it to round-off.
  EXPECT_LT(r.acceleration[i].norm(), 1e-12 * nuT * gamma / h);
}

TEST(SpsTurbulence, UniformShearHasTheSmagorinskyViscosityAndNoForce2D) { uniformShear<2>(); }
TEST(SpsTurbulence, UniformShearHasTheSmagorinskyViscosityAndNoForce3D) { uniformShear<3>(); }

// Parabolic profile v_x = a z^2 (z > 0): S_xz = a z, |S| = 2 a z, nu_t = (C_s dx)^2 2 a z,
//   tau_xz / rho = 2 nu_t S_xz = 4 (C_s dx)^2 a^2 z^2, so dv_x/dt = d(tau_xz/rho)/dz
//   = 8 (C_s dx)^2 a^2 z;
//   the isotropic part -(2/3) C_I dx^2 |S|^2 = -(8/3) C_I dx^2 a^2 z^2 gives
//   dv_z/dt = -(16/3) C_I dx^2 a^2 z.
// With the lattice moment: the gradient m times, the divergence m^3 times these.
TEST(SpsTurbulence, ParabolicProfileGivesTheStressDivergence2D) {
  constexpr double a = 50.0;
  Block<2> b(0.2, [](const Vec<2>& x) { return Vec<2>(a * x[1] * x[1], 0.0); });
  SpsTurbulence<2> sps(KernelType::cubicSpline, h, coefficients);
  const Rates<2> r = spsRates(b, sps);
  const std::size_t i = b.middle;
  const double z = b.p.position[i][1];
  const double cs2 = 0.12 * dx * 0.12 * dx;
  const double m = b.latticeMoment(CubicSpline<2>(h)), m3 = m * m * m;
  const double ax = 8.0 * cs2 * a * a * z * m3,
               az = -16.0 / 3.0 * 0.0066 * dx * dx * a * a * z * m3;
  EXPECT_NEAR(sps.velocityGradient(i)(0, 1), 2.0 * a * z * m, 1e-9 * 2.0 * a * z);
  EXPECT_NEAR(r.acceleration[i][0], ax, 1e-9 * ax);
  EXPECT_NEAR(r.acceleration[i][1], az, 1e-9 * std::abs(az));
}

// The same with the Wendland kernel, whose lattice moment differs (0.974): the model sees the
// kernel only through grad W.
TEST(SpsTurbulence, ParabolicProfileWithWendland2D) {
  constexpr double a = 50.0;
  Block<2> b(0.2, [](const Vec<2>& x) { return Vec<2>(a * x[1] * x[1], 0.0); });
  SpsTurbulence<2> sps(KernelType::wendlandC2, h, coefficients);
  const Rates<2> r = spsRates(b, sps);
  const double z = b.p.position[b.middle][1];
  const double m = b.latticeMoment(WendlandC2<2>(h));
  EXPECT_NEAR(m, 1.0, 0.05) << "the lattice moment of a full support";
  const double ax = 8.0 * 0.12 * dx * 0.12 * dx * a * a * z * m * m * m;
  EXPECT_NEAR(r.acceleration[b.middle][0], ax, 1e-9 * ax);
}

}  // namespace

namespace {

// The largest eddy viscosity (the viscous step limit's) is over the counted particles only: a
// parallel run's halo, whose outer layers miss neighbours, must not set its step. In the
// parabolic profile the shear grows with z; counting the lower half only, the largest is the
// lower half's own, below the whole block's.
TEST(SpsTurbulence, LargestEddyViscosityIsOverTheCountedParticles) {
  constexpr double a = 50.0;
  Block<2> b(0.2, [](const Vec<2>& x) { return Vec<2>(a * x[1] * x[1], 0.0); });
  SpsTurbulence<2> sps(KernelType::cubicSpline, h, coefficients);
  Rates<2> r;
  r.resize(b.p.size(), false);
  sps(b.state, b.p.kind, b.list, r);
  const double all = sps.maxEddyViscosity();
  double zMid = 0.0;
  for (const Vec<2>& x : b.p.position) zMid = std::max(zMid, 0.5 * x[1]);
  std::vector<std::uint8_t> counted(b.p.size());
  double expected = 0.0;
  for (std::size_t i = 0; i < b.p.size(); ++i) {
    counted[i] = b.p.position[i][1] < zMid;
    if (counted[i] && b.p.kind[i] == Kind::fluid)
      expected = std::max(expected, SpsTurbulence<2>::eddyViscosity(sps.velocityGradient(i), coefficients));
  }
  sps(b.state, b.p.kind, b.list, r, counted.data());
  EXPECT_EQ(sps.maxEddyViscosity(), expected);
  EXPECT_LT(sps.maxEddyViscosity(), 0.75 * all);
}

}  // namespace
