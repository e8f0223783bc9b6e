#include "postProcess/frontTracking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <unordered_map>

namespace sph::postProcess {

namespace {

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace

std::vector<int> fluidBodies(const io::ParticleFileData& p, double linkLength) {
  const std::size_t n = p.size();
  std::vector<std::size_t> fluid;
  for (std::size_t i = 0; i < n; ++i) {
    if (p.kind[i] == 0) fluid.push_back(i);
  }
  // Hash fluid particles into cells of the link length; links only join adjacent cells.
  auto cellOf = [&](std::size_t i) {
    std::array<long, 3> c;
    for (int a = 0; a < 3; ++a) c[a] = static_cast<long>(std::floor(p.position[i][a] / linkLength));
    return c;
  };
  std::map<std::array<long, 3>, std::vector<std::size_t>> cells;
  for (std::size_t k = 0; k < fluid.size(); ++k) cells[cellOf(fluid[k])].push_back(k);
  UnionFind sets(fluid.size());
  const double link2 = linkLength * linkLength;
  for (const auto& [c, members] : cells) {
    for (long dz = -1; dz <= 1; ++dz)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
          auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end()) continue;
          for (std::size_t a : members) {
            for (std::size_t b : it->second) {
              if (b <= a) continue;
              double d2 = 0.0;
              for (int ax = 0; ax < 3; ++ax) {
                const double d = p.position[fluid[a]][ax] - p.position[fluid[b]][ax];
                d2 += d * d;
              }
              if (d2 < link2) sets.join(a, b);
            }
          }
        }
  }
  // Number the bodies by size, largest first (ties: smallest root first).
  std::unordered_map<std::size_t, std::size_t> size;
  for (std::size_t k = 0; k < fluid.size(); ++k) ++size[sets.find(k)];
  std::vector<std::pair<std::size_t, std::size_t>> bySize(size.begin(), size.end());
  std::sort(bySize.begin(), bySize.end(), [](auto a, auto b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  std::unordered_map<std::size_t, int> label;
  for (std::size_t r = 0; r < bySize.size(); ++r) label[bySize[r].first] = static_cast<int>(r);
  std::vector<int> body(n, -1);
  for (std::size_t k = 0; k < fluid.size(); ++k) body[fluid[k]] = label[sets.find(k)];
  return body;
}

FrontResult trackFront(const io::ParticleFileData& p, const FrontSettings& s) {
  const double link = s.linkLength > 0.0 ? s.linkLength : 1.5 * p.dx;
  const double width = s.columnWidth > 0.0 ? s.columnWidth : 2.0 * p.dx;
  const std::vector<int> body = fluidBodies(p, link);

  FrontResult result;
  std::vector<std::size_t> bodySize;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (body[i] < 0) continue;
    ++result.fluid;
    const auto b = static_cast<std::size_t>(body[i]);
    if (b >= bodySize.size()) bodySize.resize(b + 1, 0);
    ++bodySize[b];
  }
  const double minSize = s.minBodyFraction * static_cast<double>(result.fluid);
  result.mainBody = bodySize.empty() ? 0 : bodySize[0];

  const double nan = std::numeric_limits<double>::quiet_NaN();
  result.bore = nan;
  double front = -std::numeric_limits<double>::infinity();
  std::map<long, std::pair<double, double>> columns;  // column -> (top z, furthest distance)
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (body[i] < 0) continue;
    const auto b = static_cast<std::size_t>(body[i]);
    const double distance = s.sign * (p.position[i][static_cast<std::size_t>(s.axis)] - s.origin);
    if (b == 0 || static_cast<double>(bodySize[b]) >= minSize) front = std::max(front, distance);
    if (b != 0) continue;
    const double z = p.position[i][2];
    const long c = static_cast<long>(std::floor(distance / width));
    auto [it, inserted] = columns.try_emplace(c, z, distance);
    if (!inserted) {
      it->second.first = std::max(it->second.first, z);
      it->second.second = std::max(it->second.second, distance);
    }
  }
  result.front = result.mainBody ? front + 0.5 * p.dx : nan;
  for (auto it = columns.rbegin(); it != columns.rend(); ++it) {
    if (it->second.first - s.bedLevel > s.threshold) {
      result.bore = it->second.second;
      break;
    }
  }
  return result;
}

}  // namespace sph::postProcess
