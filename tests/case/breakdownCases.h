#pragma once
// Cases set up to break down, shared by the breakdown tests of a serial run (variantsTest.cpp,
// outflowTest.cpp) and their parallel twins (parallelTest.cpp), each a copy of wetDamBreak.
#include <string>

#include "caseRunner.h"

namespace sph::test {

// Without any dissipation the wet bed at dx = 0.01 m gains energy from t = 0.5 s on (0.56 J/m
// by 1.0 s: 1.1%), past a limit of 0.4% of the energy the flow can release; written every
// 0.02 s to 1.0 s, no function objects.
inline Case energyGrowthCase(const std::string& name) {
  Case c("wetDamBreak", name);
  c.set("system/preProcessDict", "dx", "0.01");
  c.runUntil(1.0, 0.02);
  c.set("system/controlDict", "functions", "{}");
  c.set("system/controlDict", "maxEnergyGrowth", "0.004");
  c.set("system/sphSchemes", "viscosity.model", "none");
  return c;
}

// A gate yanked at 60 m/s at 0.015 s makes the stable step collapse (the approach term
// h v.x/r^2 reaches ~80 m/s against c0 = 15.8 m/s) below a floor of 3e-5 s, a third of the
// still-water step; written every 0.01 s to 0.1 s.
inline Case collapsingStepCase(const std::string& name) {
  Case c("wetDamBreak", name);
  c.runUntil(0.1, 0.01);
  c.set("system/controlDict", "minDeltaT", "3e-5");
  c.set("constant/motionProperties", "gate.velocity", "[0, 0, 60]");
  c.set("constant/motionProperties", "gate.startTime", "0.015");
  return c;
}

}  // namespace sph::test
