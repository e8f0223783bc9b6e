// The wet-bed dam break tutorial to t = 0.3 s: the run finishes cleanly, the state is finite
// and inside the domain, the bore has advanced as far as physics says it should, and the mass
// and energy bookkeeping of postProcessing/energy/0/energy.dat adds up (also without viscosity,
// where the scheme conserves energy).
#include <cmath>
#include <map>
#include <regex>

#include "caseRunner.h"
#include "evidence.h"
#include "postProcess/functionObject.h"
#include "core/phaseClock.h"

namespace sph::test {

void expectEnergyBookkeeping(const Case& c, const RunResult& solve);

// The time per phase at the end of the log: every phase, adding up to the wall time printed
// (to the table's rounding), the writes and function objects of this case counted, and the
// interaction loop the largest share (doc/benchmark.md).
void expectPhaseTable(const std::string& log) {
  const std::map<std::string, double> phases = readPhaseTable(log);
  ASSERT_EQ(phases.size(), phaseNames.size()) << log;
  double sum = 0.0;
  for (const auto& [name, seconds] : phases) {
    EXPECT_GE(seconds, 0.0) << name;
    sum += seconds;
  }
  std::smatch wall;
  ASSERT_TRUE(std::regex_search(log, wall, std::regex(R"(Wall time ([0-9.]+) s,)"))) << log;
  EXPECT_NEAR(sum, std::stod(wall[1]), 0.001 * phases.size());
  EXPECT_GT(phases.at("writes"), 0.0);
  EXPECT_GT(phases.at("function objects"), 0.0);
  for (const auto& [name, seconds] : phases) EXPECT_LE(seconds, phases.at("forces")) << name;
}

// (One run for the bore and the energy: a run takes a minute or two.)
TEST(WetDamBreak, BoreAdvancesAsStokerPredictsByPointThree) {
  Case c("wetDamBreak", "wetDamBreak_0.3");
  c.runUntil(0.3, 0.05);
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  const RunResult solve = c.run("sphFoam");
  ASSERT_EQ(solve.exitCode, 0) << solve.errors;
  EXPECT_NE(solve.output.find("particle-steps per second"), std::string::npos);
  expectPhaseTable(solve.output);

  // Every 0.05 s written, named exactly.
  std::vector<std::string> names;
  for (const auto& t : c.times()) names.push_back(t.name);
  EXPECT_EQ(names, (std::vector<std::string>{"0", "0.05", "0.1", "0.15", "0.2", "0.25", "0.3"}));

  const io::ParticleFileData p = c.particles("0.3");
  EXPECT_DOUBLE_EQ(p.time, 0.3);
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      ASSERT_TRUE(std::isfinite(p.position[i][a]) && std::isfinite(p.velocity[i][a]));
    }
    if (p.kind[i] == 2) continue;  // the gate is exempt from domain checks
    for (int a : {0, 2}) {
      EXPECT_GE(p.position[i][a], p.domainMin[a]) << "particle id " << p.id[i];
      EXPECT_LE(p.position[i][a], p.domainMax[a]) << "particle id " << p.id[i];
    }
  }

  // Bore: furthest x from the back wall where the surface stands above 0.04 m, half way from
  // the 0.018 m layer to Stoker's h2 = 0.063 m. Stoker's bore (instantaneous release) is at
  // 0.38 + 1.1857 x 0.3 = 0.736 m; the gate's opening time delays the SPH bore somewhat.
  const postProcess::FrontResult front = c.front("0.3");
  std::cout << "bore at t = 0.3 s: " << front.bore << " m (Stoker 0.736 m), front " << front.front
            << " m, main body " << front.mainBody << " of " << front.fluid << " fluid particles\n";
  expectAbove("wetDamBreak.boreAt0.3.low", front.bore, 0.55);
  expectBelow("wetDamBreak.boreAt0.3.high", front.bore, 0.85);
  // Almost all the water is one connected body at this time.
  EXPECT_GT(static_cast<double>(front.mainBody), 0.95 * static_cast<double>(front.fluid));

  SCOPED_TRACE("postProcessing/energy/0/energy.dat");
  expectEnergyBookkeeping(c, solve);
}

// energy.dat, a row per written time. The estimates the numbers are held to:
// - kinetic energy at 0.3 s: Stoker's solution (h0 = 0.15 m onto the h1 = 0.020 m layer that
//   preProcess made, h2 = 0.0658 m, u2 = 0.819 m/s, bore speed 1.177 m/s) holds
//   integral 1/2 rho h u^2 dx = 3.47 J/m in the rarefaction plus 7.69 J/m between it and the bore:
//   11.16 J/m. The gate frees the column over its first 0.1 s, so the SPH flow lags Stoker's by
//   about 0.06 s (0.8 of his energy, which grows like t); between 0.6 and 1.0 of it.
// - work of the gate: it rises at U = 1.5 m/s through the reservoir, wetted over L(t) = 0.15 m -
//   U t, until it leaves the water at 0.1 s. Its shear on the water, as in Stokes' first
//   problem, is tau = rho U sqrt(nu / (pi t)) with the artificial viscosity's
//   nu = alpha h c0 / 8 = 0.08 x 0.0065 x 15.77 / 8 = 1.0e-3 m^2/s (2D), so the work is
//   integral tau U L dt = rho U^2 sqrt(nu/pi) (0.3 sqrt(T) - T^1.5) = 2.6 J/m for T = 0.1 s;
//   within a factor 2 (Monaghan's viscosity acts on approaching pairs only, and the water
//   under the gate's lower end pushes it up: work the water does on the gate).
// - once the gate has stopped (0.25 m at 1.5 m/s: at 0.167 s) it does no work at all.
// - dissipated = E0 + work - E must be positive and grow: artificial viscosity only takes
//   energy; the fluid-only sums can gain at most the elastic energy the boundary particles
//   start with (they start compressed hydrostatically and relax), the tolerance used.
void expectEnergyBookkeeping(const Case& c, const RunResult& solve) {
  const DataTable e = readDataTable(c.dir() / "postProcessing" / "energy" / "0" / "energy.dat");
  ASSERT_EQ(e.rows.size(), 7u);
  const io::ParticleFileData start = c.particles("0");
  long fluid = 0;
  for (auto k : start.kind) fluid += k == 0;
  const double mass = start.mass[0], rho0 = 1000.0;
  const double boundaryEnergy = boundaryElasticEnergy(start, rho0);
  std::cout << "energy.dat:\n"
            << readText(c.dir() / "postProcessing/energy/0/energy.dat")
            << "elastic energy of the boundary particles at t = 0: " << boundaryEnergy << " J/m\n";
  const double kineticStoker = 11.16, workStokes = 2.6;
  for (std::size_t r = 0; r < e.rows.size(); ++r) {
    EXPECT_NEAR(e.value(r, "Time"), 0.05 * static_cast<double>(r), 1e-12);
    // Exact: every row holds the same n m.
    EXPECT_EQ(e.text(r, "mass"), postProcess::formatValue(static_cast<double>(fluid) * mass));
    EXPECT_EQ(e.text(r, "outflowMass"), "0");
    EXPECT_EQ(e.text(r, "outflowEnergy"), "0");
    const double mechanical =
        e.value(r, "kinetic") + e.value(r, "potential") + e.value(r, "internal");
    // (The columns are rounded to 10 digits: 5e-10 relative each.)
    EXPECT_NEAR(e.value(r, "mechanical"), mechanical, 2e-9 * std::abs(mechanical));
    const double dissipated = e.value(0, "mechanical") + e.value(r, "boundaryWork") - mechanical;
    EXPECT_NEAR(e.value(r, "dissipated"), dissipated, 2e-9 * e.value(0, "mechanical"));
    if (r == 0) continue;
    EXPECT_GT(e.value(r, "kinetic"), e.value(r - 1, "kinetic")) << "the water gathers speed";
    EXPECT_LT(e.value(r, "potential"), e.value(r - 1, "potential")) << "the column falls";
    EXPECT_GE(e.value(r, "boundaryWork"), e.value(r - 1, "boundaryWork"));
    EXPECT_GT(e.value(r, "dissipated"), e.value(r - 1, "dissipated") - boundaryEnergy);
    EXPECT_GT(e.value(r, "dissipated"), 0.0);
  }
  EXPECT_EQ(e.text(0, "kinetic"), "0");
  EXPECT_EQ(e.text(0, "boundaryWork"), "0");
  EXPECT_EQ(e.text(0, "dissipated"), "0");
  const std::size_t last = e.rows.size() - 1;
  EXPECT_GT(e.value(last, "kinetic"), 0.6 * kineticStoker);
  EXPECT_LT(e.value(last, "kinetic"), 1.0 * kineticStoker);
  EXPECT_GT(e.value(last, "boundaryWork"), 0.5 * workStokes);
  EXPECT_LT(e.value(last, "boundaryWork"), 2.0 * workStokes);
  EXPECT_EQ(e.text(last, "boundaryWork"), e.text(4, "boundaryWork"))
      << "the gate stopped at 0.167 s";
  // The end summary reports the change.
  EXPECT_NE(solve.output.find("Energy from t = 0 to 0.3: kinetic 0 -> "), std::string::npos)
      << solve.output;
}

// Without artificial viscosity and XSPH the scheme conserves energy but for its time error:
// the fluid's mechanical energy plus the boundary particles' elastic energy Ub changes by the
// gate's work alone, so dissipated = Ub(t) - Ub(0) + (time error). The gate is in the water
// for the 0.02 s run (it lifts 0.03 m). Halving cflNumber (the step) must shrink the time
// error at least 3 times (the scheme is second order: 4 times; measured 5.9), which a work
// taken at the wrong state (the step's start instead of its half step: first order) would not;
// at cflNumber 0.2 it is below 0.5% of the work (measured 0.22%: the bound leaves a factor of
// two for round-off-level changes of the scheme; a first-order work would be several percent).
TEST(WetDamBreakEnergy, InviscidRunConservesEnergyButForTheGatesWork) {
  std::vector<double> error, work;
  for (const std::string cfl : {"0.2", "0.1"}) {
    Case c("wetDamBreak", "wetDamBreak_inviscid_cfl" + cfl);
    c.runUntil(0.02, 0.01);
    c.set("system/controlDict", "cflNumber", cfl);
    c.set("system/controlDict", "functions", "{}");
    c.set("system/sphSchemes", "viscosity.model", "none");
    c.set("system/sphSchemes", "xsph.active", "false");
    ASSERT_EQ(c.run("preProcess").exitCode, 0);
    const RunResult r = c.run("sphFoam");
    ASSERT_EQ(r.exitCode, 0) << r.errors;
    const WorkBalance b = workBalance(c, "0.02");
    ASSERT_EQ(b.rows, 3u);
    error.push_back(b.timeError());
    work.push_back(b.work);
    std::cout << "cflNumber " << cfl << ": work of the gate " << b.work << " J/m, dissipated "
              << b.dissipated << " J/m, boundary particles' elastic energy " << b.boundaryElastic0
              << " -> " << b.boundaryElastic << " J/m: time error " << error.back() << " J/m\n";
  }
  EXPECT_GT(work[0], 0.1);  // 0.225 J/m: the pressure forces on the water around the gate's end
  EXPECT_NEAR(work[1], work[0], 0.01 * work[0]);
  expectBelow("wetDamBreak.inviscidEnergyError", std::abs(error[0]) / work[0], 0.005);
  EXPECT_LT(std::abs(error[1]), std::abs(error[0]) / 3.0);
}

}  // namespace sph::test
