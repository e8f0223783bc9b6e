#include "postProcess/timeSelection.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "core/errors.h"

namespace fs = std::filesystem;

namespace sph::postProcess {

namespace {

struct Interval {
  double lo, hi;
};

double parseTime(const std::string& text, const std::string& range) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v)) {
    throw InputError(fmt::format("-time '{}': '{}' is not a time (expected e.g. 0.3, 0.1:0.5, :0.2, 1:)",
                                 range, text));
  }
  return v;
}

std::vector<Interval> parseRange(const std::string& range) {
  std::vector<Interval> out;
  if (!range.empty() && range.back() == ',') throw InputError(fmt::format("-time '{}': empty item", range));
  std::stringstream items(range);
  const double inf = std::numeric_limits<double>::infinity();
  for (std::string item; std::getline(items, item, ',');) {
    if (item.empty()) throw InputError(fmt::format("-time '{}': empty item", range));
    const auto colon = item.find(':');
    if (colon == std::string::npos) {
      const double t = parseTime(item, range);
      out.push_back({t, t});
    } else {
      const std::string a = item.substr(0, colon), b = item.substr(colon + 1);
      out.push_back({a.empty() ? -inf : parseTime(a, range), b.empty() ? inf : parseTime(b, range)});
    }
  }
  if (out.empty()) throw InputError(fmt::format("-time '{}': no times given", range));
  return out;
}

// Bounds match the directory whose name stands for them despite round-off of the name.
bool inside(double t, const Interval& i) {
  const double tol = 1e-9 * std::max(1.0, std::abs(t));
  return t >= i.lo - tol && t <= i.hi + tol;
}

}  // namespace

std::vector<io::TimeDirectory> selectTimes(const fs::path& caseDir, const std::optional<std::string>& range,
                                           bool latestTime) {
  std::vector<io::TimeDirectory> all;
  for (const auto& t : io::listTimeDirectories(caseDir)) {
    if (fs::exists(caseDir / t.name / "particles.vtp")) all.push_back(t);
  }
  // A decomposed case run with -parallel has its times in processor<N>/ only.
  if (all.empty() && fs::is_directory(caseDir / "processor0"))
    throw InputError(fmt::format("{}: no time directories with particles.vtp, but the case is "
                                 "decomposed (processor0 ...): run reconstructPar first",
                                 caseDir.string()));
  return selectTimes(std::move(all), caseDir.string(), range, latestTime);
}

std::vector<io::TimeDirectory> selectTimes(std::vector<io::TimeDirectory> all, const std::string& where,
                                           const std::optional<std::string>& range, bool latestTime) {
  if (all.empty()) {
    throw InputError(
        fmt::format("{}: no time directories with particles.vtp (run preProcess and sphFoam first)", where));
  }
  std::vector<io::TimeDirectory> selected = all;
  if (range) {
    const auto intervals = parseRange(*range);
    selected.clear();
    for (const auto& t : all) {
      for (const auto& i : intervals) {
        if (inside(t.value, i)) {
          selected.push_back(t);
          break;
        }
      }
    }
    if (selected.empty()) {
      throw InputError(fmt::format("-time '{}': no time directory of {} in that range (times {} to {})", *range,
                                   where, all.front().name, all.back().name));
    }
  }
  if (latestTime) selected = {selected.back()};
  return selected;
}

}  // namespace sph::postProcess
