// Unit tests of the cell-linked list (src/neighbours/cellList.h): the pairs within the support
// found through forEachCandidate are exactly those of a brute-force all-pairs search (minimum
// image on periodic axes), candidates come cell by cell in id order, and the neighbour lists do
// not depend on the particles' memory order; the point queries of post-processing
// (forEachNeighbour, around, forEachInBox) find exactly what a brute force finds.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <utility>
#include <vector>

#include "core/domain.h"
#include "core/errors.h"
#include "core/vector.h"
#include "neighbours/cellList.h"

namespace {

using sph::CellList;
using sph::Domain;
using sph::Vec;

// Plain uniform deviates in [0, 1) from a 64-bit LCG (reproducible on every standard library).
struct Random {
  std::uint64_t state;
  std::uint64_t next() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state;
  }
  double operator()() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

template <int Dim>
struct Case {
  Domain<Dim> domain;
  double support = 0.0;
  std::vector<Vec<Dim>> position;
  std::vector<std::int64_t> id;
};

// n particles: on a periodic axis inside [min, max) (as Domain::wrap leaves them), on a
// non-periodic one spread over the domain widened by `overhang` on both sides, so that some lie
// outside and are clamped into the border cells. Ids are distinct, non-contiguous and in an
// order unrelated to the memory order.
template <int Dim>
Case<Dim> makeCase(const Domain<Dim>& domain, double support, int n, double overhang,
                   std::uint64_t seed) {
  Case<Dim> c;
  c.domain = domain;
  c.support = support;
  Random random{seed};
  for (int k = 0; k < n; ++k) {
    Vec<Dim> p;
    for (int a = 0; a < Dim; ++a) {
      const double lo = domain.periodic[a] ? domain.min[a] : domain.min[a] - overhang;
      const double hi = domain.periodic[a] ? domain.max[a] : domain.max[a] + overhang;
      p[a] = lo + (hi - lo) * random();
    }
    c.position.push_back(p);
    c.id.push_back(1000 + 7 * static_cast<std::int64_t>(k));
  }
  // Fisher-Yates with our own generator, so that id order differs from memory order.
  for (std::size_t k = c.id.size() - 1; k > 0; --k)
    std::swap(c.id[k], c.id[random.next() % (k + 1)]);
  return c;
}

// x_i - (x_j + shift), written exactly as a pair loop would compute it.
template <int Dim>
Vec<Dim> separation(const Vec<Dim>& xi, const Vec<Dim>& xj, const Vec<Dim>& shift) {
  return xi - (xj + shift);
}

// A neighbour of particle i: its id and the image shift applied to its position.
template <int Dim>
struct Neighbour {
  std::int64_t id;
  Vec<Dim> shift;
  bool operator==(const Neighbour& o) const { return id == o.id && shift == o.shift; }
};

// Brute force over all pairs and every image (shifts of -L, 0, +L on each periodic axis): the
// image at the smallest distance, kept when it lies within the support. With L > 2 * support at
// most one image of j can be within the support of i, so this is the minimum-image search.
template <int Dim>
std::vector<std::map<std::int64_t, Vec<Dim>>> bruteForce(const Case<Dim>& c) {
  const std::size_t n = c.position.size();
  std::vector<Vec<Dim>> shifts{Vec<Dim>::Zero()};
  for (int a = 0; a < Dim; ++a) {
    if (!c.domain.periodic[a]) continue;
    const double L = c.domain.max[a] - c.domain.min[a];
    std::vector<Vec<Dim>> more;
    for (const auto& s : shifts) {
      for (double sign : {-1.0, 1.0}) {
        Vec<Dim> t = s;
        t[a] += sign * L;
        more.push_back(t);
      }
    }
    shifts.insert(shifts.end(), more.begin(), more.end());
  }
  std::vector<std::map<std::int64_t, Vec<Dim>>> result(n);
  const double support2 = c.support * c.support;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      int inside = 0;
      for (const auto& s : shifts) {
        if (separation(c.position[i], c.position[j], s).squaredNorm() < support2) {
          result[i][c.id[j]] = s;
          ++inside;
        }
      }
      EXPECT_LE(inside, 1) << "more than one image within the support: the case is ill-posed";
    }
  }
  return result;
}

// Everything forEachCandidate reports for each particle, checked on the way for the documented
// structure: each candidate once, cells in contiguous runs visited once each, ids increasing
// within a cell, the particle itself among its candidates with a zero shift.
template <int Dim>
struct Search {
  std::vector<std::vector<Neighbour<Dim>>>
      candidates;  // per particle (memory index), in call order
  std::vector<std::vector<Neighbour<Dim>>> neighbours;  // the candidates within the support, j != i
};

template <int Dim>
Search<Dim> cellListSearch(const Case<Dim>& c, double minCellSize) {
  CellList<Dim> cells(c.domain, minCellSize);
  cells.build(c.position, c.id);
  const std::size_t n = c.position.size();
  EXPECT_EQ(cells.sortedParticles().size(), n);
  Search<Dim> s;
  s.candidates.resize(n);
  s.neighbours.resize(n);
  const double support2 = c.support * c.support;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::size_t> seen;
    std::vector<std::uint32_t> cellRuns;
    int self = 0;
    cells.forEachCandidate(i, [&](auto j, const Vec<Dim>& shift) {
      const std::size_t jj = static_cast<std::size_t>(j);
      EXPECT_LT(jj, n);
      if (jj >= n) return;
      const std::uint32_t cell = cells.cellOfParticle(jj);
      if (cellRuns.empty() || cellRuns.back() != cell) {
        cellRuns.push_back(cell);
      } else {
        EXPECT_LT(c.id[seen.back()], c.id[jj]) << "candidates within a cell must be ordered by id";
      }
      seen.push_back(jj);
      s.candidates[i].push_back({c.id[jj], shift});
      if (jj == i) {
        ++self;
        EXPECT_EQ(shift, Vec<Dim>::Zero());
        return;
      }
      if (separation(c.position[i], c.position[jj], shift).squaredNorm() < support2) {
        s.neighbours[i].push_back({c.id[jj], shift});
      }
    });
    EXPECT_EQ(self, 1) << "particle " << i << " must be its own candidate exactly once";
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(std::adjacent_find(seen.begin(), seen.end()), seen.end())
        << "a candidate was reported twice";
    std::sort(cellRuns.begin(), cellRuns.end());
    EXPECT_EQ(std::adjacent_find(cellRuns.begin(), cellRuns.end()), cellRuns.end())
        << "a cell was visited twice";
    EXPECT_LE(cellRuns.size(), Dim == 2 ? 9u : 27u);
  }
  return s;
}

// The full check for one case: same pairs (and same image shifts) as the brute force, and the
// same per-id candidate and neighbour sequences after shuffling the memory order.
template <int Dim>
void checkCase(const Case<Dim>& c, double minCellSize, std::uint64_t seed) {
  const auto expected = bruteForce(c);
  const auto found = cellListSearch(c, minCellSize);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < c.position.size(); ++i) {
    std::map<std::int64_t, Vec<Dim>> got;
    for (const auto& nb : found.neighbours[i]) got[nb.id] = nb.shift;
    EXPECT_EQ(got.size(), found.neighbours[i].size());
    ASSERT_EQ(got.size(), expected[i].size())
        << "particle id " << c.id[i] << " at " << c.position[i].transpose();
    for (const auto& [id, shift] : expected[i]) {
      const auto it = got.find(id);
      ASSERT_NE(it, got.end()) << "missed pair " << c.id[i] << "-" << id;
      EXPECT_EQ(it->second, shift)
          << "pair " << c.id[i] << "-" << id << " found through the wrong image";
    }
    pairs += got.size();
  }
  // The case must be non-trivial: several neighbours per particle on average.
  EXPECT_GT(pairs, 4 * c.position.size());

  // Shuffle positions and ids together: every id gets the same candidates in the same order.
  Case<Dim> shuffled = c;
  std::vector<std::size_t> perm(c.position.size());
  std::iota(perm.begin(), perm.end(), 0);
  Random random{seed};
  for (std::size_t k = perm.size() - 1; k > 0; --k)
    std::swap(perm[k], perm[random.next() % (k + 1)]);
  for (std::size_t k = 0; k < perm.size(); ++k) {
    shuffled.position[k] = c.position[perm[k]];
    shuffled.id[k] = c.id[perm[k]];
  }
  const auto again = cellListSearch(shuffled, minCellSize);
  for (std::size_t k = 0; k < perm.size(); ++k) {
    EXPECT_EQ(again.candidates[k], found.candidates[perm[k]])
        << "candidates of id " << shuffled.id[k];
    EXPECT_EQ(again.neighbours[k], found.neighbours[perm[k]])
        << "neighbours of id " << shuffled.id[k];
  }
}

TEST(CellList, MatchesBruteForce2D) {
  Domain<2> domain;
  domain.min = Vec<2>(-0.1, 0.0);
  domain.max = Vec<2>(0.93, 0.61);  // lengths not multiples of the cell size
  const double support = 0.07;
  const auto c = makeCase(domain, support, 700, 0.15, 1);
  checkCase(c, support, 11);
}

TEST(CellList, MatchesBruteForce3D) {
  Domain<3> domain;
  domain.min = Vec<3>(0.0, -0.2, 0.0);
  domain.max = Vec<3>(0.5, 0.17, 0.31);
  const double support = 0.08;
  const auto c = makeCase(domain, support, 1200, 0.1, 2);
  checkCase(c, support, 12);
}

TEST(CellList, CellsLargerThanTheSupport) {
  // A larger minCellSize (as a caller may pick for a variable h) only adds candidates.
  Domain<2> domain;
  domain.max = Vec<2>(1.0, 0.5);
  const auto c = makeCase(domain, 0.06, 600, 0.05, 3);
  checkCase(c, 0.13, 13);
}

TEST(CellList, AxisShorterThanOneCell) {
  // A thin layer (as the downstream still water): one cell across the vertical, with particles
  // above and below it clamped into that cell.
  Domain<2> domain;
  domain.max = Vec<2>(1.62, 0.018);
  const auto c = makeCase(domain, 0.013, 900, 0.01, 4);
  checkCase(c, 0.013, 14);
}

TEST(CellList, PeriodicAxis2D) {
  Domain<2> domain;
  domain.min = Vec<2>(0.0, 0.0);
  domain.max = Vec<2>(1.0, 0.4);
  domain.periodic = {true, false};
  const auto c = makeCase(domain, 0.07, 700, 0.1, 5);
  checkCase(c, 0.07, 15);
}

TEST(CellList, PeriodicAxesWithThreeCells3D) {
  // x periodic with exactly three cells (L = 0.3, support 0.099), y periodic with more, z not.
  Domain<3> domain;
  domain.min = Vec<3>(0.0, -0.25, 0.0);
  domain.max = Vec<3>(0.3, 0.25, 0.3);
  domain.periodic = {true, true, false};
  const auto c = makeCase(domain, 0.099, 900, 0.05, 6);
  checkCase(c, 0.099, 16);
}

TEST(CellList, AllPeriodic2D) {
  Domain<2> domain;
  domain.max = Vec<2>(0.5, 0.45);
  domain.periodic = {true, true};
  const auto c = makeCase(domain, 0.06, 500, 0.0, 7);
  checkCase(c, 0.06, 17);
}

// A periodic axis shorter than three supports cannot be searched through nearest images with
// cells of at least the support: it is refused with a clear error instead of missing pairs.
TEST(CellList, ShortPeriodicAxisIsRefused) {
  Domain<2> domain;
  domain.max = Vec<2>(2.5, 5.0);
  domain.periodic = {true, false};
  try {
    CellList<2> cells(domain, 1.0);
    FAIL() << "a 2.5 long periodic axis with support 1 was accepted";
  } catch (const sph::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("the periodic axis x is 2.5 m long: it must be at least three cells"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("domain.periodic in system/preProcessDict"), std::string::npos) << what;
  }
  domain.max = Vec<2>(3.0, 5.0);
  EXPECT_NO_THROW(CellList<2>(domain, 1.0));
}

// Point queries (post-processing's interface): forEachNeighbour(position, x, radius) reports
// exactly the particles (or their periodic images) closer than radius to x, each once, in the
// order of forEachCandidate(x); forEachNeighbour(position, i, radius) is the same for particle
// i with i itself left out.
template <int Dim>
void checkPointQueries(const Case<Dim>& c, double minCellSize, int points, std::uint64_t seed) {
  CellList<Dim> cells(c.domain, minCellSize);
  cells.build(c.position, c.id);
  const auto expected = bruteForce(c);
  const double radius2 = c.support * c.support;
  for (std::size_t i = 0; i < c.position.size(); ++i) {
    std::map<std::int64_t, double> got;
    cells.forEachNeighbour(c.position, i, c.support, [&](std::uint32_t j, double r2) {
      EXPECT_NE(j, i);
      EXPECT_TRUE(got.emplace(c.id[j], r2).second) << "reported twice";
    });
    ASSERT_EQ(got.size(), expected[i].size()) << "particle id " << c.id[i];
    for (const auto& [id, shift] : expected[i]) EXPECT_TRUE(got.count(id)) << id;
  }
  Random random{seed};
  for (int k = 0; k < points; ++k) {
    Vec<Dim> x;
    for (int a = 0; a < Dim; ++a) {  // some beyond a wall, to reach the border cells
      const double margin = c.domain.periodic[a] ? 0.0 : c.support;
      const double lo = c.domain.min[a] - margin, hi = c.domain.max[a] + margin;
      x[a] = lo + (hi - lo) * random();
    }
    std::vector<std::pair<std::uint32_t, double>> candidates, found;
    cells.forEachCandidate(x, [&](std::uint32_t j, const Vec<Dim>& shift) {
      const double r2 = separation(x, c.position[j], shift).squaredNorm();
      if (r2 < radius2) candidates.emplace_back(j, r2);
    });
    cells.forEachNeighbour(c.position, x, c.support,
                           [&](std::uint32_t j, double r2) { found.emplace_back(j, r2); });
    EXPECT_EQ(found, candidates) << "in the candidates' order";
    // Brute force over every image on the periodic axes (at most one is within the support).
    std::size_t within = 0;
    for (std::size_t j = 0; j < c.position.size(); ++j) {
      for (int code = 0; code < (Dim == 2 ? 9 : 27); ++code) {
        Vec<Dim> shift = Vec<Dim>::Zero();
        bool valid = true;
        for (int a = 0, digits = code; a < Dim; ++a, digits /= 3) {
          const int offset = digits % 3 - 1;
          if (offset != 0 && !c.domain.periodic[a]) valid = false;
          shift[a] = offset * (c.domain.max[a] - c.domain.min[a]);
        }
        if (valid && separation(x, c.position[j], shift).squaredNorm() < radius2) ++within;
      }
    }
    EXPECT_EQ(found.size(), within) << "at " << x.transpose();
  }
}

TEST(CellList, PointQueriesMatchBruteForce2D) {
  Domain<2> domain;
  domain.min = Vec<2>(-0.1, 0.0);
  domain.max = Vec<2>(0.93, 0.61);
  checkPointQueries(makeCase(domain, 0.07, 700, 0.05, 21), 0.07, 400, 31);
}

TEST(CellList, PointQueriesMatchBruteForcePeriodic3D) {
  Domain<3> domain;
  domain.min = Vec<3>(0.0, -0.25, 0.0);
  domain.max = Vec<3>(0.3, 0.25, 0.3);
  domain.periodic = {true, true, false};
  checkPointQueries(makeCase(domain, 0.099, 900, 0.05, 22), 0.099, 400, 32);
}

// around(): the points' own box, binned by index, with wider cells where a far point would make
// the box mostly empty; the queries stay exact.
TEST(CellList, AroundPointsAnywhere) {
  Domain<2> unit;
  unit.max = Vec<2>(1.0, 1.0);
  Case<2> c = makeCase(unit, 0.05, 300, 0.0, 23);
  c.position.push_back(Vec<2>(400.0, -250.0));  // a splash far away
  c.id.push_back(1);
  const CellList<2> cells = CellList<2>::around(c.position, c.support);
  EXPECT_LE(cells.cellCount(), 4 * c.position.size() + 64);
  const Domain<2> box = CellList<2>::boxAround(c.position);
  for (const auto& p : c.position) {
    EXPECT_TRUE(box.contains(p));
  }
  EXPECT_EQ(box.max[0], 400.0);
  EXPECT_EQ(box.min[1], -250.0);
  for (std::size_t i = 0; i < c.position.size(); ++i) {
    std::vector<std::uint32_t> found, expected;
    cells.forEachNeighbour(c.position, c.position[i], c.support,
                           [&](std::uint32_t j, double) { found.push_back(j); });
    for (std::size_t j = 0; j < c.position.size(); ++j) {
      if ((c.position[i] - c.position[j]).squaredNorm() < c.support * c.support)
        expected.push_back(static_cast<std::uint32_t>(j));
    }
    std::sort(found.begin(), found.end());
    EXPECT_EQ(found, expected) << "point " << i;
  }
  // Without ids, a cell holds its particles in index order.
  const auto& sorted = cells.sortedParticles();
  for (std::size_t k = 1; k < sorted.size(); ++k) {
    if (cells.cellOfParticle(sorted[k]) == cells.cellOfParticle(sorted[k - 1])) {
      EXPECT_LT(sorted[k - 1], sorted[k]);
    }
  }
  EXPECT_EQ(CellList<2>::around({}, 0.1).cellCount(), 1u);
}

// forEachInBox: every particle inside the box (a vertical column here, as the gauges ask for),
// each once.
TEST(CellList, BoxQueryVisitsEveryParticleInsideOnce) {
  Domain<3> domain;
  domain.max = Vec<3>(1.0, 0.5, 0.8);
  const auto c = makeCase(domain, 0.06, 1500, 0.0, 24);
  const CellList<3> cells = CellList<3>::around(c.position, c.support);
  const double inf = std::numeric_limits<double>::infinity();
  const Vec<3> lo(0.4, 0.1, -inf), hi(0.52, 0.16, inf);
  std::vector<std::uint32_t> visited;
  cells.forEachInBox(lo, hi, [&](std::uint32_t j) { visited.push_back(j); });
  std::sort(visited.begin(), visited.end());
  EXPECT_EQ(std::adjacent_find(visited.begin(), visited.end()), visited.end());
  std::size_t inside = 0;
  for (std::size_t j = 0; j < c.position.size(); ++j) {
    const Vec<3>& p = c.position[j];
    if (p[0] < lo[0] || p[0] > hi[0] || p[1] < lo[1] || p[1] > hi[1]) continue;
    ++inside;
    EXPECT_TRUE(std::binary_search(visited.begin(), visited.end(), j)) << "missed " << j;
  }
  EXPECT_GT(inside, 10u);
  EXPECT_LT(visited.size(), c.position.size() / 2) << "the box, not the whole domain";
}

}  // namespace
