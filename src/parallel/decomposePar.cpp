#include "parallel/decomposePar.h"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "core/dictionary.h"
#include "core/errors.h"
#include "core/log.h"
#include "io/particleFile.h"
#include "io/timeDirectories.h"
#include "parallel/decomposeParDict.h"
#include "parallel/processorDirectories.h"
#include "parallel/subdomainBoxes.h"
#ifdef SPHFOAM_MPI
#include "parallel/rcbBoxes.h"
#endif
#include "postProcess/timeSelection.h"

namespace sph::parallel {

namespace fs = std::filesystem;

namespace {

// The particles of `data` at `indices` (in id order, as data is), with its field data.
io::ParticleFileData subset(const io::ParticleFileData& data, const std::vector<std::size_t>& indices) {
  io::ParticleFileData part = data;
  const auto pick = [&](auto& values, const auto& from) {
    if (from.empty()) return;
    values.resize(indices.size());
    for (std::size_t k = 0; k < indices.size(); ++k) values[k] = from[indices[k]];
  };
  pick(part.position, data.position);
  pick(part.velocity, data.velocity);
  pick(part.density, data.density);
  pick(part.pressure, data.pressure);
  pick(part.mass, data.mass);
  pick(part.kind, data.kind);
  pick(part.body, data.body);
  pick(part.id, data.id);
  pick(part.referencePosition, data.referencePosition);
  pick(part.ghostOffset, data.ghostOffset);
  return part;
}

// The subdomains' boxes by the dictionary's method.
SubdomainBoxes boxesFor(const DecomposeSettings& settings, const io::ParticleFileData& data) {
  const bool hasFluid = std::count(data.kind.begin(), data.kind.end(), 0) > 0;
  if (settings.method == DecompositionMethod::simple) {
    std::vector<io::Vec3> balanced;
    for (std::size_t i = 0; i < data.size(); ++i)
      if (balanceWeight(settings, data.kind[i], hasFluid) > 0) balanced.push_back(data.position[i]);
    return SubdomainBoxes::simple(balanced, settings.n, data.domainMin, data.domainMax);
  }
#ifdef SPHFOAM_MPI
  std::vector<double> weight(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) weight[i] = balanceWeight(settings, data.kind[i], hasFluid);
  static const Communicator self;  // decomposePar is one process: MPI as a singleton
  return rcbBoxes(self, data.position, weight, settings.subdomains, data.domainMin, data.domainMax,
                  settings.rcbTolerance());
#else
  return SubdomainBoxes::simple(data.position, settings.n, data.domainMin, data.domainMax);  // not reached: refused on reading
#endif
}

}  // namespace

void decomposePar(const fs::path& caseDir, const DecomposeOptions& options) {
  const std::vector<fs::path> existing = processorDirectories(caseDir);
  if (!existing.empty() && !options.force)
    throw InputError(fmt::format(
        "{}: already decomposed into {} subdomains (processor0 to processor{}): decomposePar "
        "-force replaces them",
        caseDir.string(), existing.size(), existing.size() - 1));
  const auto times = postProcess::selectTimes(caseDir, options.time,
                                              options.latestTime || !options.time);
  const io::WriteOptions format =
      io::readWriteOptions(Dictionary::read(caseDir / "system" / "controlDict"));

  bool removed = false;
  int subdomains = 0;
  for (const io::TimeDirectory& t : times) {
    const fs::path timeDir = caseDir / t.name;
    const io::ParticleFileData data = io::readParticles(timeDir / "particles.vtp");
    if (data.subdomain >= 0)
      throw InputError(fmt::format("{}: holds subdomain {} of a decomposed case, not a whole case",
                                   (timeDir / "particles.vtp").string(), data.subdomain));
    const DecomposeSettings settings = readDecomposeParDict(caseDir, data.dimension);
    const SubdomainBoxes boxes = boxesFor(settings, data);
    std::vector<std::vector<std::size_t>> members(boxes.size());
    for (std::size_t i = 0; i < data.size(); ++i)
      members[static_cast<std::size_t>(boxes.owner(data.position[i]))].push_back(i);

    // Everything read and checked: only now does the old decomposition go.
    if (!removed) {
      for (const fs::path& dir : existing) fs::remove_all(dir);
      fs::remove_all(caseDir / "processors");  // the old decomposition's .pvtp summaries
      removed = true;
    }
    subdomains = static_cast<int>(boxes.size());
    std::size_t largest = 0;
    for (int s = 0; s < subdomains; ++s) {
      io::ParticleFileData part = subset(data, members[static_cast<std::size_t>(s)]);
      part.subdomain = s;
      part.subdomainBoxes = boxes.boxes();
      io::StagedDirectory staged(processorDirectory(caseDir, s) / t.name);
      io::writeParticles(staged.path() / "particles.vtp", part, format);
      if (fs::exists(timeDir / "uniform"))
        fs::copy(timeDir / "uniform", staged.path() / "uniform", fs::copy_options::recursive);
      staged.commit();
      largest = std::max(largest, part.size());
    }
    std::string counts;
    std::size_t fluid = 0, largestFluid = 0;
    for (const auto& m : members) {
      std::size_t f = 0;
      for (std::size_t i : m) f += data.kind[i] == 0;
      counts += fmt::format(" {} ({} fluid)", m.size(), f);
      fluid += f;
      largestFluid = std::max(largestFluid, f);
    }
    const double mean = static_cast<double>(data.size()) / subdomains;
    const double meanFluid = static_cast<double>(fluid) / subdomains;
    log::info("Time {}: {} particles into {} subdomains:{}; largest / mean {:.3f}, of the fluid "
              "{:.3f} (method: {}, balance: {})",
              t.name, data.size(), subdomains, counts, mean > 0 ? largest / mean : 1.0,
              meanFluid > 0 ? largestFluid / meanFluid : 1.0,
              settings.method == DecompositionMethod::simple ? "simple" : "rcb", settings.balanceFluid ? "fluid" : "particles");
  }
  for (int s = 0; s < subdomains; ++s) io::writePvd(processorDirectory(caseDir, s));
}

}  // namespace sph::parallel
