// sphFoam -parallel on every 2D tutorial as the tutorial sets it up, function objects included
// (damBreak3D: parallelDamBreak3DTest), shortened; periodic axes (poiseuille2D, its halo across
// the seam and, on 4 ranks, across more than one subdomain) and outflow sides (an open-ended
// channel, with a restart): every written time is the serial run's byte for byte after
// reconstructPar, the outflow's count, mass and energy in uniform/time included
// (doc/parallel.md section 2.4).
#include <string>

#include <fmt/format.h>

#include "caseRunner.h"
#include "core/dictionary.h"
#include "parallelCase.h"

namespace sph::test {


TEST(ParallelTutorials, EveryTwoDimensionalTutorialRunsAsItsSerialRunOnThreeRanks) {
  for (const std::string tutorial :
       {"dryDamBreak", "spillway2D", "stillWater", "wallImpact2D", "wetBedJet", "wetDamBreak"}) {
    const std::string prefix = "parallel_tutorial_" + tutorial;
    const Prepared p = prepare(tutorial, 0.02, prefix);
    const RunResult r = expectParallelRunIsSerial(p.start, p.serial, {3, 1, 1}, prefix);
    EXPECT_EQ(r.exitCode, 0) << tutorial << ": " << r.errors;
  }
}

// x periodic, one period of 20 columns: on 2 ranks each box is 10 columns wide and its halo
// (a pass of the support and skin and the skin again, 3.6 columns) reaches across the seam; on
// 8 ranks (2-3 columns each) across the next box too.
TEST(ParallelTutorials, PeriodicPoiseuilleFlowOnTwoAndEightRanks) {
  const Prepared p = prepare("poiseuille2D", 0.1, "parallel_periodic");
  for (const std::array<int, 3> n : {std::array{2, 1, 1}, {8, 1, 1}})
    expectParallelRunIsSerial(p.start, p.serial, n, "parallel_periodic");
}

// mDBC (wallImpact2D on lattice walls with free slip, Fourtakas diffusion and the penetration
// control: its validation's best setting) on 3 ranks: the halo covers each evaluation's pass
// for the boundary densities, read from the water at the ghost nodes (doc/parallel.md 2.4).
TEST(ParallelTutorials, MdbcWallImpactOnThreeRanks) {
  const Prepared p = prepare("wallImpact2D", 0.1, "parallel_mdbc", [](const Case& c) {
    c.set("system/preProcessDict", "domain", "{min: [-0.04, 0, -0.04], max: [3.24, 0, 3.0]}");
    c.set("system/preProcessDict", "walls.tank",
          "{type: box, min: [0, 0, 0], max: [3.22, 0, 1.8], open: [zMax], layout: lattice, "
          "layers: 3}");
    c.set("system/sphSchemes", "boundary", "{model: mDBC, slip: free, penetrationBeta: 2}");
    c.set("system/sphSchemes", "densityDiffusion", "{model: fourtakas, delta: 0.1}");
    c.set("system/controlDict", "functions", "{}");
  });
  expectParallelRunIsSerial(p.start, p.serial, {3, 1, 1}, "parallel_mdbc");
}

// SPS turbulence (with laminar viscosity, as Dalrymple & Rogers 2006 run it: its stress and
// divergence passes, its eddy viscosity in the time step over the owned particles only) and
// particle shifting, each on the wet bed on 3 ranks.
TEST(ParallelTutorials, SpsTurbulenceAndParticleShiftingOnThreeRanks) {
  for (const std::string model : {"sps", "shifting"}) {
    const Prepared p = prepare("wetDamBreak", 0.05, "parallel_" + model, [&](const Case& c) {
      c.set("system/controlDict", "functions", "{}");
      if (model == "sps") {
        c.set("constant/fluidProperties", "nu", "1.0e-6");
        c.set("system/sphSchemes", "viscosity", "{model: laminar}");
        c.set("system/sphSchemes", "turbulence", "{model: sps}");
      } else {
        c.set("system/sphSchemes", "shifting", "{model: fickian}");
      }
    });
    expectParallelRunIsSerial(p.start, p.serial, {3, 1, 1}, "parallel_" + model);
  }
}

// The wet bed with the far end of its tank open and outflow at xMax and zMin: the still layer
// runs off the bed at once, 10-40 particles by 0.3 s (outflowTest.cpp). On 3 ranks, stopped at
// 0.2 s and started again: the serial run's particles and its outflow bookkeeping, bit for bit.
TEST(ParallelTutorials, OutflowIsCountedAsInTheSerialRunAcrossARestart) {
  Case serial("wetDamBreak", "parallel_outflow_serial");
  serial.replace("system/preProcessDict", "open: [zMax]", "open: [zMax, xMax]");
  serial.set("system/preProcessDict", "domain.outflow", "[xMax, zMin]");
  serial.runUntil(0.3, 0.1);
  serial.set("system/controlDict", "functions", "{}");
  ASSERT_EQ(serial.run("preProcess").exitCode, 0);
  Case c(serial, "parallel_outflow");
  ASSERT_EQ(serial.run("sphFoam").exitCode, 0);
  const Dictionary state = Dictionary::read(serial.dir() / "0.3" / "uniform" / "time");
  ASSERT_GE(state.integer("outflowParticles", 0, 0, 1000000), 10);  // the case tests something

  decompose(c, {3, 1, 1});
  c.set("system/controlDict", "endTime", "0.2");
  ASSERT_EQ(runParallel(c, 3).exitCode, 0);
  c.set("system/controlDict", "endTime", "0.3");
  const RunResult r = runParallel(c, 3);
  ASSERT_EQ(r.exitCode, 0) << r.errors;
  EXPECT_NE(r.output.find(fmt::format("Outflow: {} fluid particles",
                                      state.integer("outflowParticles", 0, 0, 1000000))),
            std::string::npos) << r.output;
  ASSERT_EQ(c.run("reconstructPar").exitCode, 0);
  expectSameTimes(serial, c, 0.0, "3 ranks with outflow, restarted at 0.2 s");
}

}  // namespace sph::test
