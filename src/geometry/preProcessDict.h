#pragma once
// Reading system/preProcessDict:
//
//   dimension: 2
//   dx: 0.005
//   domain: { min: [-0.05, 0, -0.05], max: [2.05, 0, 0.66] }
//                                # optional outflow: [xMax]: water leaving there is removed
//   fluidBlocks:
//     reservoir: { min: [0, 0, 0], max: [0.38, 0, 0.15] }
//   walls:                       # fixed boundary particles
//     tank: { type: box, min: [0, 0, 0], max: [2, 0, 0.16], open: [zMax] }
//   movingWalls:                 # prescribed motion in constant/motionProperties
//     gate: { type: plate, min: [0.38, 0, 0], max: [0.38, 0, 0.16], outward: +x }
#include "core/dictionary.h"
#include "geometry/shapes.h"

namespace sph::geometry {

Geometry readPreProcessDict(const Dictionary& dict);

}  // namespace sph::geometry
