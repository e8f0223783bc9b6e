#include "parallel/reconstructPar.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <numeric>
#include <vector>

#include <fmt/format.h>

#include "core/dictionary.h"
#include "core/errors.h"
#include "core/log.h"
#include "io/particleFile.h"
#include "io/timeDirectories.h"
#include "parallel/processorDirectories.h"
#include "postProcess/timeSelection.h"

namespace sph::parallel {

namespace fs = std::filesystem;

namespace {

std::string fileText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The case's field data of a subdomain file, which every subdomain of a time must share.
bool sameCase(const io::ParticleFileData& a, const io::ParticleFileData& b) {
  return a.dimension == b.dimension && a.dx == b.dx && a.domainMin == b.domainMin &&
         a.domainMax == b.domainMax && a.periodic == b.periodic && a.outflow == b.outflow &&
         a.referenceDepth == b.referenceDepth && a.bedLevel == b.bedLevel && a.time == b.time &&
         a.bodyNames == b.bodyNames && a.subdomainBoxes == b.subdomainBoxes &&
         (a.size() == 0 || b.size() == 0 ||
          (a.referencePosition.empty() == b.referencePosition.empty() &&
           a.ghostOffset.empty() == b.ghostOffset.empty()));
}

// Reads and checks the subdomain files of one time and joins them, in id order.
io::ParticleFileData join(const std::vector<fs::path>& processors, const std::string& time) {
  std::vector<io::ParticleFileData> parts;
  for (std::size_t s = 0; s < processors.size(); ++s) {
    const fs::path file = processors[s] / time / "particles.vtp";
    parts.push_back(io::readParticles(file));
    const io::ParticleFileData& part = parts.back();
    if (part.subdomain != static_cast<int>(s) || part.subdomainBoxes.size() != processors.size())
      throw InputError(fmt::format(
          "{}: holds subdomain {} of {}, expected subdomain {} of {} (the processor directories "
          "are not one decomposition: decomposePar -force)",
          file.string(), part.subdomain, part.subdomainBoxes.size(), s, processors.size()));
    if (!sameCase(part, parts.front()))
      throw InputError(fmt::format("{}: its case data (dimension, dx, domain, time, bodies, boxes "
                                   "or arrays) differ from {}'s",
                                   file.string(), (processors.front() / time).string()));
    if (fileText(processors[s] / time / "uniform" / "time") !=
        fileText(processors.front() / time / "uniform" / "time"))
      throw InputError(fmt::format("{}: differs from {}'s", (processors[s] / time / "uniform" / "time").string(),
                                   (processors.front() / time).string()));
  }
  io::ParticleFileData whole = parts.front();
  whole.subdomain = -1;
  whole.subdomainBoxes.clear();
  std::size_t n = 0;
  for (const auto& part : parts) n += part.size();
  // The particles of all parts in id order: (part, index) pairs sorted by id.
  std::vector<std::pair<std::size_t, std::size_t>> order;
  order.reserve(n);
  for (std::size_t s = 0; s < parts.size(); ++s)
    for (std::size_t i = 0; i < parts[s].size(); ++i) order.emplace_back(s, i);
  std::sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
    return parts[a.first].id[a.second] < parts[b.first].id[b.second];
  });
  for (std::size_t k = 1; k < n; ++k) {
    const auto& [s0, i0] = order[k - 1];
    const auto& [s1, i1] = order[k];
    if (parts[s0].id[i0] == parts[s1].id[i1])
      throw InputError(fmt::format("time {}: particle id {} is in both {} and {}", time,
                                   parts[s1].id[i1], processors[s0].filename().string(),
                                   processors[s1].filename().string()));
  }
  // An optional array comes from every part with particles or none (sameCase).
  const auto gather = [&](auto& values, auto member) {
    values.clear();
    for (const auto& [s, i] : order) {
      const auto& from = parts[s].*member;
      if (!from.empty()) values.push_back(from[i]);
    }
  };
  using D = io::ParticleFileData;
  gather(whole.position, &D::position);
  gather(whole.velocity, &D::velocity);
  gather(whole.density, &D::density);
  gather(whole.pressure, &D::pressure);
  gather(whole.mass, &D::mass);
  gather(whole.kind, &D::kind);
  gather(whole.body, &D::body);
  gather(whole.id, &D::id);
  gather(whole.referencePosition, &D::referencePosition);
  gather(whole.ghostOffset, &D::ghostOffset);
  return whole;
}

}  // namespace

void reconstructPar(const fs::path& caseDir, const ReconstructOptions& options) {
  const std::vector<fs::path> processors = processorDirectories(caseDir);
  if (processors.empty())
    throw InputError(fmt::format("{}: no processor directories to reconstruct (decomposePar "
                                 "writes them; sphFoam -parallel runs in them)",
                                 caseDir.string()));
  std::vector<std::string> unfinished;
  std::vector<io::TimeDirectory> times = postProcess::selectTimes(
      commonTimes(processors, unfinished), fmt::format("{} (in every processor directory)", caseDir.string()),
      options.time, options.latestTime);
  for (const std::string& t : unfinished)
    log::warning("time {} is not in every processor directory (a write cut short): left alone", t);
  if (options.newTimes)
    times.erase(std::remove_if(times.begin(), times.end(),
                               [&](const io::TimeDirectory& t) {
                                 return fs::exists(caseDir / t.name / "particles.vtp");
                               }),
                times.end());
  const io::WriteOptions format =
      io::readWriteOptions(Dictionary::read(caseDir / "system" / "controlDict"));
  for (const io::TimeDirectory& t : times) {
    const io::ParticleFileData whole = join(processors, t.name);
    io::StagedDirectory staged(caseDir / t.name);
    io::writeParticles(staged.path() / "particles.vtp", whole, format);
    const fs::path uniform = processors.front() / t.name / "uniform";
    if (fs::exists(uniform)) fs::copy(uniform, staged.path() / "uniform", fs::copy_options::recursive);
    staged.commit();
    log::info("Time {}: {} particles from {} subdomains", t.name, whole.size(), processors.size());
  }
  if (times.empty()) log::info("No time to reconstruct (-newTimes: the case has them all)");
  io::writePvd(caseDir);
}

}  // namespace sph::parallel
