#pragma once
// Shapes to particles: boundary plates as two staggered layers, fluid blocks on the lattice
// with hydrostatic density, fluid points too close to a boundary dropped.
#include <string>
#include <vector>

#include "geometry/shapes.h"
#include "io/particleFile.h"
#include "models/tait.h"

namespace sph::geometry {

struct BlockReport {
  std::string name;
  std::vector<std::string> adjustments;  // "depth (z) 0.018 m is not a whole number of ..."
  std::size_t particles = 0;
  double surface = 0.0;  // water surface used for the hydrostatic start
};

struct GenerationReport {
  std::vector<BlockReport> blocks;
  std::vector<std::size_t> particlesPerBody;
  std::size_t droppedNearBoundary = 0;  // fluid lattice points closer than 0.75 dx to a wall
  std::size_t duplicateBoundary = 0;    // boundary points shared by two plates (corners)
};

// The deepest water column (snapped to the lattice): H of c0 = coefficient sqrt(|g| H).
double referenceDepth(const Geometry& g);

// Throws InputError if a fluid block crosses a wall (touching one is fine).
void checkBlocksAgainstWalls(const Geometry& g, const std::string& dictFile);

// gravity: the downward vertical acceleration (m/s^2) of the hydrostatic start.
io::ParticleFileData generateParticles(const Geometry& g, const Tait& eos, double gravity,
                                       GenerationReport& report);

}  // namespace sph::geometry
