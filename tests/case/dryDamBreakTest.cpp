// The dry-bed dam break tutorial (a water column a = 0.146 m wide, 2a high, released at t = 0)
// at dx = 0.01 m to t = 0.25 s: the surge front against Martin & Moyce (1952) and Koshizuka &
// Oka (1996), and error.dat with one row per reference.
#include <cmath>

#include "caseRunner.h"
#include "dryDamBreak.h"

namespace sph::test {

TEST(DryDamBreak, FrontLeadsMartinAndMoyceByTheirReleaseDelayAtMost) {
  Case c("dryDamBreak", "dryDamBreak_0.01");
  c.set("system/preProcessDict", "dx", "0.01");  // 15 x 29 rows (a, 2a rounded: the log says so)
  c.runUntil(0.25, 0.01);
  const RunResult pre = c.run("preProcess");
  ASSERT_EQ(pre.exitCode, 0) << pre.errors;
  EXPECT_NE(pre.output.find("made 15 rows, 0.15 m"), std::string::npos) << pre.output;
  const RunResult solve = c.run("sphFoam", 1);
  ASSERT_EQ(solve.exitCode, 0) << solve.errors;
  const RunResult waveFront = c.run("waveFront");
  ASSERT_EQ(waveFront.exitCode, 0) << waveFront.errors;

  // error.dat: one row per reference over the window [0, 0.25] s of system/waveFrontDict; the
  // run writes every 0.01 s (26 times); the experiments' points with t = T sqrt(a / (2 g)) in
  // the window: Martin & Moyce T <= 2.547 (4 of each column), Koshizuka & Oka T <= 2.719 (8).
  const auto errors = readErrorFile(c.dir() / "postProcessing" / "waveFront" / "0" / "error.dat");
  ASSERT_EQ(errors.size(), 4u);
  const std::vector<std::pair<std::string, long>> rows = {
      {"ritter", 26}, {"martinMoyce1952", 4}, {"martinMoyce1952small", 4}, {"koshizukaOka1996", 8}};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(errors[k].name, rows[k].first);
    EXPECT_EQ(errors[k].t0, 0.0);
    EXPECT_EQ(errors[k].t1, 0.25);
    EXPECT_EQ(errors[k].points, rows[k].second) << rows[k].first;
    EXPECT_EQ(errors[k].scale, 0.146) << "relative to the column width a";
    EXPECT_NEAR(errors[k].relativeRms, errors[k].rms / 0.146, 1e-9);
  }

  // Ritter's front starts at full speed 2 sqrt(g 2a) = 3.4 m/s from the column's face; the
  // column has to accelerate from rest first (the front reaches about 2.4 m/s by t = 0.25 s),
  // so the SPH front stays behind: by more than a (measured: rms 2.1 a, mean -1.9 a).
  EXPECT_LT(errors[0].mean, 0.0);
  EXPECT_GT(errors[0].relativeRms, 1.0);

  // Martin & Moyce's front (a = 2.25 in), as a time lag: the SPH front reaches each of their
  // distances Z earlier, by T = 0.10 to 0.23 at this resolution, and by a nearly constant
  // T = 0.19 to 0.24 at dx = 0.0025 m and 0.23 to 0.28 (0.020 to 0.024 s) at 0.00125 m
  // (tutorial README). A constant lag is the signature of the release: the experiment's
  // column is freed over a short but finite time (its T = 0 carries that), the model's stands
  // free at exactly t = 0, with no boundary layer on the floor, air or surface tension to hold
  // the front back. So the front must lead (one that lags has lost momentum it cannot lose),
  // and by no more than T = 0.3 (0.026 s): the finest run's lag and a little more. The
  // experiment's own scatter (its two column sizes) is at most 0.03 in Z in the window, T = 0.02.
  const auto front =
      readFrontSeries(c.dir() / "postProcessing" / "waveFront" / "0" / "waveFront.dat");
  for (const auto& [T, Z] : martinMoyceInWindow()) {
    const double lag = T - nondimensionalTimeToReach(front, Z);
    std::cout << "Martin & Moyce T = " << T << ", Z = " << Z << ": SPH reaches it " << lag
              << " earlier in T\n";
    EXPECT_GT(lag, 0.0) << "T = " << T;
    EXPECT_LT(lag, 0.3) << "T = " << T;
  }
  // The same in distance, from error.dat: measured rms 0.14 a, every point ahead (mean
  // 0.14 a; 0.30 a at dx = 0.00125 m). A lag of T = 0.3 at the front's speed dZ/dT = 1.0 to
  // 1.4 is 0.3 to 0.4 a.
  EXPECT_GT(errors[1].mean, 0.0);
  EXPECT_LT(errors[1].relativeRms, 0.3);
  EXPECT_GT(errors[2].mean, 0.0);
  EXPECT_LT(errors[2].relativeRms, 0.3);
  // Koshizuka & Oka's front starts with Z = 1 at T = 0 (the run: 1.06, the column made 15 rows
  // = 0.15 m plus dx/2 wide) and runs slower than Martin & Moyce's later on (0.24 in Z below
  // theirs at T = 2.7): measured rms 0.16 a, max 0.36 a at T = 2.7 (0.31 a and 0.63 a at
  // dx = 0.00125 m). The bounds: Martin & Moyce's plus the 0.24 by which Koshizuka & Oka's
  // front trails theirs (max: the lag of T = 0.3 at dZ/dT = 1.4, 0.42, plus 0.24).
  EXPECT_GT(errors[3].mean, 0.0);
  EXPECT_LT(errors[3].relativeRms, 0.4);
  EXPECT_LT(errors[3].max / 0.146, 0.7);
}

}  // namespace sph::test
