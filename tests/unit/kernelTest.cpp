// Unit tests of the smoothing kernels (src/kernels/kernels.h): normalisation, consistency of
// gradFactor with W, antisymmetry of the pair gradient, continuity and compact support, and the
// accuracy of SPH interpolation of a linear field on a regular lattice; and the one dispatch from
// a KernelType to its kernel (src/kernels/withKernel.h).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "core/vector.h"
#include "kernels/kernels.h"
#include "kernels/withKernel.h"

namespace {

using sph::CubicSpline;
using sph::Vec;
using sph::WendlandC2;

constexpr double pi = std::numbers::pi;

// 5-point Gauss-Legendre rule on [-1, 1]: exact for polynomials of degree 9 or less.
constexpr std::array<double, 5> glNode{0.0, -0.5384693101056830910363144,
                                       0.5384693101056830910363144, -0.9061798459386639927976269,
                                       0.9061798459386639927976269};
constexpr std::array<double, 5> glWeight{0.5688888888888888888888889, 0.4786286704993664680412915,
                                         0.4786286704993664680412915, 0.2369268850561890875142640,
                                         0.2369268850561890875142640};

// Composite Gauss-Legendre quadrature of f over [a, b] with n panels.
template <typename F>
double integrate(F&& f, double a, double b, int n = 16) {
  const double width = (b - a) / n;
  double sum = 0.0;
  for (int p = 0; p < n; ++p) {
    const double mid = a + (p + 0.5) * width;
    for (std::size_t k = 0; k < glNode.size(); ++k)
      sum += glWeight[k] * f(mid + 0.5 * width * glNode[k]);
  }
  return 0.5 * width * sum;
}

// Area of the unit circle's perimeter (2D) or the unit sphere's surface (3D): the measure of a
// shell of radius r is surface<Dim> * r^(Dim-1) dr.
template <int Dim>
constexpr double surface = Dim == 2 ? 2.0 * pi : 4.0 * pi;

// Integral of g(r) over the whole support as a radial integral, split at r = h where the cubic
// spline's second derivative jumps. Both kernels are piecewise polynomial in r on [0, h] and
// [h, 2h] (up to degree 7 once multiplied by r^(Dim+1)), so the 5-point rule per panel is exact
// up to round-off.
template <int Dim, typename G>
double radialIntegral(double h, G&& g) {
  auto shell = [&](double r) { return g(r) * surface<Dim> * std::pow(r, Dim - 1); };
  return integrate(shell, 0.0, h) + integrate(shell, h, 2.0 * h);
}

template <typename K>
struct KernelTest : ::testing::Test {};

template <typename K>
struct DimOf;
template <template <int> class T, int D>
struct DimOf<T<D>> {
  static constexpr int value = D;
};

using Kernels = ::testing::Types<CubicSpline<2>, CubicSpline<3>, WendlandC2<2>, WendlandC2<3>>;
TYPED_TEST_SUITE(KernelTest, Kernels);

// The smoothing lengths exercised: a unit one, the reference scene's 1.3 * 0.005 m, and a large
// one.
constexpr std::array<double, 3> smoothingLengths{1.0, 0.0065, 7.3};

// Plain uniform deviates in [0, 1) from a 64-bit generator (reproducible on every library).
struct Random {
  std::uint64_t state;
  double operator()() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  }
};

TYPED_TEST(KernelTest, IntegratesToOneOverSupport) {
  constexpr int Dim = DimOf<TypeParam>::value;
  for (double h : smoothingLengths) {
    const TypeParam kernel(h);
    EXPECT_DOUBLE_EQ(kernel.support, 2.0 * h);
    EXPECT_DOUBLE_EQ(kernel.support2, 4.0 * h * h);
    const double integral = radialIntegral<Dim>(h, [&](double r) { return kernel.W(r); });
    // The quadrature is exact, so this is far tighter than needed to catch a wrong constant.
    EXPECT_NEAR(integral, 1.0, 1e-12) << "h = " << h;
  }
}

// Continuum counterpart of the gradient's consistency: -int x (x) grad W dV = I, i.e.
// -(1/Dim) int r^2 gradFactor(r) dV = 1 (integration by parts of int x_a d_b W = -delta_ab).
// This ties the normalisation of gradFactor to that of W.
TYPED_TEST(KernelTest, GradientFirstMomentIsIdentity) {
  constexpr int Dim = DimOf<TypeParam>::value;
  for (double h : smoothingLengths) {
    const TypeParam kernel(h);
    const double moment =
        -radialIntegral<Dim>(h, [&](double r) { return r * r * kernel.gradFactor(r); }) / Dim;
    EXPECT_NEAR(moment, 1.0, 1e-12) << "h = " << h;
  }
}

TYPED_TEST(KernelTest, GradFactorMatchesFiniteDifferenceOfW) {
  // Away from q = 1 (where the cubic spline's W'' jumps) and q = 2, so that the central
  // difference is second-order accurate: its truncation and round-off errors are both ~1e-10.
  for (double h : smoothingLengths) {
    const TypeParam kernel(h);
    const double d = 1e-5 * h;
    for (double q : {0.05, 0.2, 0.5, 0.8, 0.95, 1.05, 1.3, 1.6, 1.9}) {
      const double r = q * h;
      const double dWdr = (kernel.W(r + d) - kernel.W(r - d)) / (2.0 * d);
      const double expected = dWdr / r;
      EXPECT_NEAR(kernel.gradFactor(r), expected, 1e-6 * std::abs(expected))
          << "h = " << h << ", q = " << q;
      EXPECT_LT(kernel.gradFactor(r), 0.0) << "W must decrease with r, q = " << q;
    }
  }
}

TYPED_TEST(KernelTest, ValuesAtTheOrigin) {
  constexpr int Dim = DimOf<TypeParam>::value;
  const double h = 0.0065;
  const TypeParam kernel(h);
  // Closed forms: cubic spline W(0) = norm, gradFactor(0) = -3 norm / h^2 (from W = norm (1 -
  // 1.5 q^2 + ...)); Wendland C2 W(0) = norm, gradFactor(0) = -5 norm / h^2 (from W'' at 0).
  const bool cubic = std::string(TypeParam::name) == "cubicSpline";
  const double norm = cubic
                          ? (Dim == 2 ? 10.0 / (7.0 * pi * h * h) : 1.0 / (pi * h * h * h))
                          : (Dim == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h));
  EXPECT_NEAR(kernel.W(0.0), norm, 1e-14 * norm);
  const double g0 = (cubic ? -3.0 : -5.0) * norm / (h * h);
  EXPECT_NEAR(kernel.gradFactor(0.0), g0, 1e-14 * std::abs(g0));
  EXPECT_TRUE(std::isfinite(kernel.gradFactor(0.0)));
}

TYPED_TEST(KernelTest, PairGradientIsAntisymmetric) {
  constexpr int Dim = DimOf<TypeParam>::value;
  const double h = 0.0065;
  const TypeParam kernel(h);
  Random random{12345};
  int inside = 0;
  for (int n = 0; n < 2000; ++n) {
    Vec<Dim> xi, xj;
    for (int a = 0; a < Dim; ++a) {
      xi[a] = 0.3 + 3.0 * h * random();
      xj[a] = 0.3 + 3.0 * h * random();
    }
    const Vec<Dim> xij = xi - xj, xji = xj - xi;
    const Vec<Dim> gradI = xij * kernel.gradFactor(xij.norm());  // grad_i W_ij
    const Vec<Dim> gradJ = xji * kernel.gradFactor(xji.norm());  // grad_j W_ji
    if (xij.squaredNorm() < kernel.support2) ++inside;
    // x_i - x_j is exactly -(x_j - x_i) in IEEE arithmetic and both norms agree bit for bit, so
    // the antisymmetry (hence momentum conservation) is exact.
    for (int a = 0; a < Dim; ++a) EXPECT_EQ(gradI[a], -gradJ[a]);
    EXPECT_EQ(kernel.W(xij.norm()), kernel.W(xji.norm()));
  }
  EXPECT_GT(inside, 200);  // the sample does exercise the support
}

TYPED_TEST(KernelTest, ContinuousAtQOneAndVanishingAtQTwo) {
  for (double h : smoothingLengths) {
    const TypeParam kernel(h);
    const double w0 = kernel.W(0.0);
    const double below = std::nextafter(h, 0.0), above = std::nextafter(h, 2.0 * h);
    // Both branches meet at q = 1 (cubic spline: 1 - 1.5 + 0.75 = 0.25 = 0.25 (2 - 1)^3), with the
    // first derivative continuous too (-3 + 2.25 = -0.75 = -0.75 (2 - 1)^2 / 1).
    EXPECT_NEAR(kernel.W(below), kernel.W(above), 1e-12 * w0);
    EXPECT_NEAR(kernel.W(h), kernel.W(below), 1e-12 * w0);
    const double g0 = std::abs(kernel.gradFactor(0.0));
    EXPECT_NEAR(kernel.gradFactor(below), kernel.gradFactor(above), 1e-12 * g0);
    if (std::string(TypeParam::name) == "cubicSpline") {
      EXPECT_NEAR(kernel.W(h), 0.25 * kernel.norm, 1e-15 * kernel.norm);
    }
    // Compact support: zero at and beyond 2h, and going to zero continuously.
    EXPECT_EQ(kernel.W(2.0 * h), 0.0);
    EXPECT_EQ(kernel.W(2.5 * h), 0.0);
    EXPECT_EQ(kernel.W(100.0 * h), 0.0);
    EXPECT_EQ(kernel.gradFactor(2.0 * h), 0.0);
    EXPECT_EQ(kernel.gradFactor(3.0 * h), 0.0);
    const double edge = std::nextafter(2.0 * h, 0.0);
    EXPECT_GE(kernel.W(edge), 0.0);
    EXPECT_LT(kernel.W(edge), 1e-30 * w0);
    EXPECT_LT(std::abs(kernel.gradFactor(edge)), 1e-20 * g0);
    EXPECT_LT(kernel.W(1.999 * h), 1e-7 * w0);
  }
}

TYPED_TEST(KernelTest, NonNegativeAndNonIncreasing) {
  for (double h : smoothingLengths) {
    const TypeParam kernel(h);
    double previous = kernel.W(0.0);
    for (int k = 0; k <= 2400; ++k) {
      const double w = kernel.W(k * 2.5 * h / 2000.0);  // samples beyond the support as well
      ASSERT_GE(w, 0.0) << "k = " << k;
      ASSERT_LE(w, previous) << "k = " << k;
      previous = w;
    }
  }
}

// SPH sums over a regular lattice x_j = dx * k (all k in a block that covers the support of
// every evaluation point), with V_j = m_j / rho_j = dx^Dim and f(x) = a + b.x.
template <int Dim>
struct LatticeSums {
  double shepard = 0.0;                  // sum_j V_j W(x - x_j)
  double interpolant = 0.0;              // sum_j V_j f_j W(x - x_j)
  Vec<Dim> gradient = Vec<Dim>::Zero();  // sum_j V_j (f_j - f(x)) grad_x W(x - x_j)
};

template <typename K, int Dim>
LatticeSums<Dim> latticeSums(const K& kernel, double dx, const Vec<Dim>& x, double a,
                             const Vec<Dim>& b) {
  constexpr int n = 20;  // lattice indices 0..19 per axis; evaluation points sit near index 10
  const double volume = std::pow(dx, Dim);
  const double fx = a + b.dot(x);
  LatticeSums<Dim> s;
  int total = 1;
  for (int d = 0; d < Dim; ++d) total *= n;
  for (int t = 0; t < total; ++t) {
    Vec<Dim> xj;
    for (int d = 0, rest = t; d < Dim; ++d, rest /= n) xj[d] = (rest % n) * dx;
    const Vec<Dim> xij = x - xj;
    const double r = xij.norm();
    const double fj = a + b.dot(xj);
    const double w = kernel.W(r);
    s.shepard += volume * w;
    s.interpolant += volume * fj * w;
    s.gradient += volume * (fj - fx) * xij * kernel.gradFactor(r);
  }
  return s;
}

// Evaluation points: a lattice node, the cell centre, a face centre and generic points, all
// deep in the lattice's interior (offsets in units of dx from node 10).
template <int Dim>
std::vector<Vec<Dim>> evaluationPoints(double dx) {
  const std::vector<std::array<double, 3>> offsets{{0.0, 0.0, 0.0},  {0.5, 0.5, 0.5},
                                                   {0.5, 0.0, 0.0},  {0.3, 0.1, 0.7},
                                                   {0.9, 0.45, 0.2}, {0.25, 0.8, 0.6}};
  std::vector<Vec<Dim>> points;
  for (const auto& o : offsets) {
    Vec<Dim> x;
    for (int d = 0; d < Dim; ++d) x[d] = (10.0 + o[d]) * dx;
    points.push_back(x);
  }
  return points;
}

// Largest raw-sum errors measured over the points above (and a 6^Dim grid of offsets in the
// half cell) at h = 1.3 dx, to which the tolerances below add a margin:
//   kernel          |sum V W - 1|   |grad f - b| / |b|
//   cubicSpline 2D     1.07e-3          2.25e-2
//   cubicSpline 3D     4.35e-3          1.20e-2
//   wendlandC2  2D     1.05e-2          3.13e-2
//   wendlandC2  3D     9.50e-3          2.76e-2
// These are the lattice's discretisation errors at this h/dx (the kernel sum is not a partition
// of unity: by Poisson summation its error is the kernel's Fourier transform at the reciprocal
// lattice vectors), independent of dx, so 1e-3 is out of reach for the raw sums at h = 1.3 dx.
// A wrong normalisation constant or gradient factor gives errors of order one.
template <typename K>
struct RawTolerance;
template <>
struct RawTolerance<CubicSpline<2>> {
  static constexpr double value = 2e-3, gradient = 3e-2;
};
template <>
struct RawTolerance<CubicSpline<3>> {
  static constexpr double value = 6e-3, gradient = 2e-2;
};
template <>
struct RawTolerance<WendlandC2<2>> {
  static constexpr double value = 1.5e-2, gradient = 4e-2;
};
template <>
struct RawTolerance<WendlandC2<3>> {
  static constexpr double value = 1.5e-2, gradient = 4e-2;
};

// The slope b of the linear test field f = a + b.x.
template <int Dim>
Vec<Dim> linearSlope() {
  if constexpr (Dim == 2) {
    return Vec<Dim>(4.0, -2.0);
  } else {
    return Vec<Dim>(4.0, -2.0, 1.0);
  }
}

TYPED_TEST(KernelTest, LatticeInterpolationOfLinearField) {
  constexpr int Dim = DimOf<TypeParam>::value;
  const double dx = 0.005, h = 1.3 * dx;
  const TypeParam kernel(h);
  // f = a + b.x with b.x ~ 0.1 a to 0.15 a over the evaluation points (x ~ 0.05).
  const double a = 1.0;
  const Vec<Dim> b = linearSlope<Dim>();
  for (const auto& x : evaluationPoints<Dim>(dx)) {
    const auto s = latticeSums(kernel, dx, x, a, b);
    const double fx = a + b.dot(x);
    EXPECT_NEAR(s.shepard, 1.0, RawTolerance<TypeParam>::value) << "x = " << x.transpose();
    EXPECT_NEAR(s.interpolant, fx, RawTolerance<TypeParam>::value * std::abs(fx))
        << "x = " << x.transpose();
    // Normalised by the Shepard sum, only the first moment sum V (x_j - x) W remains, which is
    // zero by symmetry at nodes and cell centres and small elsewhere (measured <= 7.4e-5 relative).
    EXPECT_NEAR(s.interpolant / s.shepard, fx, 1e-3 * std::abs(fx)) << "x = " << x.transpose();
    EXPECT_NEAR((s.gradient - b).norm(), 0.0, RawTolerance<TypeParam>::gradient * b.norm())
        << "x = " << x.transpose() << ", gradient = " << s.gradient.transpose();
  }
  // At a lattice node and at a cell centre the lattice is symmetric under x -> 2x_i - x, so the
  // Shepard-normalised interpolant is exact up to round-off.
  for (const auto& o : {0.0, 0.5}) {
    Vec<Dim> x = Vec<Dim>::Constant((10.0 + o) * dx);
    const auto s = latticeSums(kernel, dx, x, a, b);
    const double fx = a + b.dot(x);
    EXPECT_NEAR(s.interpolant / s.shepard, fx, 1e-12 * std::abs(fx)) << "offset " << o;
  }
}

// With a wider kernel the raw sums converge towards the continuum identities: at h = 2 dx all
// four kernels interpolate to 1.3e-3 and differentiate to 2.2e-3 (measured 1.21e-3, 2.13e-3).
TYPED_TEST(KernelTest, LatticeInterpolationImprovesWithWiderKernel) {
  constexpr int Dim = DimOf<TypeParam>::value;
  const double dx = 0.005, h = 2.0 * dx;
  const TypeParam kernel(h);
  const double a = 1.0;
  const Vec<Dim> b = linearSlope<Dim>();
  for (const auto& x : evaluationPoints<Dim>(dx)) {
    const auto s = latticeSums(kernel, dx, x, a, b);
    const double fx = a + b.dot(x);
    EXPECT_NEAR(s.interpolant, fx, 1.5e-3 * std::abs(fx)) << "x = " << x.transpose();
    EXPECT_NEAR((s.gradient - b).norm(), 0.0, 2.5e-3 * b.norm()) << "x = " << x.transpose();
  }
}

// The one dispatch from a KernelType to a kernel class (kernels/withKernel.h): every type and
// dimension gives its own class, and withKernel's object has the smoothing length asked for.
TEST(WithKernel, EveryTypeAndDimensionGivesItsKernel) {
  for (const sph::KernelType type : {sph::KernelType::cubicSpline, sph::KernelType::wendlandC2}) {
    const std::string name = sph::kernelNames()[static_cast<int>(type)];
    EXPECT_EQ(sph::withKernelType<2>(type, []<class K>() { return std::string(K::name); }), name);
    EXPECT_EQ(sph::withKernelType<3>(type, []<class K>() { return K::dimension; }), 3);
    for (const int dimension : {2, 3}) {
      const auto [kernelName, kernelDimension, h] =
          sph::withKernel(type, dimension, 0.013, [](const auto& kernel) {
            return std::tuple{std::string(kernel.name), kernel.dimension, kernel.h};
          });
      EXPECT_EQ(kernelName, name);
      EXPECT_EQ(kernelDimension, dimension);
      EXPECT_EQ(h, 0.013);
    }
  }
  // The values are the kernel's own: the same W as the class made directly.
  EXPECT_EQ(sph::withKernel(sph::KernelType::wendlandC2, 3, 0.02,
                            [](const auto& kernel) { return kernel.W(0.017); }),
            WendlandC2<3>(0.02).W(0.017));
}

}  // namespace
