// Verlet neighbour lists: every interacting pair is listed (none of boundary-boundary), lists
// are sorted by neighbour id, and the list stays complete until it reports itself stale.
#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "neighbours/neighbourList.h"

namespace sph {
namespace {

struct Cloud {
  std::vector<Vec<2>> x;
  std::vector<std::int64_t> id;
  std::vector<Kind> kind;
};

Cloud randomCloud(const Domain<2>& domain, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(domain.min[0], domain.max[0]), uz(domain.min[1], domain.max[1]);
  Cloud c;
  std::vector<std::int64_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<std::int64_t>(i);
  std::shuffle(ids.begin(), ids.end(), rng);  // memory order unrelated to id order
  for (std::size_t i = 0; i < n; ++i) {
    c.x.emplace_back(ux(rng), uz(rng));
    c.id.push_back(ids[i]);
    c.kind.push_back(i % 4 == 0 ? Kind::fixedBoundary : Kind::fluid);
  }
  return c;
}

// Pairs (i, j) within the support, by brute force (minimum image on periodic axes).
std::set<std::pair<std::size_t, std::size_t>> bruteForce(const Cloud& c, const Domain<2>& d,
                                                         double support) {
  std::set<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < c.x.size(); ++i)
    for (std::size_t j = 0; j < c.x.size(); ++j) {
      if (i == j || (c.kind[i] != Kind::fluid && c.kind[j] != Kind::fluid)) continue;
      Vec<2> r = c.x[i] - c.x[j];
      for (int a = 0; a < 2; ++a) {
        if (d.periodic[a]) r[a] -= d.length()[a] * std::round(r[a] / d.length()[a]);
      }
      if (r.squaredNorm() < support * support) pairs.insert({i, j});
    }
  return pairs;
}

std::set<std::pair<std::size_t, std::size_t>> listed(const Cloud& c, const NeighbourList<2>& list,
                                                     double support) {
  std::set<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    std::int64_t previousId = -1;
    for (const std::uint32_t* e = list.begin(i); e != list.end(i); ++e) {
      const std::uint32_t j = NeighbourList<2>::index(*e);
      EXPECT_GT(c.id[j], previousId) << "list of particle " << i << " not sorted by id";
      previousId = c.id[j];
      EXPECT_FALSE(c.kind[i] != Kind::fluid && c.kind[j] != Kind::fluid) << "boundary pair listed";
      EXPECT_EQ(NeighbourList<2>::isBoundary(*e), c.kind[j] != Kind::fluid)
          << "boundary flag of neighbour " << j << " of particle " << i;
      if ((c.x[i] - (c.x[j] + list.shift(*e))).squaredNorm() < support * support) pairs.insert({i, j});
    }
  }
  return pairs;
}

void checkDomain(Domain<2> domain, unsigned seed) {
  const double support = 0.1, skin = 0.02;
  Cloud c = randomCloud(domain, 600, seed);
  NeighbourList<2> list(domain, support, skin);
  EXPECT_TRUE(list.stale(c.x)) << "a list never built is stale";
  list.build(c.x, c.id, c.kind);
  EXPECT_FALSE(list.stale(c.x));
  EXPECT_EQ(listed(c, list, support), bruteForce(c, domain, support));

  // Moves of less than half the skin: not stale, and still every pair within the support.
  std::mt19937 rng(seed + 1);
  std::uniform_real_distribution<double> jiggle(-0.35 * skin, 0.35 * skin);
  for (auto& p : c.x) p += Vec<2>(jiggle(rng), jiggle(rng)) * (1.0 / std::sqrt(2.0));
  // (Left unwrapped: the solver wraps after a step, which makes the list stale and rebuilt.)
  EXPECT_FALSE(list.stale(c.x));
  EXPECT_EQ(listed(c, list, support), bruteForce(c, domain, support));

  // One particle moved by more than half the skin from where the list was built: stale.
  c.x[7] += Vec<2>(skin, 0.0);
  EXPECT_TRUE(list.stale(c.x));
}

TEST(NeighbourList, CompleteAndSortedByIdInABox) {
  Domain<2> d;
  d.max = Vec<2>(1.0, 0.6);
  checkDomain(d, 3);
}

TEST(NeighbourList, CompleteAcrossAPeriodicAxis) {
  Domain<2> d;
  d.max = Vec<2>(1.0, 0.6);
  d.periodic = {true, false};
  checkDomain(d, 11);
}

}  // namespace
}  // namespace sph
