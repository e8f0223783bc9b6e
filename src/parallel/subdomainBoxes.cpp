#include "parallel/subdomainBoxes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sph::parallel {

namespace {

// m - 1 increasing cuts that split values (sorted) into m parts of counts as equal as the
// distinct values allow; with no values, m equal parts of [lo, hi].
std::vector<double> equalCountCuts(const std::vector<double>& values, int m, double lo, double hi) {
  std::vector<double> cuts;
  const std::size_t n = values.size();
  for (int part = 1; part < m; ++part) {
    double cut;
    if (n == 0) {
      cut = lo + (hi - lo) * part / m;
    } else {
      const std::size_t k = std::min(n - 1, (n * static_cast<std::size_t>(part) + m / 2) / m);
      // The values equal to values[k] occupy [first, last): cut before first or before last,
      // whichever splits nearer k; one that would leave a side empty only when both would.
      const std::size_t first = static_cast<std::size_t>(
          std::lower_bound(values.begin(), values.end(), values[k]) - values.begin());
      const std::size_t last = static_cast<std::size_t>(
          std::upper_bound(values.begin(), values.end(), values[k]) - values.begin());
      const bool firstFits = first > 0, lastFits = last < n;
      std::size_t at;
      if (firstFits && (!lastFits || k - first <= last - k)) at = first;
      else if (lastFits) at = last;
      else at = 0;  // every value is equal: all on the upper side
      cut = at == 0 ? values[0] : 0.5 * (values[at - 1] + values[at]);
    }
    cut = std::clamp(cut, lo, hi);
    if (!cuts.empty()) cut = std::max(cut, cuts.back());
    cuts.push_back(cut);
  }
  return cuts;
}

}  // namespace

SubdomainBoxes::SubdomainBoxes(std::vector<Box> boxes) : boxes_(std::move(boxes)) {
  lo_.fill(std::numeric_limits<double>::infinity());
  hi_.fill(-std::numeric_limits<double>::infinity());
  for (const Box& b : boxes_)
    for (int a = 0; a < 3; ++a) {
      lo_[a] = std::min(lo_[a], b[a]);
      hi_[a] = std::max(hi_[a], b[a + 3]);
    }
}

SubdomainBoxes SubdomainBoxes::simple(const std::vector<io::Vec3>& position,
                                      const std::array<int, 3>& n, const io::Vec3& domainMin,
                                      const io::Vec3& domainMax) {
  // Split the particles of `members` (indices into position) inside `box` along axis a into
  // n[a] boxes, recursing into the next axis; boxes come out in subdomain order.
  std::vector<Box> boxes;
  const auto split = [&](auto&& self, const std::vector<std::size_t>& members, const Box& box,
                         int a) -> void {
    if (a == 3) {
      boxes.push_back(box);
      return;
    }
    std::vector<double> values(members.size());
    for (std::size_t m = 0; m < members.size(); ++m) values[m] = position[members[m]][a];
    std::sort(values.begin(), values.end());
    const std::vector<double> cuts = equalCountCuts(values, n[a], box[a], box[a + 3]);
    std::vector<std::vector<std::size_t>> parts(static_cast<std::size_t>(n[a]));
    for (std::size_t m : members) {
      const double x = position[m][a];
      const auto part = std::upper_bound(cuts.begin(), cuts.end(), x) - cuts.begin();
      parts[static_cast<std::size_t>(part)].push_back(m);
    }
    for (int p = 0; p < n[a]; ++p) {
      Box child = box;
      if (p > 0) child[a] = cuts[static_cast<std::size_t>(p - 1)];
      if (p + 1 < n[a]) child[a + 3] = cuts[static_cast<std::size_t>(p)];
      self(self, parts[static_cast<std::size_t>(p)], child, a + 1);
    }
  };
  std::vector<std::size_t> all(position.size());
  std::iota(all.begin(), all.end(), std::size_t{0});
  split(split, all,
        Box{domainMin[0], domainMin[1], domainMin[2], domainMax[0], domainMax[1], domainMax[2]}, 0);
  return SubdomainBoxes(std::move(boxes));
}

int SubdomainBoxes::owner(const io::Vec3& x) const {
  for (std::size_t b = 0; b < boxes_.size(); ++b) {
    const Box& box = boxes_[b];
    bool inside = true;
    for (int a = 0; a < 3 && inside; ++a)
      inside = (x[a] >= box[a] || box[a] == lo_[a]) && (x[a] < box[a + 3] || box[a + 3] == hi_[a]);
    if (inside) return static_cast<int>(b);
  }
  return 0;  // not reached for boxes that tile: every point is in one
}

double SubdomainBoxes::distance(std::size_t b, const io::Vec3& x) const {
  const Box& box = boxes_[b];
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    double d;
    if (periodic_[a]) {  // the sides are real ones; the nearest of x's images
      const double period = hi_[a] - lo_[a];
      d = std::numeric_limits<double>::infinity();
      for (const double image : {x[a] - period, x[a], x[a] + period})
        d = std::min(d, std::max({0.0, box[a] - image, image - box[a + 3]}));
    } else {
      const double below = box[a] == lo_[a] ? 0.0 : box[a] - x[a];
      const double above = box[a + 3] == hi_[a] ? 0.0 : x[a] - box[a + 3];
      d = std::max({0.0, below, above});
    }
    d2 += d * d;
  }
  return std::sqrt(d2);
}

std::vector<std::vector<std::size_t>> SubdomainBoxes::haloFor(int self,
                                                              const std::vector<io::Vec3>& position,
                                                              double radius) const {
  std::vector<std::vector<std::size_t>> halo(boxes_.size());
  for (std::size_t b = 0; b < boxes_.size(); ++b) {
    if (static_cast<int>(b) == self) continue;
    for (std::size_t i = 0; i < position.size(); ++i)
      if (distance(b, position[i]) <= radius) halo[b].push_back(i);
  }
  return halo;
}

}  // namespace sph::parallel
