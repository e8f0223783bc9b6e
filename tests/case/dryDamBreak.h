#pragma once
// Helpers of the dry-bed dam break tests: waveFront's error.dat and front series, and Martin &
// Moyce's data of the tutorial, in the nondimensional T = t sqrt(2 g / a), Z = x / a.
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "caseRunner.h"

namespace sph::test {

inline constexpr double columnWidth = 0.146;                            // a (m)
inline const double timeScale = std::sqrt(columnWidth / (2.0 * 9.81));  // s per unit T

struct ErrorRow {
  std::string name;
  double t0 = 0.0, t1 = 0.0;
  long points = 0;
  double rms = 0.0, max = 0.0, mean = 0.0, scale = 0.0, relativeRms = 0.0;
};

// The rows of postProcessing/waveFront/<time>/error.dat (columns: name t0 t1 points rms max mean
// scale relativeRms).
inline std::vector<ErrorRow> readErrorFile(const fs::path& file) {
  std::vector<ErrorRow> rows;
  std::istringstream in(readText(file));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream values(line);
    ErrorRow r;
    values >> r.name >> r.t0 >> r.t1 >> r.points >> r.rms >> r.max >> r.mean >> r.scale >>
        r.relativeRms;
    EXPECT_FALSE(values.fail()) << "bad row in " << file << ": " << line;
    rows.push_back(r);
  }
  return rows;
}

// (t, front) of waveFront.dat, nondimensional: (T, Z).
inline std::vector<std::pair<double, double>> readFrontSeries(const fs::path& file) {
  std::vector<std::pair<double, double>> series;
  std::istringstream in(readText(file));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream values(line);
    double t = 0.0, front = 0.0;
    values >> t >> front;
    series.emplace_back(t / timeScale, front / columnWidth);
  }
  return series;
}

// The T at which the front first reaches Z (linear between written times); NaN if never.
inline double nondimensionalTimeToReach(const std::vector<std::pair<double, double>>& front,
                                        double Z) {
  for (std::size_t k = 1; k < front.size(); ++k) {
    const auto [T0, Z0] = front[k - 1];
    const auto [T1, Z1] = front[k];
    if (Z0 <= Z && Z <= Z1 && Z1 > Z0) return T0 + (Z - Z0) / (Z1 - Z0) * (T1 - T0);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// Martin & Moyce's (T, Z) (a = 2.25 in) up to t = 0.25 s, from the tutorial's data file.
inline std::vector<std::pair<double, double>> martinMoyceInWindow(double endTime = 0.25) {
  std::vector<std::pair<double, double>> points;
  std::istringstream in(
      readText(tutorialDir("dryDamBreak") / "constant" / "experiments" / "martinMoyce1952.dat"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream values(line);
    double T = 0.0, Z = 0.0;
    values >> T >> Z;
    if (T * timeScale <= endTime) points.emplace_back(T, Z);
  }
  EXPECT_EQ(points.size(), 4u) << "Martin & Moyce's points in the window";
  return points;
}

}  // namespace sph::test
