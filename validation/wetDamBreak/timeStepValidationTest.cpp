// The time step's own error on the wet bed (label validation: two runs to 1.5 s, about four
// minutes on 2 threads): at cflNumber 0.4 (the largest controlDict allows) the flow must be the
// one cflNumber 0.2 computes, its bore within 2 dx of the 0.2 run's at every written time.
// The bound is what round-off alone does to this flow: five runs of the tutorial translated by
// whole spacings (0, (1, 1), (4, 0), (0, 4), (20, 10) dx in x and z: the same physics, the
// particles' coordinates rounded differently) agree exactly until the bore breaks (0.6 s) and
// then differ by at most 1.8 dx (cflNumber 0.2) and 2.0 dx (0.4) at a written time, by the
// estimator of doc/design.md section 9.2 (the earlier one, columns 2 dx wide, moved by 4.1 and
// 7.9 dx). Were the doubled step the same flow, its bore would lie inside that envelope too, at
// most its width from the cflNumber 0.2 run's: a larger difference is the time step's own, not
// the breaking bore's chaos (2 dx is also the first bound this comparison had). Measured
// (2026-12-22): the doubled step's bore runs ahead of the cflNumber 0.2 run's by 1.9 and
// 2.0 dx at 0.6 and 0.7 s in the mean over the translated runs, where each set of five agrees
// within 0.4-1.1 dx: a systematic effect of the step, beyond round-off. This test fails on it
// (its own pair: +1.94 dx at 0.6 s, +2.67 dx at 0.7 s, -2.04 dx at 1.3 s), a finding the README
// reports; Stability.DoubleCflNumber asserts that the same run is sound.
#include <cmath>

#include "caseRunner.h"
#include "evidence.h"
#include "fluidSummary.h"

namespace sph::test {

TEST(TimeStepValidation, DoubleCflNumberKeepsTheBoreWithinRoundOff) {
  Case c = wetBed("timeStep_cfl04", 1.5, 0.1);
  c.set("system/controlDict", "cflNumber", "0.4");
  Case reference = wetBed("timeStep_cfl02", 1.5, 0.1);
  for (const Case* run : {&c, &reference}) {
    ASSERT_EQ(run->run("preProcess").exitCode, 0);
    const RunResult r = run->run("sphFoam");
    ASSERT_EQ(r.exitCode, 0) << r.errors;
  }
  const double dx = 0.005;
  double worstBore = 0.0;
  std::string worstTime;
  ASSERT_EQ(c.times().size(), reference.times().size());
  for (const auto& t : c.times()) {
    const double bore = c.front(t.name).bore, bore02 = reference.front(t.name).bore;
    ASSERT_TRUE(std::isfinite(bore) && std::isfinite(bore02)) << t.name;
    std::cout << "cflNumber 0.4: t = " << t.name << " bore " << bore << " m, cflNumber 0.2 "
              << bore02 << " m (" << (bore - bore02) / dx << " dx)\n";
    if (std::abs(bore - bore02) > worstBore) {
      worstBore = std::abs(bore - bore02);
      worstTime = t.name;
    }
  }
  std::cout << "bore within " << worstBore / dx << " dx of the cflNumber 0.2 run (at "
            << worstTime << " s)\n";
  expectBelow("timeStep.cfl04BoreOffset", worstBore / dx, 2.0);
}

}  // namespace sph::test
