// Validation of the dry-bed dam break (label "validationFast", about a minute: not in the
// default run of bin/sphFoamTest but in CI; `bin/sphFoamTest -L validationFast`): the tutorial
// at dx = 0.01, 0.005 and 0.0025 m to t = 0.25 s. The front converges under refinement, and at every resolution it
// leads Martin & Moyce (1952) by a time lag within their release delay (dryDamBreakTest.cpp).
#include <cmath>

#include "caseRunner.h"
#include "dryDamBreak.h"

namespace sph::test {

TEST(DryDamBreakValidation, FrontConvergesAndLeadsMartinAndMoyceAtEveryResolution) {
  const std::vector<std::string> spacings = {"0.01", "0.005", "0.0025"};
  std::vector<std::vector<std::pair<double, double>>> fronts;
  for (const std::string& dx : spacings) {
    Case c("dryDamBreak", "dryDamBreakValidation_" + dx);
    c.set("system/preProcessDict", "dx", dx);
    c.runUntil(0.25, 0.01);
    ASSERT_EQ(c.run("preProcess").exitCode, 0);
    const RunResult solve = c.run("sphFoam", 1);
    ASSERT_EQ(solve.exitCode, 0) << solve.errors;
    const RunResult waveFront = c.run("waveFront");
    ASSERT_EQ(waveFront.exitCode, 0) << waveFront.errors;
    const fs::path dir = c.dir() / "postProcessing" / "waveFront" / "0";
    fronts.push_back(readFrontSeries(dir / "waveFront.dat"));
    ASSERT_EQ(fronts.back().size(), 26u);
    for (const auto& [T, Z] : martinMoyceInWindow()) {
      const double lag = T - nondimensionalTimeToReach(fronts.back(), Z);
      std::cout << "dx = " << dx << ": Martin & Moyce T = " << T << ", Z = " << Z
                << ": SPH reaches it " << lag << " earlier in T\n";
      EXPECT_GT(lag, 0.0) << "dx = " << dx << ", T = " << T;
      EXPECT_LT(lag, 0.3) << "dx = " << dx << ", T = " << T;
    }
    const auto errors = readErrorFile(dir / "error.dat");
    ASSERT_EQ(errors.size(), 4u);
    std::cout << "dx = " << dx << ": rms / a against Martin & Moyce " << errors[1].relativeRms
              << ", Koshizuka & Oka " << errors[3].relativeRms << "\n";
    EXPECT_GT(errors[1].mean, 0.0) << "dx = " << dx;
    EXPECT_LT(errors[1].relativeRms, 0.3) << "dx = " << dx;
  }
  // Self-convergence: the rms difference (in Z) of the fronts of successive resolutions at
  // the 26 written times shrinks, measured 0.078 a (0.01 - 0.005) and 0.051 a (0.005 - 0.0025):
  // a ratio of 0.65, order 0.6. Artificial viscosity (alpha h c0, an O(h) viscosity) makes the
  // front converge at first order at best (ratio 0.5); 0.8 allows for that rate and the noise
  // of the front's dx/2 definition.
  const auto rmsDifference = [&](std::size_t coarse) {
    double sum = 0.0;
    for (std::size_t k = 0; k < fronts[coarse].size(); ++k) {
      const double d = fronts[coarse][k].second - fronts[coarse + 1][k].second;
      sum += d * d;
    }
    return std::sqrt(sum / static_cast<double>(fronts[coarse].size()));
  };
  const double coarse = rmsDifference(0), fine = rmsDifference(1);
  std::cout << "rms front difference (Z): dx 0.01 - 0.005 " << coarse << ", 0.005 - 0.0025 " << fine
            << "\n";
  EXPECT_LT(fine, 0.8 * coarse);
}

}  // namespace sph::test
