// Prescribed motions of constant/motionProperties: tables of displacements (exact at the table's
// times, linear in between, clamped outside, velocity the slope), rotations about an axis (on the
// circle, velocity omega x r, a full turn back to the start, stopped by endTime or endAngle), the
// solver placing moving bodies without drift however many steps it takes, and the one-line
// errors of bad input.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <omp.h>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "core/dictionary.h"
#include "io/particleConversion.h"
#include "motion/readMotions.h"
#include "solver/simulation.h"
#include "testSupport.h"

namespace sph {
namespace {

namespace fs = std::filesystem;
using test::errorOf;

constexpr double pi = std::numbers::pi;

// The motions of bodies {"wall", "paddle", "flap"} (the last two moving) read from text as if
// it were <dir>/constant/motionProperties.
template <int Dim>
BodyMotions<Dim> motionsOf(const std::string& text,
                           const fs::path& dir = fs::temp_directory_path()) {
  const Dictionary dict = Dictionary::parse(text, (dir / "constant" / "motionProperties").string());
  return readMotions<Dim>(dict, {"wall", "paddle", "flap"}, {false, true, true});
}

template <int Dim>
const TableMotion<Dim>& tableOf(const BodyMotions<Dim>& motions, std::size_t body) {
  return std::get<TableMotion<Dim>>(*motions.at(body));
}
template <int Dim>
const RotationMotion<Dim>& rotationOf(const BodyMotions<Dim>& motions, std::size_t body) {
  return std::get<RotationMotion<Dim>>(*motions.at(body));
}

const std::string paddleTable =
    "paddle:\n"
    "  type: table\n"
    "  positions: [[0.1, 0, 0, 0], [0.3, 0.02, 0, -0.01], [0.4, 0.05, 0, -0.01], "
    "[0.6, 0.01, 0, 0]]\n";

// --- table -------------------------------------------------------------------------------------

TEST(TableMotion, ExactAtTableTimesLinearInBetweenClampedOutside) {
  const auto motions = motionsOf<2>(paddleTable);
  ASSERT_FALSE(motions[0].has_value());
  ASSERT_FALSE(motions[2].has_value());
  const TableMotion<2>& table = tableOf(motions, 1);
  const std::vector<double> t = {0.1, 0.3, 0.4, 0.6};
  const std::vector<Vec<2>> d = {Vec<2>(0, 0), Vec<2>(0.02, -0.01), Vec<2>(0.05, -0.01),
                                 Vec<2>(0.01, 0)};
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(table.displacement(t[k]), d[k]) << "row " << k;  // exactly, not to round-off
  }
  // In between: on the straight line (a quarter and a half of the second interval).
  const Vec<2> quarter = table.displacement(0.325), mid = table.displacement(0.35);
  EXPECT_NEAR(quarter[0], 0.0275, 1e-15);
  EXPECT_NEAR(quarter[1], -0.01, 1e-15);
  EXPECT_NEAR(mid[0], 0.035, 1e-15);
  // Outside: the first row before, the last row after.
  EXPECT_EQ(table.displacement(0.0), d.front());
  EXPECT_EQ(table.displacement(-1.0), d.front());
  EXPECT_EQ(table.displacement(0.61), d.back());
  EXPECT_EQ(table.displacement(100.0), d.back());
}

TEST(TableMotion, VelocityIsTheSlopeOfTheIntervalStartingAtATableTime) {
  const auto motions = motionsOf<2>(paddleTable);
  const TableMotion<2>& table = tableOf(motions, 1);
  const Vec<2> first(0.1, -0.05), second(0.3, 0.0), third(-0.2, 0.05);  // m/s
  const auto expectNear = [](const Vec<2>& a, const Vec<2>& b, const std::string& what,
                             double tolerance = 1e-14) {
    EXPECT_NEAR((a - b).norm(), 0.0, tolerance) << what << ": " << a.transpose();
  };
  expectNear(table.velocityAt(0.1), first, "at the first time");
  expectNear(table.velocityAt(0.2), first, "inside the first interval");
  expectNear(table.velocityAt(0.3), second, "at the second time: the interval after it");
  expectNear(table.velocityAt(0.4), third, "at the third time");
  expectNear(table.velocityAt(0.59999), third, "just before the last time");
  EXPECT_EQ(table.velocityAt(0.6), Vec<2>::Zero()) << "at the last time it has stopped";
  EXPECT_EQ(table.velocityAt(0.05), Vec<2>::Zero()) << "before the first time it rests";
  EXPECT_EQ(table.velocityAt(1.0), Vec<2>::Zero());
  // The velocity is the derivative of the position (central difference inside an interval; its
  // round-off is about 1e-17 m / 1e-6 s).
  const double t = 0.47, e = 1e-6;
  expectNear((table.displacement(t + e) - table.displacement(t - e)) / (2 * e), third,
             "finite difference", 1e-9);
}

TEST(TableMotion, ReadsAFileOfRowsWithComments) {
  const fs::path dir = fs::path(SPH_BINARY_DIR) / "testRuns" / "motionTest" / "file";
  fs::create_directories(dir / "constant");
  std::ofstream(dir / "constant" / "paddle.dat") << "# t dx dy dz\n"
                                                    "0   0     0  0\n"
                                                    "\n"
                                                    "0.5 0.1   0  0.02   # out\n"
                                                    "1.0 +0.0  0  -1e-2\n";
  const auto motions = motionsOf<3>("paddle: {type: table, file: paddle.dat}\n", dir);
  const TableMotion<3>& table = tableOf(motions, 1);
  ASSERT_EQ(table.times(), (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(table.displacements()[1], Vec<3>(0.1, 0.0, 0.02));
  EXPECT_EQ(table.displacements()[2], Vec<3>(0.0, 0.0, -0.01));
  EXPECT_EQ(table.displacement(0.5), Vec<3>(0.1, 0.0, 0.02));
}

// --- rotation ----------------------------------------------------------------------------------

const std::string flapRotation =
    "flap:\n"
    "  type: rotation\n"
    "  centre: [0.5, 0, 0.1]\n"
    "  axis: [0, 2, 0]\n"  // any length
    "  angularVelocity: 2.0\n"
    "  startTime: 0.1\n"
    "  endTime: 0.6\n";

TEST(RotationMotion, PositionsOnTheCircleVelocityOmegaCrossR) {
  const auto motions = motionsOf<2>(flapRotation);
  const RotationMotion<2>& flap = rotationOf(motions, 2);
  const Vec<2> c(0.5, 0.1), x0(0.5, 0.3);  // the tip of a vertical flap, 0.2 m above the hinge
  for (const double t : {0.1, 0.2, 0.35, 0.5999}) {
    const RigidPose<2> pose = flap.pose(t);
    const Vec<2> x = pose.position(x0), r = x - c;
    const double angle = 2.0 * (t - 0.1);
    EXPECT_NEAR(r.norm(), 0.2, 1e-15) << "t = " << t;
    // Right-handed about +y: the top of the flap (+z) turns towards +x.
    EXPECT_NEAR(r[0], 0.2 * std::sin(angle), 1e-15) << "t = " << t;
    EXPECT_NEAR(r[1], 0.2 * std::cos(angle), 1e-15) << "t = " << t;
    // omega x r with omega = (0, 2, 0) and r = (rx, 0, rz): 2 (rz, 0, -rx).
    const Vec<2> v = pose.velocity(x), expected = 2.0 * Vec<2>(r[1], -r[0]);
    EXPECT_NEAR((v - expected).norm(), 0.0, 1e-15) << "t = " << t;
    const double e = 1e-6;
    const Vec<2> fd = (flap.pose(t + e).position(x0) - flap.pose(t - e).position(x0)) / (2 * e);
    if (t > 0.1) {
      EXPECT_NEAR((fd - v).norm(), 0.0, 1e-8) << "finite difference at t = " << t;
    }
  }
  // At rest before startTime; at and after endTime it stays at the end angle (1 rad).
  EXPECT_EQ(flap.pose(0.05).position(x0), x0);
  EXPECT_EQ(flap.pose(0.05).velocity(x0), Vec<2>::Zero());
  const Vec<2> atEnd = flap.pose(0.6).position(x0);
  EXPECT_NEAR((atEnd - c - 0.2 * Vec<2>(std::sin(1.0), std::cos(1.0))).norm(), 0.0, 1e-15);
  EXPECT_EQ(flap.pose(0.6).velocity(atEnd), Vec<2>::Zero());
  EXPECT_EQ(flap.pose(5.0).position(x0), atEnd);
}

TEST(RotationMotion, AxisAlongMinusYTurnsTheOtherWay) {
  std::string text = flapRotation;
  text.replace(text.find("[0, 2, 0]"), 9, "[0, -1, 0]");
  const auto minusMotions = motionsOf<2>(text), plusMotions = motionsOf<2>(flapRotation);
  const RotationMotion<2>& minus = rotationOf(minusMotions, 2);
  const RotationMotion<2>& plus = rotationOf(plusMotions, 2);
  const Vec<2> c(0.5, 0.1), x0(0.5, 0.3);
  const Vec<2> a = minus.pose(0.3).position(x0) - c, b = plus.pose(0.3).position(x0) - c;
  EXPECT_NEAR(a[0], -b[0], 1e-15);
  EXPECT_NEAR(a[1], b[1], 1e-15);
}

TEST(RotationMotion, EndAngleStopsItAndAFullTurnReturnsToTheStart) {
  const auto motions = motionsOf<2>(
      "flap: {type: rotation, centre: [0.5, 0, 0.1], axis: [0, 1, 0], angularVelocity: -3,"
      " endAngle: 6.283185307179586}\n");
  const RotationMotion<2>& flap = rotationOf(motions, 2);
  EXPECT_NEAR(flap.endTime, 2.0 * pi / 3.0, 1e-15);
  EXPECT_EQ(flap.angle(10.0), -2.0 * pi) << "the end angle exactly, with the sign of omega";
  const std::vector<Vec<2>> start = {Vec<2>(0.5, 0.3), Vec<2>(0.9, 0.1), Vec<2>(-0.2, -0.4)};
  for (const Vec<2>& x0 : start) {
    const Vec<2> x = flap.pose(3.0).position(x0);
    EXPECT_LT((x - x0).norm(), 1e-14) << "a full turn returns to the start: " << x.transpose();
    const Vec<2> half = flap.pose(pi / 3.0).position(x0);
    EXPECT_NEAR((half - Vec<2>(0.5, 0.1) + (x0 - Vec<2>(0.5, 0.1))).norm(), 0.0, 1e-15)
        << "half a turn: opposite the centre";
  }
  EXPECT_EQ(flap.pose(3.0).velocity(start[0]), Vec<2>::Zero());
}

TEST(RotationMotion, ThreeDimensionalAxisThroughAPoint) {
  const auto motions = motionsOf<3>(
      "flap: {type: rotation, centre: [1, 2, 3], axis: [1, 1, 1], angularVelocity: 0.7,"
      " endTime: 100}\n");
  const RotationMotion<3>& flap = rotationOf(motions, 2);
  const Vec<3> c(1, 2, 3), k = Vec<3>(1, 1, 1).normalized(), x0(1.5, 1.0, 3.2);
  const Vec<3> r0 = x0 - c;
  for (const double t : {0.0, 0.4, 1.7, 8.0}) {
    const RigidPose<3> pose = flap.pose(t);
    const Vec<3> x = pose.position(x0), r = x - c;
    EXPECT_NEAR(r.dot(k), r0.dot(k), 1e-14) << "stays in its plane across the axis";
    EXPECT_NEAR(r.norm(), r0.norm(), 1e-14) << "stays on its circle";
    // The angle turned about k: between the parts of r0 and r across the axis.
    const Vec<3> a = r0 - r0.dot(k) * k, b = r - r.dot(k) * k;
    const double angle = std::atan2(a.cross(b).dot(k), a.dot(b));
    EXPECT_NEAR(angle, std::remainder(0.7 * t, 2 * pi), 1e-13) << "t = " << t;
    EXPECT_NEAR((pose.velocity(x) - 0.7 * k.cross(r)).norm(), 0.0, 1e-14) << "t = " << t;
    EXPECT_NEAR((pose.rotation.transpose() * pose.rotation - Mat<3>::Identity()).norm(), 0.0,
                1e-15);
  }
}

// --- the solver: poses from the reference positions, whatever the steps ------------------------

// A paddle (table) and a flap (rotation through a full turn) of moving boundary particles, and a
// fixed wall, with no water: advanced in thousands of uneven steps that land on the table's times
// as the time loop lands on write times.
TEST(MovingBodies, SolverPlacesThemExactlyAfterManySteps) {
  io::ParticleFileData data;
  data.dimension = 2;
  data.dx = 0.01;
  data.domainMin = {-1, 0, -1};
  data.domainMax = {2, 0, 1};
  data.bodyNames = {"wall", "paddle", "flap"};
  for (int body = 0; body < 3; ++body)
    for (int k = 0; k < 6; ++k) {
      test::addParticle(data, {0.3 * body + 0.013 * k, 0.0, 0.1 + 0.017 * k}, {0, 0, 0}, 1000.0,
                        0.0, body == 0 ? 1 : 2);
      data.body.back() = body;
    }
  const Dictionary dict = Dictionary::parse(
      paddleTable +
          "flap: {type: rotation, centre: [0.61, 0, 0.12], axis: [0, 1, 0], "
          "angularVelocity: 20.943951023931955, endAngle: 6.283185307179586}\n",  // 2 pi / 0.3
      "constant/motionProperties");
  FluidProperties fluid;
  fluid.c0 = 20.0;
  // One thread: 18 particles do not pay for the threads' meeting at every loop (on a busy
  // machine two spinning threads wait on each other's core).
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  Simulation<2> sim(makeSimulationSetup<2>(data, ModelSettings{}, fluid, &dict),
                    io::toParticleSet<2>(data), 0.0, 0);
  std::map<std::int64_t, Vec<2>> start;
  for (std::size_t i = 0; i < data.size(); ++i) start[data.id[i]] = fromXyz<2>(data.position[i]);
  const TableMotion<2> table = tableOf(motionsOf<2>(paddleTable), 1);
  long steps = 0;
  for (const double target : {0.1, 0.3, 0.4, 0.6}) {
    const double dt = 1.0 / 7919.0;  // no table interval is a whole number of steps
    while (sim.time() < target) {
      sim.evaluate();
      const bool lands = sim.time() + dt >= target;
      sim.advance(lands ? target - sim.time() : dt,
                  lands ? std::optional<double>(target) : std::nullopt);
      ++steps;
    }
    ASSERT_EQ(sim.time(), target);
    const ParticleSet<2>& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec<2> x0 = start[p.id[i]];
      if (p.body[i] == 1) {
        EXPECT_EQ(p.position[i], Vec<2>(x0 + table.displacement(target)))
            << "paddle particle " << p.id[i] << " at the table time " << target << " after "
            << steps << " steps";
        EXPECT_EQ(p.velocity[i], table.velocityAt(target));
      } else if (p.body[i] == 0) {
        EXPECT_EQ(p.position[i], x0);
        EXPECT_EQ(p.velocity[i], Vec<2>::Zero());
      }
    }
  }
  EXPECT_GT(steps, 4000);
  // The flap made its full turn by t = 0.3 s and stopped: back at the start to round-off.
  const ParticleSet<2>& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] != 2) continue;
    EXPECT_LT((p.position[i] - start[p.id[i]]).norm(), 1e-14) << "flap particle " << p.id[i];
    EXPECT_EQ(p.velocity[i], Vec<2>::Zero());
  }
  omp_set_num_threads(threads);
}

// Water resting on a wall that slides along a periodic axis (as in Couette flow): the wall's
// particles re-enter at the seam, each where the motion puts it modulo the period, and keep
// carrying the water through the half steps as well (were they placed a period away at the half
// step, the water would fall through them); a restart from a state written half way (through the
// file record, as a time directory holds it) continues bitwise.
TEST(MovingBodies, WallSlidingAlongAPeriodicAxisCarriesTheWaterAndRestartsExactly) {
  io::ParticleFileData data;
  data.dimension = 2;
  data.dx = 0.01;
  data.domainMin = {0, 0, -0.1};
  data.domainMax = {0.2, 0, 0.2};
  data.periodic = {true, false, false};
  data.bodyNames = {"water", "wall"};
  for (int layer = 0; layer < 2; ++layer)
    for (int k = 0; k < 20; ++k) {
      test::addParticle(data, {0.01 * k + 0.005 * layer, 0.0, -0.005 * layer}, {0, 0, 0}, 1000.0,
                        0.0, 2);
      data.body.back() = 1;
    }
  for (int row = 1; row <= 5; ++row)
    for (int k = 0; k < 20; ++k)
      test::addParticle(data, {0.01 * k, 0.0, 0.01 * row}, {0, 0, 0}, 1000.0, 0.0, 0);
  const Dictionary dict = Dictionary::parse(
      "wall: {type: linear, velocity: [1, 0, 0], endTime: 1}\n", "constant/motionProperties");
  FluidProperties fluid;
  fluid.c0 = 10.0;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const double dt = 1e-4;
  const auto run = [&](Simulation<2>& sim, int steps) {
    for (int n = 0; n < steps; ++n) {
      sim.evaluate();
      sim.advance(dt);
      ASSERT_EQ(sim.breakdown(), "") << "step " << n;
    }
  };
  const auto make = [&](const io::ParticleFileData& state, double time, long step) {
    return Simulation<2>(makeSimulationSetup<2>(state, ModelSettings{}, fluid, &dict),
                         io::toParticleSet<2>(state), time, step);
  };
  Simulation<2> full = make(data, 0.0, 0);
  run(full, 1500);
  io::ParticleFileData written = data;  // the state at 0.15 s as a time directory holds it
  io::fillParticleData<2>(
      full.particles(), [](double) { return 0.0; }, written);
  ASSERT_EQ(written.referencePosition.size(), written.size());
  const double halfWay = full.time();
  run(full, 1500);  // to 0.3 s: the wall 1.5 times round the period
  Simulation<2> restarted = make(written, halfWay, 1500);
  run(restarted, 1500);
  omp_set_num_threads(threads);

  std::map<std::int64_t, Vec<2>> start;
  for (std::size_t i = 0; i < data.size(); ++i) start[data.id[i]] = fromXyz<2>(data.position[i]);
  const ParticleSet<2>& p = full.particles();
  const ParticleSet<2>& q = restarted.particles();
  ASSERT_EQ(q.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<2>& x = p.position[i];
    EXPECT_GE(x[0], 0.0);
    EXPECT_LT(x[0], 0.2);
    if (p.kind[i] == Kind::movingBoundary) {
      const double expected = std::fmod(start[p.id[i]][0] + full.time(), 0.2);
      EXPECT_NEAR(std::remainder(x[0] - expected, 0.2), 0.0, 1e-12) << "particle " << p.id[i];
      EXPECT_EQ(x[1], start[p.id[i]][1]);
      EXPECT_EQ(p.velocity[i], Vec<2>(1.0, 0.0));
    } else {
      EXPECT_GT(x[1], 0.005) << "water particle " << p.id[i] << " fell through the wall";
    }
    EXPECT_EQ(q.id[i], p.id[i]);  // memory order is a function of positions and ids
    EXPECT_EQ(q.position[i], p.position[i]) << "restart differs for particle " << p.id[i];
    EXPECT_EQ(q.velocity[i], p.velocity[i]) << "restart differs for particle " << p.id[i];
    EXPECT_EQ(q.density[i], p.density[i]) << "restart differs for particle " << p.id[i];
  }
}

// --- errors -----------------------------------------------------------------------------------

std::string errorFor(const std::string& text, int dimension = 2,
                     const fs::path& dir = fs::temp_directory_path()) {
  return errorOf([&] {
    if (dimension == 2) {
      motionsOf<2>(text, dir);
    } else {
      motionsOf<3>(text, dir);
    }
  });
}

TEST(MotionErrors, UnknownTypeAndMissingKeys) {
  const std::string unknown = errorFor("flap: {type: spin, centre: [0, 0, 0]}\n");
  EXPECT_CONTAINS(unknown, "constant/motionProperties:1: flap.type");
  EXPECT_CONTAINS(unknown, "linear");
  EXPECT_CONTAINS(unknown, "rotation");
  EXPECT_CONTAINS(unknown, "table");
  EXPECT_CONTAINS(errorFor("flap: {type: rotation, axis: [0, 1, 0], angularVelocity: 1, "
                           "endTime: 1}\n"),
                  "flap: missing required key 'centre'");
  EXPECT_CONTAINS(errorFor("flap: {type: rotation, centre: [0, 0, 0], angularVelocity: 1, "
                           "endTime: 1}\n"),
                  "flap: missing required key 'axis'");
  EXPECT_CONTAINS(errorFor("flap: {type: rotation, centre: [0, 0, 0], axis: [0, 1, 0], "
                           "endTime: 1}\n"),
                  "flap: missing required key 'angularVelocity'");
  const std::string endless =
      errorFor("flap: {type: rotation, centre: [0, 0, 0], axis: [0, 1, 0], angularVelocity: 1}\n");
  EXPECT_CONTAINS(endless, "constant/motionProperties:1: flap");
  EXPECT_CONTAINS(endless, "needs endTime or endAngle");
  EXPECT_CONTAINS(errorFor("flap: {type: rotation, centre: [0, 0, 0], axis: [0, 1, 0], "
                           "angularVelocity: 1, endTime: 1, endAngle: 2}\n"),
                  "flap.endAngle: give either endTime or endAngle, not both");
  EXPECT_CONTAINS(errorFor("flap: {type: rotation, centre: [0, 0, 0], axis: [0, 1, 0], "
                           "angularVelocity: 1, endTime: 1, velocity: [1, 0, 0]}\n"),
                  "unknown key 'velocity'");
  EXPECT_CONTAINS(errorFor("paddle: {type: table}\n"), "paddle: needs file");
  EXPECT_CONTAINS(errorFor("paddle: {type: table, file: a.dat, positions: [[0, 0, 0, 0]]}\n"),
                  "paddle.positions: give either file or positions");
  EXPECT_CONTAINS(errorFor("paddle: {type: linear, velocity: [1, 0, 0]}\n"),
                  "needs endTime or endDisplacement");
}

TEST(MotionErrors, AxisOfZeroLengthOrNotAlongYIn2D) {
  const std::string zero = errorFor(
      "flap: {type: rotation, centre: [0, 0, 0], axis: [0, 0, 0], angularVelocity: 1, "
      "endTime: 1}\n",
      3);
  EXPECT_CONTAINS(zero, "constant/motionProperties:1: flap.axis");
  EXPECT_CONTAINS(zero, "non-zero length");
  const std::string tilted = errorFor(
      "flap: {type: rotation, centre: [0, 0, 0], axis: [0, 1, 0.1], angularVelocity: 1, "
      "endTime: 1}\n");
  EXPECT_CONTAINS(tilted, "constant/motionProperties:1: flap.axis");
  EXPECT_CONTAINS(tilted, "turns about y");
  EXPECT_CONTAINS(tilted, "[0, 1, 0.1]");
}

TEST(MotionErrors, TableTimesNotIncreasingOrTooFewRows) {
  const std::string inlineRows = errorFor(
      "paddle:\n"
      "  type: table\n"
      "  positions:\n"
      "    - [0, 0, 0, 0]\n"
      "    - [0.5, 0.1, 0, 0]\n"
      "    - [0.5, 0.2, 0, 0]\n");
  EXPECT_CONTAINS(inlineRows, "constant/motionProperties:6: paddle.positions[2]");
  EXPECT_CONTAINS(inlineRows, "times must increase");
  EXPECT_CONTAINS(errorFor("paddle: {type: table, positions: [[0, 0, 0, 0]]}\n"),
                  "paddle.positions: a table needs at least two rows");
  EXPECT_CONTAINS(errorFor("paddle: {type: table, positions: [[0, 0, 0], [1, 0, 0]]}\n"),
                  "paddle.positions[0]");
  EXPECT_CONTAINS(errorFor("paddle: {type: table, positions: [[0, 0, 0, 0], [1, 0, 0.1, 0]]}\n"),
                  "paddle.positions[1]: dy is 0.1");
}

TEST(MotionErrors, TableFileMissingOrMalformedNamesTheFileAndLine) {
  const fs::path dir = fs::path(SPH_BINARY_DIR) / "testRuns" / "motionTest" / "badFiles";
  fs::create_directories(dir / "constant");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / "constant" / name) << text;
  };
  write("letters.dat", "# t dx dy dz\n0 0 0 0\n0.5 0.1 zero 0\n");
  write("three.dat", "0 0 0 0\n0.5 0.1 0\n");
  write("backwards.dat", "0 0 0 0\n\n0.5 0.1 0 0\n0.4 0.2 0 0\n");
  write("empty.dat", "# nothing\n");
  const std::string constant = (dir / "constant").string();
  const auto fileError = [&](const std::string& name) {
    return errorFor("paddle:\n  type: table\n  file: " + name + "\n", 2, dir);
  };
  const std::string missing = fileError("nothere.dat");
  EXPECT_CONTAINS(missing, "constant/motionProperties:3: paddle.file");
  EXPECT_CONTAINS(missing, constant + "/nothere.dat");
  EXPECT_CONTAINS(missing, "no such file");
  EXPECT_CONTAINS(fileError("letters.dat"), "paddle.file: " + constant + "/letters.dat:3:");
  EXPECT_CONTAINS(fileError("letters.dat"), "expected four numbers 't dx dy dz'");
  EXPECT_CONTAINS(fileError("three.dat"), constant + "/three.dat:2:");
  const std::string backwards = fileError("backwards.dat");
  EXPECT_CONTAINS(backwards, "constant/motionProperties:3: paddle.file: " + constant +
                                 "/backwards.dat:4: time 0.4 is not after the previous row's 0.5");
  EXPECT_CONTAINS(fileError("empty.dat"), "no rows");
  EXPECT_CONTAINS(fileError("."), "not a regular file");
}

}  // namespace
}  // namespace sph
