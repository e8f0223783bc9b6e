#include "parallel/processorDirectories.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <map>
#include <set>

#include <fmt/format.h>

#include "core/errors.h"

namespace sph::parallel {

namespace fs = std::filesystem;

fs::path processorDirectory(const fs::path& caseDir, int subdomain) {
  return caseDir / fmt::format("processor{}", subdomain);
}

std::vector<fs::path> processorDirectories(const fs::path& caseDir) {
  std::set<long> numbers;
  for (const auto& entry : fs::directory_iterator(caseDir)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name.rfind("processor", 0) != 0 || name.size() == 9) continue;
    const std::string digits = name.substr(9);
    if (digits.size() > 6 || !std::all_of(digits.begin(), digits.end(), ::isdigit)) continue;
    if (digits.size() > 1 && digits[0] == '0') continue;
    numbers.insert(std::stol(digits));
  }
  std::vector<fs::path> dirs;
  long expected = 0;
  for (long n : numbers) {
    if (n != expected)
      throw InputError(fmt::format("{}: processor{} is missing (the case has processor{}): "
                                   "decomposePar -force decomposes the case again",
                                   caseDir.string(), expected, n));
    dirs.push_back(processorDirectory(caseDir, static_cast<int>(n)));
    ++expected;
  }
  return dirs;
}

std::vector<io::TimeDirectory> commonTimes(const std::vector<fs::path>& processors,
                                           std::vector<std::string>& skipped) {
  // Each time name with the processors that hold it.
  std::map<std::string, std::vector<std::size_t>> holders;
  std::map<std::string, double> values;
  for (std::size_t p = 0; p < processors.size(); ++p)
    for (const auto& t : io::listTimeDirectories(processors[p]))
      if (fs::exists(processors[p] / t.name / "particles.vtp")) {
        holders[t.name].push_back(p);
        values[t.name] = t.value;
      }
  std::vector<io::TimeDirectory> common;
  double latest = -std::numeric_limits<double>::infinity();
  for (const auto& [name, held] : holders) {
    latest = std::max(latest, values[name]);
    if (held.size() == processors.size()) common.push_back({values[name], name});
  }
  for (const auto& [name, held] : holders) {
    if (held.size() == processors.size()) continue;
    // Ranks write their times in order: only the newest can be a write cut short.
    if (values[name] == latest) {
      skipped.push_back(name);
      continue;
    }
    std::size_t lacking = 0;
    while (std::find(held.begin(), held.end(), lacking) != held.end()) ++lacking;
    throw InputError(fmt::format(
        "{} has no time {} that {} has: the processor directories hold different times; "
        "decompose again (decomposePar -force) or copy the missing time",
        processors[lacking].string(), name, processors[held.front()].filename().string()));
  }
  std::sort(common.begin(), common.end(),
            [](const io::TimeDirectory& a, const io::TimeDirectory& b) { return a.value < b.value; });
  return common;
}

}  // namespace sph::parallel
