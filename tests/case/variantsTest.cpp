// The other code paths a user can switch on: the Shepard filter, the Wendland kernel, a faster
// gate, the symplectic scheme, density diffusion, SPS turbulence, particle shifting, 3D, and the breakdown path (exit code 2, last
// good state kept, restart from it).
#include <cmath>

#include <regex>
#include <sstream>

#include "breakdownCases.h"
#include "caseRunner.h"

namespace sph::test {

namespace {

struct Variant {
  std::string name, dictionary, key, value, logLine;
};

void PrintTo(const Variant& v, std::ostream* os) {
  *os << v.name;
}

class WetDamBreakVariant : public ::testing::TestWithParam<Variant> {};

// Each variant of the source study runs to 0.3 s, says in its log that the model is active,
// and moves the bore as far as the reference run within the same physical window.
TEST_P(WetDamBreakVariant, RunsAndMovesTheBore) {
  const Variant& v = GetParam();
  Case c("wetDamBreak", "variant_" + v.name);
  c.runUntil(0.3, 0.1);
  c.set(v.dictionary, v.key, v.value);
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  const RunResult r = c.run("sphFoam");
  ASSERT_EQ(r.exitCode, 0) << r.errors;
  EXPECT_NE(r.output.find(v.logLine), std::string::npos) << "log lacks '" << v.logLine << "'";
  const double bore = c.front("0.3").bore;
  std::cout << v.name << ": bore at 0.3 s " << bore << " m\n";
  EXPECT_GT(bore, 0.55);
  EXPECT_LT(bore, 0.85);
}

INSTANTIATE_TEST_SUITE_P(
    SourceStudy, WetDamBreakVariant,
    ::testing::Values(Variant{"shepard", "system/sphSchemes", "densityFilter.model", "shepard",
                              "density filter    Shepard every 30 steps"},
                      Variant{"wendland", "system/sphSchemes", "kernel", "wendlandC2",
                              "kernel            wendlandC2"},
                      Variant{"gate2", "constant/motionProperties", "gate.velocity", "[0, 0, 2.0]",
                              "gate.velocity: [0, 0, 2]"},
                      Variant{"symplectic", "system/sphSchemes", "timeScheme", "symplectic",
                              "time scheme       symplectic"},
                      Variant{"molteniColagrossi", "system/sphSchemes", "densityDiffusion.model",
                              "molteniColagrossi", "density diffusion Molteni & Colagrossi"},
                      Variant{"fourtakas", "system/sphSchemes", "densityDiffusion.model",
                              "fourtakas", "density diffusion Fourtakas et al."},
                      Variant{"sps", "system/sphSchemes", "turbulence", "{model: sps}",
                              "turbulence        SPS (Dalrymple & Rogers 2006)"},
                      Variant{"shifting", "system/sphSchemes", "shifting", "{model: fickian}",
                              "shifting          Fickian (Lind et al. 2012), A = 2"}),
    [](const auto& info) { return info.param.name; });

}  // namespace

// 3D: a small tank at rest keeps still and hydrostatic.
TEST(StillWater3D, StaysAtRest) {
  Case c("", "stillWater3D");
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  c.runUntil(0.3, 0.1);
  const RunResult r = c.run("sphFoam");
  ASSERT_EQ(r.exitCode, 0) << r.errors;
  EXPECT_NE(r.output.find("3D"), std::string::npos);
  const io::ParticleFileData p = c.particles("0.3");
  ASSERT_EQ(p.dimension, 3);
  const double g = 9.81, H = 0.1;
  double maxSpeed = 0.0, sumSpeed2 = 0.0;
  int fluid = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != 0) continue;
    const auto& v = p.velocity[i];
    const double speed2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    maxSpeed = std::max(maxSpeed, std::sqrt(speed2));
    sumSpeed2 += speed2;
    ++fluid;
    for (int a = 0; a < 3; ++a) {
      EXPECT_GT(p.position[i][a], 0.0);
      EXPECT_LT(p.position[i][a], 0.2);
    }
  }
  const double rmsSpeed = std::sqrt(sumSpeed2 / fluid);
  std::cout << "3D tank at 0.3 s: rms fluid speed " << rmsSpeed << " m/s, max " << maxSpeed
            << " m/s (sqrt(gH) = " << std::sqrt(g * H) << " m/s)\n";
  // Spurious kinetic energy of the settling hydrostatic start: rms speed below 1% of the
  // shallow-water wave speed sqrt(g H) (1 cm/s). The fastest particles are the vertical
  // corner columns of the box, where two walls' boundary particles meet; they stay below 10%.
  EXPECT_LT(rmsSpeed, 0.01 * std::sqrt(g * H));
  EXPECT_LT(maxSpeed, 0.10 * std::sqrt(g * H));
}

// A time step far beyond the stability limit: sphFoam detects the breakdown, stops with exit
// code 2, keeps the last good state as a normal time directory (from which a restart starts)
// and the broken one in <time>.failed/; the start directory is not touched.
TEST(Breakdown, StopsWithExitCodeTwoAndKeepsTheLastGoodState) {
  Case c("wetDamBreak", "breakdown");
  c.set("system/controlDict", "adjustTimeStep", "false");
  c.set("system/controlDict", "deltaT", "0.004");  // about 50 times the stable step
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  const std::string start = readText(c.dir() / "0" / "particles.vtp");
  const RunResult r = c.run("sphFoam");
  EXPECT_EQ(r.exitCode, 2) << r.errors;
  EXPECT_NE(r.errors.find("numerical breakdown at t = "), std::string::npos) << r.errors;
  EXPECT_NE(r.errors.find("of particle id"), std::string::npos) << r.errors;
  EXPECT_NE(r.errors.find("likely cause: the time step 0.004 s is"), std::string::npos) << r.errors;
  EXPECT_EQ(readText(c.dir() / "0" / "particles.vtp"), start) << "the start state was rewritten";

  std::string failed;
  for (const auto& e : fs::directory_iterator(c.dir())) {
    const std::string name = e.path().filename().string();
    if (name.size() > 7 && name.substr(name.size() - 7) == ".failed") failed = name;
  }
  ASSERT_FALSE(failed.empty()) << "no <time>.failed/";
  EXPECT_TRUE(fs::exists(c.dir() / failed / "particles.vtp"));
  // The last good state is the latest time directory, before the failed time, and readable.
  const auto times = c.times();
  ASSERT_GE(times.size(), 1u);
  const double failedTime = std::stod(failed.substr(0, failed.size() - 7));
  EXPECT_LT(times.back().value, failedTime);
  EXPECT_NE(r.errors.find("last good state in " + times.back().name), std::string::npos)
      << r.errors;
  const io::ParticleFileData good = c.particles(times.back().name);
  EXPECT_GT(good.size(), 4000u);
}

// Energy growth is a breakdown too (energyGrowthCase: the wet bed without dissipation); with
// the limit at 0.4% of the energy the flow can release, sphFoam stops at the first written time past it, keeps the one before as
// the last good state (its energy row within the limit) and says why; a restart from there with
// artificial viscosity back on runs to the end.
TEST(Breakdown, EnergyGrowthIsDiagnosed) {
  Case c = energyGrowthCase("energyGrowth");
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  const RunResult r = c.run("sphFoam");
  ASSERT_EQ(r.exitCode, 2) << r.errors;
  EXPECT_NE(r.errors.find("the water's energy grew by"), std::string::npos) << r.errors;
  EXPECT_NE(r.errors.find("likely cause: no artificial viscosity and no density diffusion"),
            std::string::npos)
      << r.errors;
  std::smatch releasable;
  ASSERT_TRUE(std::regex_search(r.output, releasable, std::regex("of the ([0-9.e+-]+) J/m the")))
      << r.output;
  const double limit = 0.004 * std::stod(releasable[1]);  // the gate's work is < 1 J/m here

  // energy.dat: every written time within the limit; the last row (the failed time) past it.
  const DataTable energy =
      readDataTable(c.dir() / "postProcessing" / "energy" / "0" / "energy.dat");
  std::vector<std::pair<double, double>> rows;  // time, dissipated
  for (std::size_t i = 0; i < energy.rows.size(); ++i)
    rows.emplace_back(energy.value(i, "Time"), energy.value(i, "dissipated"));
  ASSERT_GE(rows.size(), 3u);
  const auto times = c.times();
  EXPECT_LT(rows.back().second, -limit);
  EXPECT_GT(rows.back().first, 0.5);
  EXPECT_NEAR(rows[rows.size() - 2].first, times.back().value, 1e-9);
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) EXPECT_GE(rows[i].second, -limit * 1.03);
  EXPECT_NE(r.errors.find("last good state in " + times.back().name), std::string::npos)
      << r.errors;
  EXPECT_TRUE(
      fs::exists(c.dir() / (io::timeName(rows.back().first, 6) + ".failed") / "particles.vtp"));

  c.set("system/sphSchemes", "viscosity.model", "artificial");
  const RunResult again = c.run("sphFoam");
  EXPECT_EQ(again.exitCode, 0) << again.errors;
  EXPECT_EQ(c.times().back().name, "1");
}

// Clumped particles are named as the likely cause (doc/design.md section 4.3): the dry column
// (dx = 0.01 m, 435 fluid particles) with XSPH and alpha = 0.01, ten of its particles moved to
// dx/100 from their right neighbours (10 pairs among 435 fluid particles, where the diagnosis
// looks for more than one per thousand), and one particle driven down into the one below it at 30 m/s from
// 1299.5 kg/m^3, which takes it past the density limit of 1300 within two steps.
TEST(Breakdown, ClumpedParticlesAreNamedAsTheCause) {
  Case c("dryDamBreak", "breakdownClumps");
  c.set("system/preProcessDict", "dx", "0.01");
  c.set("system/sphSchemes", "viscosity.alpha", "0.01");
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  const fs::path start = c.dir() / "0" / "particles.vtp";
  io::ParticleFileData p = io::readParticles(start);
  const double dx = p.dx;
  int moved = 0;
  for (std::size_t i = 0; i < p.size() && moved < 10; ++i) {
    const io::Vec3 x = p.position[i];
    // the column's first lattice column (x = dx), every third row: ten pairs, far apart
    const long column = std::lround(x[0] / dx) - 1, row = std::lround(x[2] / dx) - 1;
    if (p.kind[i] != 0 || column != 0 || row % 3 != 1) continue;
    p.position[i][0] += 0.99 * dx;
    ++moved;
  }
  ASSERT_EQ(moved, 10);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const io::Vec3 x = p.position[i];
    if (p.kind[i] == 0 && std::lround(x[0] / dx) == 8 && std::lround(x[2] / dx) == 10) {
      p.density[i] = 1299.5;
      p.velocity[i] = {0.0, 0.0, -30.0};
    }
  }
  io::writeParticles(start, p);
  const RunResult r = c.run("sphFoam");
  EXPECT_EQ(r.exitCode, 2) << r.errors;
  EXPECT_NE(r.errors.find("likely cause: the particles have clumped: 10 pairs of fluid particles "
                          "closer than dx/10 among 435; XSPH with artificial viscosity alpha = 0.01"),
            std::string::npos)
      << r.errors;
}

// A start state that breaks the density limits is bad input (exit 1), not a breakdown: the
// run must not rewrite the start directory as "the last good state".
TEST(Breakdown, UnsoundStartStateIsBadInput) {
  Case c("wetDamBreak", "unsoundStart");
  c.set("system/sphSchemes", "densityLimits", "[0.999, 1.0001]");
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  const std::string start = readText(c.dir() / "0" / "particles.vtp");
  const RunResult r = c.run("sphFoam");
  EXPECT_EQ(r.exitCode, 1) << r.errors;
  EXPECT_NE(r.errors.find("the start state is not sound"), std::string::npos) << r.errors;
  EXPECT_EQ(readText(c.dir() / "0" / "particles.vtp"), start);
  EXPECT_EQ(c.times().size(), 1u);
}

}  // namespace sph::test
