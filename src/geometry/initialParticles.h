#pragma once
// A case's dictionaries to its initial particles: what preProcess writes to 0/, and what the
// benchmark builds in memory (with the particle spacing overridden for resolution studies).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/particleGenerator.h"
#include "geometry/shapes.h"
#include "io/particleFile.h"
#include "models/fluidProperties.h"

namespace sph::geometry {

struct InitialParticles {
  Geometry geometry;
  FluidProperties fluid;
  io::ParticleFileData particles;
  GenerationReport report;
  std::vector<std::string> warnings;
  // Effective settings of the dictionaries read, as (file, lines).
  std::vector<std::pair<std::string, std::vector<std::string>>> settings;
};

// Reads system/preProcessDict and constant/fluidProperties of caseDir and makes the particles;
// dx, when given, replaces the dictionary's particle spacing. InputError on bad input.
InitialParticles initialParticles(const std::filesystem::path& caseDir,
                                  std::optional<double> dx = std::nullopt);

}  // namespace sph::geometry
