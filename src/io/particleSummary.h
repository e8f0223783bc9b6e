#pragma once
// The particles of a decomposed case as one dataset for ParaView (doc/parallel.md section 2.5):
// processors/<time>/particles.pvtp joins the processor<N>/<time>/particles.vtp of that time,
// and the case's particles.pvd lists it for every time not reconstructed (writePvd).
#include <filesystem>
#include <string>
#include <vector>

#include "io/particleFile.h"

namespace sph::io {

// processors/<time name>/particles.pvtp of caseDir.
std::filesystem::path particleSummaryPath(const std::filesystem::path& caseDir, const std::string& timeName);

// Writes the .pvtp of the time `timeName` of a case decomposed into `subdomains`, its pieces
// processor<N>/<time>/particles.vtp (as relative paths), the arrays declared as `prototype`
// (one of the pieces' data: every piece has the same arrays) holds them. Written by VTK's
// parallel PolyData writer, summary only, through a temporary file and a rename.
void writeParticleSummary(const std::filesystem::path& caseDir, const std::string& timeName,
                          int subdomains, const ParticleFileData& prototype);

}  // namespace sph::io
