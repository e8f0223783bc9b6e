#pragma once
// Where the water is: the leading edge of the main body of fluid and the bore position on a
// wet bed (DESIGN.md section 6). One estimator for tests, waveFront and the benchmark.
//
// The main body is the largest set of fluid particles connected by links shorter than
// linkLength (default 1.5 dx), so detached droplets and spray are ignored. Columns of width
// 2 dx along x hold the main-body particles; a column's height is its highest particle above
// the bed. The bore position is the furthest x of a column higher than the threshold.
#include <vector>

#include "io/particleFile.h"

namespace sph::postProcess {

struct FrontSettings {
  double origin = 0.0;       // x of the reference line (the reservoir's back wall)
  double bedLevel = 0.0;     // z of the bed
  double threshold = 0.04;   // height above the bed that counts as the bore (m)
  double linkLength = 0.0;   // 0: 1.5 dx
  double columnWidth = 0.0;  // 0: 2 dx
};

struct FrontResult {
  double front = 0.0;  // furthest x of the main body, from origin
  double bore = 0.0;   // furthest x of a column above the threshold, from origin (NaN if none)
  std::size_t mainBody = 0;  // particles in the main body
  std::size_t fluid = 0;     // fluid particles in all
};

FrontResult trackFront(const io::ParticleFileData& particles, const FrontSettings& settings);

// The labels of the connected fluid bodies: component index per particle (-1 for non-fluid),
// largest body first.
std::vector<int> fluidBodies(const io::ParticleFileData& particles, double linkLength);

}  // namespace sph::postProcess
