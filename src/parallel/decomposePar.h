#pragma once
// decomposePar: splits the particles of a case's time directories into the subdomains of
// system/decomposeParDict, processor<N>/<time>/ (doc/parallel.md section 1).
#include <filesystem>
#include <optional>
#include <string>

namespace sph::parallel {

struct DecomposeOptions {
  bool force = false;               // replace an existing decomposition
  std::optional<std::string> time;  // -time RANGE
  bool latestTime = false;          // -latestTime
};

// Writes processor<N>/<time>/particles.vtp (the particles the subdomain's box holds, in id
// order, with the boxes of all; the time's uniform/ copied) and processor<N>/particles.pvd for
// the selected times (default the latest, where sphFoam starts by default). InputError,
// before any file changes, if the case is already decomposed and force is not set, or for bad
// input (decomposeParDict, a time directory that is missing or holds a subdomain's file).
void decomposePar(const std::filesystem::path& caseDir, const DecomposeOptions& options);

}  // namespace sph::parallel
