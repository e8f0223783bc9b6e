// Unit tests of the mass and energy bookkeeping: the exact sums (src/core/exactSum.h), the
// fluid's mass and energies (src/models/energy.h) by hand and for any thread count and memory
// order, the Tait internal energy against quadrature, the power of moving boundaries
// (src/models/boundaryPower.h) against the momentum equation, and energy.dat's restart rule
// (src/solver/energyFile.h).
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "core/exactSum.h"
#include "kernels/kernels.h"
#include "models/boundaryPower.h"
#include "models/energy.h"
#include "models/interaction.h"
#include "neighbours/neighbourList.h"
#include "postProcess/functionObject.h"
#include "solver/energyFile.h"
#include "solver/energyGrowth.h"

namespace {

using namespace sph;
namespace fs = std::filesystem;

Tait water() {
  return Tait(1000.0, 7.0, 15.7697);
}  // B/rho0 = 35.52620544142857 J/kg

double exactSum(const std::vector<double>& values) {
  ExactSum s;
  for (double v : values) s.add(v);
  return s.value();
}

TEST(ExactSum, SumsExactlyWhatPlainAdditionRounds) {
  EXPECT_EQ(exactSum({1e100, 1.0, -1e100}), 1.0);                // plain addition: 0
  EXPECT_EQ(exactSum(std::vector<double>(10, 0.1)), 1.0);        // plain: 0.9999999999999999
  EXPECT_EQ(exactSum({1.0, 1e-16, 1e-16}), 1.0000000000000002);  // plain: 1 (each 1e-16 lost)
  // Ties: 1 + 2^-53 is half way between 1 and its successor; a further 2^-106 breaks the tie up.
  EXPECT_EQ(exactSum({1.0, std::ldexp(1.0, -53)}), 1.0);
  EXPECT_EQ(exactSum({1.0, std::ldexp(1.0, -53), std::ldexp(1.0, -106)}),
            1.0 + std::ldexp(1.0, -52));
  EXPECT_EQ(exactSum({}), 0.0);
  EXPECT_TRUE(std::isnan(exactSum({1.0, INFINITY, -INFINITY})));
  EXPECT_EQ(exactSum({1.0, INFINITY}), INFINITY);
}

// Multiples of 2^-30 of mixed sign and size: the exact sum is an integer sum, known exactly.
TEST(ExactSum, OrderAndSplitDoNotMatter) {
  std::mt19937_64 random(7);
  std::uniform_int_distribution<long long> units(-(1LL << 40), 1LL << 40);
  std::vector<double> values;
  long long total = 0;
  for (int k = 0; k < 20000; ++k) {
    const long long u = units(random) >> (k % 37);
    total += u;
    values.push_back(std::ldexp(static_cast<double>(u), -30));
  }
  const double expected = std::ldexp(static_cast<double>(total), -30);
  EXPECT_EQ(exactSum(values), expected);
  std::shuffle(values.begin(), values.end(), random);
  EXPECT_EQ(exactSum(values), expected);
  ExactSum a, b;
  for (std::size_t k = 0; k < values.size(); ++k) (k % 3 ? a : b).add(values[k]);
  b.merge(a);
  EXPECT_EQ(b.value(), expected);
}

// Three fluid particles and a boundary particle (left out), m = 0.5 kg/m, g = (0, -9.81):
//   kinetic   1/2 0.5 (1 + 4 + 25)                  = 7.5 J/m
//   potential 0.5 9.81 (0.2 - 0.1 + 1.0)            = 5.3955 J/m
//   internal  0.5 e(1010 kg/m^3) = 0.5 x 0.01251830984214927841 (modelsTest: by hand)
TEST(FluidEnergy, ByHand) {
  ParticleSet<2> p;
  p.resize(4);
  p.position = {Vec<2>(0.0, 0.2), Vec<2>(1.0, -0.1), Vec<2>(0.5, 1.0), Vec<2>(0.3, 0.3)};
  p.velocity = {Vec<2>(1.0, 0.0), Vec<2>(0.0, -2.0), Vec<2>(3.0, 4.0), Vec<2>(5.0, 5.0)};
  p.density = {1000.0, 1000.0, 1010.0, 1100.0};
  p.mass = {0.5, 0.5, 0.5, 7.0};
  p.kind = {Kind::fluid, Kind::fluid, Kind::fluid, Kind::movingBoundary};
  p.id = {0, 1, 2, 3};
  const FluidEnergy e = fluidEnergy(p, water(), Vec<2>(0.0, -9.81));
  EXPECT_EQ(e.particles, 3);
  EXPECT_EQ(e.mass, 1.5);
  EXPECT_EQ(e.kinetic, 7.5);
  EXPECT_NEAR(e.potential, 5.3955, 1e-15 * 5.3955);
  EXPECT_NEAR(e.internal, 0.5 * 0.01251830984214927841, 1e-14 * e.internal);
  EXPECT_DOUBLE_EQ(e.mechanical(), e.kinetic + e.potential + e.internal);
}

// 100k particles in random memory order (a quarter of them boundary particles): the same bits
// for 1 and 2 threads and after shuffling memory, and the mass is n m rounded once.
TEST(FluidEnergy, SameBitsForAnyThreadCountAndMemoryOrder) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  ParticleSet<3> p;
  const std::size_t n = 100000;
  p.resize(n);
  long fluid = 0;
  for (std::size_t i = 0; i < n; ++i) {
    p.position[i] = Vec<3>(unit(random), unit(random), 0.5 + unit(random));
    p.velocity[i] = Vec<3>(unit(random), unit(random), unit(random));
    p.density[i] = 1000.0 + 20.0 * unit(random);
    p.mass[i] = 1000.0 * 0.005 * 0.005 * 0.005;
    p.kind[i] = i % 4 == 3 ? Kind::fixedBoundary : Kind::fluid;
    fluid += p.kind[i] == Kind::fluid;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  const Vec<3> g(0.0, 0.0, -9.81);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const FluidEnergy one = fluidEnergy(p, water(), g);
  omp_set_num_threads(2);
  const FluidEnergy two = fluidEnergy(p, water(), g);
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), random);
  p.reorder(order);
  const FluidEnergy shuffled = fluidEnergy(p, water(), g);
  omp_set_num_threads(threads);
  for (const FluidEnergy* e : {&two, &shuffled}) {
    EXPECT_EQ(e->particles, one.particles);
    EXPECT_EQ(e->mass, one.mass);
    EXPECT_EQ(e->kinetic, one.kinetic);
    EXPECT_EQ(e->potential, one.potential);
    EXPECT_EQ(e->internal, one.internal);
  }
  EXPECT_EQ(one.particles, fluid);
  EXPECT_EQ(one.mass, static_cast<double>(fluid) * p.mass[0]);  // one rounding, as n m has
  EXPECT_GT(one.kinetic, 0.0);
  EXPECT_GT(one.internal, 0.0);
}

// Gauss-Legendre quadrature (10 points on each of 64 panels) of P/rho^2 from rho0, with
// P = B expm1(gamma log1p(s)) at rho = rho0 (1 + s): an integrand without cancellation, so the
// quadrature is good to ~1e-15 relative at any density.
double internalEnergyByQuadrature(const Tait& eos, double rho) {
  static const std::array<double, 5> node = {0.1488743389816312, 0.4333953941292472,
                                             0.6794095682990244, 0.8650633666889845,
                                             0.9739065285171717};
  static const std::array<double, 5> weight = {0.2955242247147529, 0.2692667193099963,
                                               0.2190863625159820, 0.1494513491505806,
                                               0.0666713443086881};
  const auto integrand = [&](double s) {  // d rho = rho0 ds
    const double r = eos.rho0 * (1.0 + s);
    return eos.B * std::expm1(eos.gamma * std::log1p(s)) / (r * r) * eos.rho0;
  };
  const double end = (rho - eos.rho0) / eos.rho0;
  const int panels = 64;
  const double width = end / panels;
  double sum = 0.0;
  for (int k = 0; k < panels; ++k) {
    const double mid = (k + 0.5) * width;
    for (std::size_t q = 0; q < node.size(); ++q) {
      sum += weight[q] *
             (integrand(mid + 0.5 * width * node[q]) + integrand(mid - 0.5 * width * node[q]));
    }
  }
  return 0.5 * width * sum;
}

// Within 1e-12 relative everywhere, close to rho0 included (a water surface at rest has
// |rho/rho0 - 1| down to 1e-6): the plain closed form, whose terms cancel there, lost about
// 1e-16/(x-1)^2 of its value (4e-5 relative at x = 1.000001, 3e-11 at 1.001).
TEST(TaitInternalEnergy, ClosedFormMatchesQuadratureToFullPrecision) {
  for (const Tait& eos : {water(), Tait(1000.0, 3.5, 30.0), Tait(1.2, 1.4, 340.0)}) {
    for (const double x : {0.7, 0.9, 0.99, 0.999999, 1.000001, 1.00001, 1.001, 1.01, 1.1, 1.3}) {
      const double rho = x * eos.rho0;
      const double quadrature = internalEnergyByQuadrature(eos, rho);
      EXPECT_NEAR(eos.internalEnergy(rho), quadrature, 1e-12 * quadrature)
          << "gamma " << eos.gamma << ", rho/rho0 = " << x;
    }
  }
  EXPECT_EQ(water().internalEnergy(1000.0), 0.0);
}

// A block of still, slightly compressed water (rho = 1002, P = 500 Pa), 0.12 m deep, beside a
// plate of two staggered layers of moving boundary particles (of the same density).
struct PlateAndWater {
  static constexpr double dx = 0.01, h = 1.3 * dx, rho = 1002.0, mass = 1000.0 * dx * dx;
  ParticleSet<2> p;
  std::size_t fluid = 0;

  static Domain<2> domain() {
    Domain<2> d;
    d.min = Vec<2>(-0.2, -0.2);
    d.max = Vec<2>(0.4, 0.4);
    return d;
  }

  PlateAndWater(const Vec<2>& plateVelocity, bool withPlate) {
    for (int i = 0; i < 12; ++i)
      for (int k = 0; k < 12; ++k) add(Vec<2>((i + 1) * dx, k * dx), Vec<2>::Zero(), Kind::fluid);
    fluid = p.size();
    if (!withPlate) return;
    for (int k = -3; k < 15; ++k) {
      add(Vec<2>(0.0, k * dx), plateVelocity, Kind::movingBoundary);
      add(Vec<2>(-0.5 * dx, (k + 0.5) * dx), plateVelocity, Kind::movingBoundary);
    }
  }

  void add(const Vec<2>& x, const Vec<2>& v, Kind kind) {
    p.position.push_back(x);
    p.velocity.push_back(v);
    p.density.push_back(rho);
    p.mass.push_back(mass);
    p.kind.push_back(kind);
    p.body.push_back(kind == Kind::fluid ? 0 : 1);
    p.id.push_back(static_cast<std::int64_t>(p.id.size()));
  }

  struct Evaluation {
    std::vector<PairState<2>> state;
    NeighbourList<2> list{domain(), 2.0 * h, 0.4 * h};
    Rates<2> rates;
  };

  Evaluation evaluate(const ModelSettings& models, const InteractionCoefficients& coeff) const {
    Evaluation e;
    e.list.build(p.position, p.id, p.kind);
    packState(p.position, p.velocity, p.density, p, water(), e.state);
    selectRates<2>(models)(e.state, e.list, coeff, Vec<2>(0.0, -9.81), e.rates);
    return e;
  }
};

// The power of the plate is the work rate of the forces the momentum equation lets the plate
// exert on the water: sum_i m_i (a_i - a_i without the plate) . v_plate.
double powerFromMomentumEquation(const Vec<2>& v, const ModelSettings& models,
                                 const InteractionCoefficients& coeff) {
  const PlateAndWater with(v, true), without(v, false);
  const auto a = with.evaluate(models, coeff), b = without.evaluate(models, coeff);
  double power = 0.0;
  for (std::size_t i = 0; i < with.fluid; ++i) {
    power += with.p.mass[i] * (a.rates.acceleration[i] - b.rates.acceleration[i]).dot(v);
  }
  return power;
}

double plateMovingPower(const Vec<2>& v, const ModelSettings& models,
                        const InteractionCoefficients& coeff) {
  const PlateAndWater c(v, true);
  const auto e = c.evaluate(models, coeff);
  return BoundaryPower<2>(models, c.p.kind).sum(e.state, c.p.kind, e.list, coeff, nullptr).value();
}

TEST(BoundaryPower, PlatePushingIntoStillWaterDoesPositiveWork) {
  ModelSettings models;  // artificial viscosity, cubic spline
  const InteractionCoefficients coeff{PlateAndWater::h, 0.08, 0.0, 0.5};
  const Vec<2> into(0.5, 0.0), away(-0.5, 0.0), along(0.0, 0.5);
  const double pushing = plateMovingPower(into, models, coeff);
  const double retreating = plateMovingPower(away, models, coeff);
  std::cout << "plate at 0.5 m/s: into the water " << pushing << " W/m, away " << retreating
            << " W/m, along it " << plateMovingPower(along, models, coeff) << " W/m\n";
  // The water's pressure pushes the plate back with F ~ P x depth = 500 Pa x 0.12 m = 60 N/m
  // (a wall of fluid particles would push exactly so; two staggered layers of boundary
  // particles push somewhat harder), a power of ~30 W/m at 0.5 m/s: positive work pushing in,
  // negative retreating (the water does work on the plate), and the approach adds viscous
  // resistance pushing in (Monaghan's term acts on approaching pairs only).
  EXPECT_GT(pushing, 10.0);
  EXPECT_LT(pushing, 90.0);
  EXPECT_LT(retreating, -10.0);
  EXPECT_GT(retreating, -90.0);
  EXPECT_GT(pushing, -retreating) << "viscosity resists the plate pushing in";
  for (const Vec<2>& v : {into, away, along}) {
    const double expected = powerFromMomentumEquation(v, models, coeff);
    EXPECT_NEAR(plateMovingPower(v, models, coeff), expected, 1e-10 * std::abs(expected) + 1e-12)
        << "v = (" << v.x() << ", " << v.y() << ")";
  }
}

TEST(BoundaryPower, MatchesTheMomentumEquationForEveryViscosityAndKernel) {
  for (const ViscosityModel viscosity :
       {ViscosityModel::none, ViscosityModel::artificial, ViscosityModel::laminar,
        ViscosityModel::riemann}) {
    for (const KernelType kernel : {KernelType::cubicSpline, KernelType::wendlandC2}) {
      ModelSettings models;
      models.viscosity = viscosity;
      models.kernel = kernel;
      InteractionCoefficients coeff{PlateAndWater::h, 0.08, 0.0, 0.5};
      coeff.nu = 1e-3;  // a thousand times water: the laminar term matters
      // The plate's pairs are all fluid-boundary: boundary.penetrationBeta's term is in both
      // (with it the interaction runs its generic loop).
      models.penetrationBeta = coeff.penetrationBeta = 2.0;
      for (const Vec<2>& v : {Vec<2>(0.5, 0.0), Vec<2>(0.3, 1.2)}) {
        const double expected = powerFromMomentumEquation(v, models, coeff);
        EXPECT_NEAR(plateMovingPower(v, models, coeff), expected,
                    1e-10 * std::abs(expected) + 1e-12)
            << "viscosity " << static_cast<int>(viscosity) << ", kernel "
            << static_cast<int>(kernel);
      }
    }
  }
}

// A wavemaker-sized moving boundary (2400 particles: the pass runs in parallel) under a block of
// water, moving diagonally: the same bits for 1 and 2 threads and in another memory order.
TEST(BoundaryPower, SameBitsForAnyThreadCountAndMemoryOrder) {
  const double dx = 0.01, h = 1.3 * dx;
  ParticleSet<2> p;
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> jitter(-0.1 * dx, 0.1 * dx);
  for (int i = 0; i < 60; ++i) {
    for (int k = -40; k < 30; ++k) {
      const bool moving = k < 0;
      p.position.push_back(Vec<2>(i * dx + jitter(random), k * dx + jitter(random)));
      p.velocity.push_back(moving ? Vec<2>(0.3, 0.2)
                                  : Vec<2>(jitter(random), jitter(random)) * 100);
      p.density.push_back(1000.0 + 1e4 * jitter(random));
      p.mass.push_back(0.1);
      p.kind.push_back(moving ? Kind::movingBoundary : Kind::fluid);
      p.body.push_back(moving ? 1 : 0);
      p.id.push_back(static_cast<std::int64_t>(p.id.size()));
    }
  }
  Domain<2> domain;
  domain.min = Vec<2>(-0.1, -0.5);
  domain.max = Vec<2>(0.7, 0.4);
  const ModelSettings models;
  const InteractionCoefficients coeff{h, 0.08, 0.0, 0.5};
  const auto power = [&](const ParticleSet<2>& q) {
    NeighbourList<2> list(domain, 2.0 * h, 0.4 * h);
    list.build(q.position, q.id, q.kind);
    std::vector<PairState<2>> state;
    packState(q.position, q.velocity, q.density, q, water(), state);
    return BoundaryPower<2>(models, q.kind).sum(state, q.kind, list, coeff, nullptr).value();
  };
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const double one = power(p);
  omp_set_num_threads(2);
  const double two = power(p);
  std::vector<std::uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), random);
  p.reorder(order);
  const double shuffled = power(p);
  omp_set_num_threads(threads);
  EXPECT_NE(one, 0.0);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, shuffled);
}

TEST(BoundaryPower, InactiveWithoutMovingBoundaries) {
  const PlateAndWater c(Vec<2>::Zero(), false);
  EXPECT_FALSE(BoundaryPower<2>(ModelSettings{}, c.p.kind).active());
  const PlateAndWater d(Vec<2>::Zero(), true);
  EXPECT_TRUE(BoundaryPower<2>(ModelSettings{}, d.p.kind).active());
}

// energy.dat: rows appended; a run starting at T keeps the rows up to T's and drops later ones.
class EnergyFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory per test, so that ctest -j runs them side by side.
    dir_ = fs::path(SPH_BINARY_DIR) / "testRuns" /
           (std::string("energyFileTest_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  fs::path file() const { return dir_ / "postProcessing" / "energy" / "0" / "energy.dat"; }
  static std::string read(const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static EnergyRecord record(double t) {
    EnergyRecord r;
    r.time = t;
    r.fluid = {100, 2.5, 1.0, 9.0, 0.5};
    r.boundaryWork = t;
    r.initialEnergy = 10.5;
    return r;
  }
  fs::path dir_;
};

TEST_F(EnergyFileTest, HeaderAndRowsWithTheirColumns) {
  {
    EnergyFile f(file(), 2, 0.0);
    EXPECT_FALSE(f.hasStartRow());
    f.append(record(0.0));
    f.append(record(0.1));
  }
  const std::string text = read(file());
  ASSERT_TRUE(text.starts_with(energyHeader(2)));
  EXPECT_NE(energyHeader(2).find("per metre of width"), std::string::npos);
  EXPECT_EQ(energyHeader(3).find("per metre"), std::string::npos);
  EXPECT_NE(energyHeader(2).find("# Time mass outflowMass kinetic potential internal mechanical "
                                 "boundaryWork outflowEnergy dissipated\n"),
            std::string::npos);
  // dissipated = 10.5 + boundaryWork - 0 - (1 + 9 + 0.5)
  EXPECT_EQ(text.substr(energyHeader(2).size()),
            "0 2.5 0 1 9 0.5 10.5 0 0 0\n"
            "0.1 2.5 0 1 9 0.5 10.5 0.1 0 0.1\n");
}

TEST_F(EnergyFileTest, RestartKeepsRowsUpToTheStartTimeAndDropsLaterOnes) {
  std::string uninterrupted;
  {
    EnergyFile f(file(), 2, 0.0);
    for (double t : {0.0, 0.1, 0.2, 0.30000000000000004, 0.4}) f.append(record(t));
  }
  uninterrupted = read(file());
  // A run to 0.4 that is restarted from 0.2: the rows after 0.2 go, 0.2's stays.
  {
    EnergyFile f(file(), 2, 0.2);
    EXPECT_TRUE(f.hasStartRow());
    EXPECT_EQ(read(file()), uninterrupted.substr(0, uninterrupted.find("0.3 ")));
    for (double t : {0.30000000000000004, 0.4}) f.append(record(t));
  }
  EXPECT_EQ(read(file()), uninterrupted);
  // From 0.3 (the time 3 x 0.1 that prints as 0.3); and a row cut short by a crash is dropped.
  {
    std::ofstream(file(), std::ios::app) << "0.5 2.5 0";
    EnergyFile f(file(), 2, 0.30000000000000004);
    EXPECT_TRUE(f.hasStartRow());
    f.append(record(0.4));
  }
  EXPECT_EQ(read(file()), uninterrupted);
  // A start time the file has no row for (its time directory written by something else).
  {
    EnergyFile f(file(), 2, 0.25);
    EXPECT_FALSE(f.hasStartRow());
  }
  EXPECT_EQ(read(file()), uninterrupted.substr(0, uninterrupted.find("0.3 ")));
  // Another header (here: a 3D case) starts the file anew.
  {
    EnergyFile f(file(), 3, 0.0);
    EXPECT_FALSE(f.hasStartRow());
  }
  EXPECT_EQ(read(file()), energyHeader(3));
}


// Energy growth: measured against what the flow can release from the tank's floor (whatever the
// origin), plus the boundaries' work; off where gravity lies along a periodic axis.
TEST(EnergyGrowthCheck, MeasuresGrowthAgainstTheReleasableEnergy) {
  Domain<2> domain;
  domain.min = Vec<2>(-1.0, -1.0);
  domain.max = Vec<2>(2.0, 3.0);
  const Vec<2> g(0.0, -10.0);
  // 2 kg whose mechanical energy is 30 J counted from z = 0; the floor at z = -0.5: 40 J.
  const EnergyGrowthCheck check(2.0, 30.0, Vec<2>(0.0, -0.5), domain, g);
  ASSERT_TRUE(check.active());
  EXPECT_DOUBLE_EQ(check.releasable(), 40.0);

  EnergyRecord r;
  r.initialEnergy = 30.0;
  r.fluid.kinetic = 30.3;  // 0.3 J gained: 0.75% of 40 J
  EXPECT_EQ(check.check(r, 0.01, 2), "");
  r.fluid.kinetic = 30.5;  // 0.5 J: 1.25%
  const std::string grew = check.check(r, 0.01, 2);
  EXPECT_NE(grew.find("grew by 0.5 J/m"), std::string::npos) << grew;
  EXPECT_NE(grew.find("1.25% of the 40 J/m"), std::string::npos) << grew;
  EXPECT_NE(grew.find("maxEnergyGrowth 0.01"), std::string::npos) << grew;
  // Work done by a gate is not growth, and adds to what can be released: 0.5 J of 50 J.
  r.boundaryWork = 10.0;
  r.fluid.kinetic = 40.5;
  EXPECT_EQ(check.check(r, 0.02, 2), "");
  EXPECT_NE(check.check(r, 0.005, 2), "");
  // Lost energy is never a breakdown; a non-finite energy always is.
  r.fluid.kinetic = 1.0;
  EXPECT_EQ(check.check(r, 0.01, 2), "");
  r.fluid.kinetic = std::nan("");
  EXPECT_NE(check.check(r, 0.01, 2), "");

  domain.periodic[1] = true;
  const EnergyGrowthCheck periodic(2.0, 30.0, Vec<2>(0.0, -0.5), domain, g);
  EXPECT_FALSE(periodic.active());
  EXPECT_NE(periodic.reason().find("periodic"), std::string::npos);
  EXPECT_EQ(periodic.check(r, 0.01, 2), "");
}

}  // namespace
