// The wet-bed dam break tutorial to t = 0.3 s: the run finishes cleanly, the state is finite
// and inside the domain, and the bore has advanced as far as physics says it should.
#include <cmath>

#include "caseRunner.h"

namespace sph::test {

TEST(WetDamBreak, BoreAdvancesAsStokerPredictsByPointThree) {
  Case c("wetDamBreak", "wetDamBreak_0.3");
  c.runUntil(0.3, 0.05);
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  const RunResult solve = c.run("sphFoam");
  ASSERT_EQ(solve.exitCode, 0) << solve.errors;
  EXPECT_NE(solve.output.find("particle-steps per second"), std::string::npos);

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
  EXPECT_GT(front.bore, 0.55);
  EXPECT_LT(front.bore, 0.85);
  // Almost all the water is one connected body at this time.
  EXPECT_GT(static_cast<double>(front.mainBody), 0.95 * static_cast<double>(front.fluid));
}

}  // namespace sph::test
