#include "postProcess/frontTracking.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <utility>

#include "core/vector.h"
#include "neighbours/cellList.h"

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
  // Links join fluid particles closer than the link length: the neighbours in a cell list.
  std::vector<Vec<3>> position;
  position.reserve(fluid.size());
  for (const std::size_t i : fluid) position.push_back(fromXyz<3>(p.position[i]));
  const CellList<3> cells = CellList<3>::around(position, linkLength);
  UnionFind sets(fluid.size());
  for (std::size_t a = 0; a < fluid.size(); ++a) {
    cells.forEachNeighbour(position, a, linkLength, [&](std::uint32_t b, double) {
      if (b > a) sets.join(a, b);
    });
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

namespace {

// The cubic B-spline (M4) in one dimension, of smoothing length h (support 2 h), integral 1. With
// h = dx it is a partition of unity on the lattice: a flat layer of n rows reads n dx exactly.
double bSpline(double r, double h) {
  const double q = std::abs(r) / h;
  if (q >= 2.0) return 0.0;
  const double w = q < 1.0 ? 1.0 - 1.5 * q * q + 0.75 * q * q * q : 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
  return w * 2.0 / (3.0 * h);
}

// The main body's depth d(s, t) = sum_j V_j w(s - s_j) [w(t - t_j) in 3D]: s the distance along
// the direction, t the other horizontal coordinate (3D only), V_j = m_j / rho_j. The members are
// sorted by s, so that a sum visits only the particles within the kernel's support.
class DepthProfile {
 public:
  struct Member {
    double s, t, volume;
  };
  DepthProfile(std::vector<Member> members, double h, bool threeD)
      : members_(std::move(members)), h_(h), threeD_(threeD) {
    std::sort(members_.begin(), members_.end(), [](const Member& a, const Member& b) {
      return a.s != b.s ? a.s < b.s : a.t < b.t;
    });
  }
  double operator()(double s, double t) const {
    auto it = std::lower_bound(members_.begin(), members_.end(), s - 2.0 * h_,
                               [](const Member& m, double v) { return m.s < v; });
    double depth = 0.0;
    for (; it != members_.end() && it->s < s + 2.0 * h_; ++it) {
      const double across = threeD_ ? bSpline(t - it->t, h_) : 1.0;
      if (across > 0.0) depth += it->volume * bSpline(s - it->s, h_) * across;
    }
    return depth;
  }
  const std::vector<Member>& members() const { return members_; }

 private:
  std::vector<Member> members_;
  double h_;
  bool threeD_;
};

// The furthest s where d(s, t) falls from above the threshold to at most it: walking upstream
// from beyond the body on samples k step (fixed in space, not tied to any particle), the first
// sample deeper than the threshold and the next one downstream bracket the crossing, which
// bisection then finds to round-off (d is continuous). NaN if the line is never that deep.
double furthestCrossing(const DepthProfile& d, double t, double threshold, double step, double sMin,
                        double sMax) {
  const long first = static_cast<long>(std::floor(sMin / step)) - 1;
  for (long k = static_cast<long>(std::ceil(sMax / step)) + 1; k > first; --k) {
    double wet = static_cast<double>(k) * step;
    if (!(d(wet, t) > threshold)) continue;
    double dry = static_cast<double>(k + 1) * step;
    for (int i = 0; i < 60 && dry - wet > 1e-12 * std::max(1.0, std::abs(wet)); ++i) {
      const double mid = 0.5 * (wet + dry);
      (d(mid, t) > threshold ? wet : dry) = mid;
    }
    return 0.5 * (wet + dry);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

// The bore is where the main body's SPH depth profile crosses the threshold, not the furthest
// column whose highest particle is above it: a particle's height is a step function of the flow
// (a column gains or loses its top particle, a jet tip crosses a column edge), so the old
// estimator jumped by up to 7.9 dx between runs that differ only in round-off; the kernel sum of
// the volumes moves continuously, by what the particles move. One level alone is still
// ill-conditioned where the breaking bore's tongue or the decaying bore's crest stands near it
// (a shelf at 0.037 or 0.042 m puts the 0.04 m crossing 3 dx apart), so the bore is the mean of
// the furthest crossings of levels spread over threshold (1 +- band): a shelf then moves it by
// its length times the fraction of the band it spans, no more (section 9.2).
FrontResult trackFront(const io::ParticleFileData& p, const FrontSettings& s) {
  const double link = s.linkLength > 0.0 ? s.linkLength : 1.5 * p.dx;
  const double h = s.smoothing > 0.0 ? s.smoothing : p.dx;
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
  const bool threeD = p.dimension == 3;
  const auto across = static_cast<std::size_t>(s.axis == 0 ? 1 : 0);
  double front = -std::numeric_limits<double>::infinity();
  std::vector<DepthProfile::Member> mainBody;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (body[i] < 0) continue;
    const auto b = static_cast<std::size_t>(body[i]);
    const double distance = s.sign * (p.position[i][static_cast<std::size_t>(s.axis)] - s.origin);
    if (b == 0 || static_cast<double>(bodySize[b]) >= minSize) front = std::max(front, distance);
    if (b != 0) continue;
    mainBody.push_back({distance, threeD ? p.position[i][across] : 0.0, p.mass[i] / p.density[i]});
  }
  result.front = result.mainBody ? front + 0.5 * p.dx : nan;
  result.bore = nan;
  if (mainBody.empty()) return result;

  const DepthProfile depth(std::move(mainBody), h, threeD);
  const auto& members = depth.members();
  const double sMin = members.front().s - 2.0 * h, sMax = members.back().s + 2.0 * h;
  std::vector<double> lines{0.0};  // 2D: one line; 3D: lines dx apart across the main body
  if (threeD) {
    double tMin = members.front().t, tMax = tMin;
    for (const auto& m : members) {
      tMin = std::min(tMin, m.t);
      tMax = std::max(tMax, m.t);
    }
    lines.clear();
    for (long k = static_cast<long>(std::floor(tMin / p.dx));
         k <= static_cast<long>(std::ceil(tMax / p.dx)); ++k)
      lines.push_back(static_cast<double>(k) * p.dx);
  }
  // The mean of the furthest crossings of levels spread evenly over the band threshold (1 +- band)
  // that the line reaches; a line that never reaches the threshold itself has no bore.
  constexpr int levels = 41;
  const double step = 0.25 * p.dx;
  for (const double t : lines) {
    if (std::isnan(furthestCrossing(depth, t, s.threshold, step, sMin, sMax))) continue;
    double sum = 0.0;
    int reached = 0;
    for (int k = 0; k < (s.band > 0.0 ? levels : 1); ++k) {
      const double level =
          s.band > 0.0 ? s.threshold * (1.0 + s.band * (2.0 * (k + 0.5) / levels - 1.0)) : s.threshold;
      const double crossing = furthestCrossing(depth, t, level, step, sMin, sMax);
      if (std::isnan(crossing)) continue;
      sum += crossing;
      ++reached;
    }
    const double crossing = sum / reached;
    if (!(crossing <= result.bore)) result.bore = crossing;
  }
  return result;
}

}  // namespace sph::postProcess
