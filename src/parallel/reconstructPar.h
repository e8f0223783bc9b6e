#pragma once
// reconstructPar: joins the subdomains of processor<N>/<time>/ into <time>/ of the case
// (doc/parallel.md section 1).
#include <filesystem>
#include <optional>
#include <string>

namespace sph::parallel {

struct ReconstructOptions {
  std::optional<std::string> time;  // -time RANGE
  bool latestTime = false;          // -latestTime
  bool newTimes = false;            // -newTimes: skip times the case already has
};

// Writes <time>/particles.vtp (every subdomain's particles, in id order, without the
// decomposition) and <time>/uniform/ (processor0's) for each selected time that every
// processor directory holds (default all), then particles.pvd. InputError, before any file
// changes, for a case without processor directories or with mixed times; for subdomain files
// that do not belong together (another decomposition, another case, a particle in two), before
// that time is written.
void reconstructPar(const std::filesystem::path& caseDir, const ReconstructOptions& options);

}  // namespace sph::parallel
