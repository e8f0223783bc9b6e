#include "geometry/initialParticles.h"

#include <algorithm>

#include <fmt/format.h>

#include "core/dictionary.h"
#include "core/errors.h"
#include "geometry/preProcessDict.h"

namespace sph::geometry {

InitialParticles initialParticles(const std::filesystem::path& caseDir, std::optional<double> dx) {
  InitialParticles out;
  const Dictionary dict = Dictionary::read(caseDir / "system" / "preProcessDict");
  out.geometry = readPreProcessDict(dict);
  if (dx) out.geometry.dx = *dx;
  checkBlocksAgainstWalls(out.geometry, dict.fileName());
  const double H = referenceDepth(out.geometry);
  const std::string noFluid = fmt::format(
      "{}: fluidBlocks: no fluid particle was made (blocks thinner than one spacing dx or "
      "covered by walls)",
      dict.fileName());
  if (!(H > 0.0)) throw InputError(noFluid);

  const Dictionary fluidDict = Dictionary::read(caseDir / "constant" / "fluidProperties");
  out.fluid = readFluidProperties(fluidDict, H, out.geometry.dimension);
  // The hydrostatic start measures depth along z, with the vertical part of gravity.
  const auto& g = out.fluid.g;
  if (!(g[2] < 0.0)) {
    throw InputError(fmt::format("{}: g: the hydrostatic start needs gravity pointing down "
                                 "(negative z component), got [{}, {}, {}]",
                                 fluidDict.fileName(), g[0], g[1], g[2]));
  }
  if (g[0] != 0.0 || g[1] != 0.0) {
    out.warnings.push_back(
        fmt::format("g has horizontal components: the hydrostatic start uses only g_z = {}", g[2]));
  }
  out.settings = {{dict.fileName(), dict.settings()}, {fluidDict.fileName(), fluidDict.settings()}};

  out.particles = generateParticles(out.geometry, out.fluid.equationOfState(), -g[2], out.report);
  if (std::count(out.particles.kind.begin(), out.particles.kind.end(), std::uint8_t{0}) == 0) {
    throw InputError(noFluid);
  }
  return out;
}

}  // namespace sph::geometry
