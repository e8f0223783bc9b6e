// Validation of the 3D dam break against an obstacle (label "validation": not in the default
// run; `bin/sphFoamTest -L validation -R DamBreak3D`): the tutorial as it is (dx = 0.02 m,
// 160k particles, 0.6 s, about 20 minutes on 2 quiet cores) and its comparison with the
// pressures Kleefsman et al. (2005) measured on the obstacle's front face (P1 at z = 0.021 m,
// P3 at 0.101 m): the first impact's time and peak.
//
// The bounds are set from the experiment and what the 2D tutorials showed, before the full run
// was made. Measured (tutorial README): P1 impact +0.014 s, P3 +0.037 s; peaks 6.3 and 3.2
// times the experiment's (a weakly compressible water hammer): the test fails on P3's impact
// and both peaks, a finding the README reports; the bounds are kept:
// - impact time within 0.03 s of the experiment's (0.396 s on P1): an SPH column released at
//   exactly t = 0, without air or wall friction, runs ahead of a real one by about the
//   release's delay (the dry dam break's front leads Martin & Moyce by 0.016-0.024 s,
//   tutorials/dryDamBreak), and the probes read one spacing out from the face, which the flow
//   (4-5 m/s) reaches 4-5 ms early; the coarse resolution's viscosity (alpha = 0.1) can hold the
//   front back by as much: 0.03 s either way, 8% of the 0.4 s the flow takes;
// - peak within a factor of two of the experiment's (10.9 kPa on P1, 6.6 kPa on P3): the peaks of
//   repeated dam-break impacts scatter by tens of per cent from one repetition to the next
//   (Lobovsky et al. 2014, J. Fluids Struct. 48:407, repeated theirs a hundred times for that
//   reason), the experiment's trace is one realisation digitised from a figure, and the 5 ms
//   average of the SPH pressure keeps the rise of the impact but not its sharpest spike.
#include <cmath>
#include <iostream>

#include "caseRunner.h"
#include "damBreak3D.h"

namespace sph::test {

TEST(DamBreak3DValidation, FirstImpactOnTheObstacleAgainstKleefsman) {
  Case c("damBreak3D", "damBreak3DValidation");
  const RunResult pre = c.run("preProcess");
  ASSERT_EQ(pre.exitCode, 0) << pre.errors;
  const RunResult solve = c.run("sphFoam");
  ASSERT_EQ(solve.exitCode, 0) << solve.errors;

  const auto rows =
      readComparison(c.dir() / "postProcessing" / "probeComparison" / "0" / "probeComparison.dat");
  ASSERT_EQ(rows.size(), 2u);
  for (const std::string name : {"P1", "P3"}) {
    const ComparisonRow& r = rows.at(name);
    std::cout << name << ": impact SPH " << r["impactSph"] << " s, experiment "
              << r["impactReference"] << " s (delay " << r["impactDelay"] << " s); peak SPH "
              << r["peakSph"] << " Pa at " << r["peakTimeSph"] << " s, experiment "
              << r["peakReference"] << " Pa at " << r["peakTimeReference"] << " s (ratio "
              << r["peakRatio"] << ")\n";
    EXPECT_LT(std::abs(r["impactDelay"]), 0.03) << name;
    EXPECT_GT(r["peakRatio"], 0.5) << name;
    EXPECT_LT(r["peakRatio"], 2.0) << name;
  }
  // The experiment's peaks themselves, as a check of the comparison's scaling (H = 0.55 m).
  EXPECT_NEAR(rows.at("P1")["peakReference"], 2.022 * 1000 * 9.81 * 0.55, 1e-3);
  EXPECT_NEAR(rows.at("P1")["impactReference"], 0.3961, 1e-4);
}

}  // namespace sph::test
