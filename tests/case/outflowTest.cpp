// An open outflow: water leaving the domain through a side the user declares open is removed
// and counted, not a breakdown; through a closed side it is one. And the time-step floor.
#include <cmath>
#include <map>

#include "breakdownCases.h"
#include "caseRunner.h"
#include "core/dictionary.h"
#include "postProcess/functionObject.h"

namespace sph::test {

namespace {

// The wet bed with the far end of the tank open: the still layer runs off the end of the bed
// at once (sqrt(g 0.018) = 0.42 m/s) and falls out of the domain through xMax or zMin.
Case openEndedChannel(const std::string& name, bool declareOutflow) {
  Case c("wetDamBreak", name);
  c.replace("system/preProcessDict", "open: [zMax]", "open: [zMax, xMax]");
  if (declareOutflow) c.set("system/preProcessDict", "domain.outflow", "[xMax, zMin]");
  c.runUntil(0.3, 0.1);
  return c;
}

long fluidCount(const io::ParticleFileData& p) {
  return static_cast<long>(std::count(p.kind.begin(), p.kind.end(), std::uint8_t{0}));
}

}  // namespace

TEST(Outflow, WaterLeavingThroughAnOpenSideIsRemovedAndCounted) {
  Case c = openEndedChannel("outflowOpen", true);
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  const RunResult r = c.run("sphFoam");
  ASSERT_EQ(r.exitCode, 0) << r.errors;
  const io::ParticleFileData start = c.particles("0"), end = c.particles("0.3");
  EXPECT_EQ(start.outflow, (std::array<bool, 6>{false, true, false, false, true, false}));

  const Dictionary state = Dictionary::read(c.dir() / "0.3" / "uniform" / "time");
  const long removed = state.integer("outflowParticles", 0, 0, 1000000);
  const double removedMass = state.scalar("outflowMass", Bounds::nonNegative());
  std::cout << removed << " of " << fluidCount(start) << " fluid particles left by 0.3 s\n";
  // The layer (4 rows, h = 0.02 m) drains off the end of the bed at Ritter's brink discharge
  // q = 8/27 sqrt(g) h^1.5 = 2.6e-3 m^2/s; the first water needs ~0.1 s to fall or run the
  // 0.05 m to the domain's edge, so ~0.2 s of it, 21 particles of dx^2, is out by 0.3 s.
  // Within a factor 2 of that.
  EXPECT_GE(removed, 10);
  EXPECT_LE(removed, 42);
  // Bookkeeping is exact: what is left plus what left is what there was, mass included.
  EXPECT_EQ(fluidCount(end) + removed, fluidCount(start));
  EXPECT_DOUBLE_EQ(removedMass, static_cast<double>(removed) * 1000.0 * 0.005 * 0.005);
  EXPECT_EQ(end.size() + static_cast<std::size_t>(removed), start.size());
  for (std::size_t i = 0; i < end.size(); ++i) {
    if (end.kind[i] != 0) continue;
    EXPECT_LE(end.position[i][0], end.domainMax[0]);
    EXPECT_GE(end.position[i][2], end.domainMin[2]);
  }
  EXPECT_NE(r.output.find(fmt::format("Outflow: {} fluid particles", removed)), std::string::npos)
      << r.output;

  // energy.dat: what is in the domain plus what left is the initial mass, at every time (to the
  // 10 digits written), and the energy the water carried out is accounted for.
  const DataTable e = readDataTable(c.dir() / "postProcessing" / "energy" / "0" / "energy.dat");
  ASSERT_EQ(e.rows.size(), 4u);
  const double initial = e.value(0, "mass");
  EXPECT_EQ(e.text(0, "outflowMass"), "0");
  for (std::size_t k = 0; k < e.rows.size(); ++k) {
    EXPECT_NEAR(e.value(k, "mass") + e.value(k, "outflowMass"), initial, 1e-9 * initial);
  }
  EXPECT_EQ(e.text(3, "outflowMass"), postProcess::formatValue(removedMass));
  const double outflowEnergy = state.scalar("outflowEnergy", Bounds::any());
  EXPECT_EQ(e.text(3, "outflowEnergy"), postProcess::formatValue(outflowEnergy));
  // The water leaves falling over the end of the bed (z = 0) to the domain's edge at
  // z = -0.05 m, faster than the 0.42 m/s it runs off at: between
  // m (g z + v^2/2) with z = -0.05 m, v = 0 and z = 0, v = 2 m/s per kg.
  EXPECT_GT(outflowEnergy, removedMass * (-9.81 * 0.05));
  EXPECT_LT(outflowEnergy, removedMass * 0.5 * 2.0 * 2.0);
}

// A restart carries the count on and continues bitwise as the uninterrupted run.
TEST(Outflow, RestartKeepsTheCountAndIsExact) {
  Case full = openEndedChannel("outflowFull", true);
  ASSERT_EQ(full.run("preProcess").exitCode, 0);
  ASSERT_EQ(full.run("sphFoam").exitCode, 0);
  Case restarted = openEndedChannel("outflowRestart", true);
  ASSERT_EQ(restarted.run("preProcess").exitCode, 0);
  restarted.set("system/controlDict", "endTime", "0.2");
  ASSERT_EQ(restarted.run("sphFoam").exitCode, 0);
  restarted.set("system/controlDict", "endTime", "0.3");
  ASSERT_EQ(restarted.run("sphFoam", 1).exitCode, 0);
  EXPECT_EQ(readText(restarted.dir() / "0.3" / "particles.vtp"),
            readText(full.dir() / "0.3" / "particles.vtp"));
  EXPECT_EQ(readText(restarted.dir() / "0.3" / "uniform" / "time"),
            readText(full.dir() / "0.3" / "uniform" / "time"));
  // energy.dat: the run to 0.2 continued to 0.3 appends the same rows as the one run to 0.3.
  EXPECT_EQ(readText(restarted.dir() / "postProcessing" / "energy" / "0" / "energy.dat"),
            readText(full.dir() / "postProcessing" / "energy" / "0" / "energy.dat"));
}

// Without the outflow declared, water leaving the domain is a breakdown (exit 2) that names it.
TEST(Outflow, LeavingThroughAClosedSideIsABreakdown) {
  Case c = openEndedChannel("outflowUndeclared", false);
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  const RunResult r = c.run("sphFoam");
  EXPECT_EQ(r.exitCode, 2) << r.errors;
  EXPECT_NE(r.errors.find("left the domain"), std::string::npos) << r.errors;
}

TEST(Outflow, UnknownSideIsRefusedWithTheKnownOnes) {
  Case c("wetDamBreak", "outflowBadSide");
  c.set("system/preProcessDict", "domain.outflow", "[yMax]");
  const RunResult r = c.run("preProcess");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.errors.find("domain.outflow"), std::string::npos) << r.errors;
  EXPECT_NE(r.errors.find("xMax"), std::string::npos) << r.errors;
  EXPECT_FALSE(fs::exists(c.dir() / "0"));
}

// The time-step floor: a gate yanked at 60 m/s makes the stable step collapse below the floor
// (collapsingStepCase); sphFoam stops as a breakdown naming the step, the floor and the particle
// that set it.
TEST(TimeStepFloor, CollapseIsABreakdownNamingTheParticle) {
  Case c = collapsingStepCase("stepFloor");
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  const RunResult r = c.run("sphFoam");
  EXPECT_EQ(r.exitCode, 2) << r.errors;
  EXPECT_NE(r.errors.find("fell below the floor 3e-05 s (minDeltaT in system/controlDict), set "
                          "by"),
            std::string::npos)
      << r.errors;
  EXPECT_NE(r.errors.find("boundary particle id"), std::string::npos) << r.errors;
  EXPECT_NE(r.errors.find("likely cause: a prescribed motion moves a boundary at 60 m/s"),
            std::string::npos)
      << r.errors;
  EXPECT_NE(r.errors.find("numerical breakdown at t = 0.015"), std::string::npos) << r.errors;
  // The last good state, one step before the gate starts, is the latest time directory; each
  // particle's values are its own (the walls where they stand at the start: the state saved
  // before the step follows the particles' memory when the collapsing evaluation reorders it).
  ASSERT_FALSE(c.times().empty());
  EXPECT_NEAR(c.times().back().value, 0.015, 2e-4);
  EXPECT_LE(c.times().back().value, 0.015);
  const io::ParticleFileData start = c.particles("0"), good = c.particles(c.times().back().name);
  ASSERT_EQ(good.size(), start.size());
  std::map<std::int64_t, io::Vec3> wall;
  for (std::size_t i = 0; i < start.size(); ++i)
    if (start.kind[i] == 1) wall[start.id[i]] = start.position[i];
  ASSERT_GT(wall.size(), 100u);
  long moved = 0;
  for (std::size_t i = 0; i < good.size(); ++i)
    if (const auto at = wall.find(good.id[i]); at != wall.end()) moved += good.position[i] != at->second;
  EXPECT_EQ(moved, 0) << "fixed wall particles with another particle's position in the last good state";
}

// A floor the start state is already below is bad input: nothing is written.
TEST(TimeStepFloor, StartBelowTheFloorIsBadInput) {
  Case c("wetDamBreak", "stepFloorStart");
  c.set("system/controlDict", "minDeltaT", "1");
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  const RunResult r = c.run("sphFoam");
  EXPECT_EQ(r.exitCode, 1) << r.errors;
  EXPECT_NE(r.errors.find("the start state is not sound: the stable time step"), std::string::npos)
      << r.errors;
  EXPECT_EQ(c.times().size(), 1u);
  EXPECT_FALSE(fs::exists(c.dir() / "postProcessing" / "energy"));
}

}  // namespace sph::test
