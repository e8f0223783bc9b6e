// The boxes of decomposePar's simple method: equal particle counts, cuts between lattice
// planes, every point owned by the one box that holds it (doc/parallel.md section 1).
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "parallel/subdomainBoxes.h"

namespace sph::parallel {
namespace {

// A 2D lattice of nx x nz particles at spacing dx from the origin, in the x-z plane.
std::vector<io::Vec3> lattice2D(int nx, int nz, double dx) {
  std::vector<io::Vec3> points;
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < nz; ++k) points.push_back({i * dx, 0.0, k * dx});
  return points;
}

std::vector<std::size_t> counts(const SubdomainBoxes& boxes, const std::vector<io::Vec3>& points) {
  std::vector<std::size_t> n(boxes.size());
  for (const io::Vec3& x : points) ++n[static_cast<std::size_t>(boxes.owner(x))];
  return n;
}

TEST(SubdomainBoxes, SimpleSplitsALatticeIntoEqualCountsWithCutsBetweenItsPlanes) {
  const double dx = 0.01;
  const auto points = lattice2D(40, 10, dx);
  const SubdomainBoxes boxes = SubdomainBoxes::simple(points, {4, 1, 2}, {-0.05, 0.0, -0.05},
                                                      {0.5, 0.0, 0.2});
  ASSERT_EQ(boxes.size(), 8u);
  EXPECT_EQ(counts(boxes, points), std::vector<std::size_t>(8, 50));
  // Subdomain (i_x n_y + i_y) n_z + i_z: x slabs of 10 columns, z split at 5 rows; the cuts
  // halfway between lattice planes, the outer sides on the domain.
  for (int ix = 0; ix < 4; ++ix)
    for (int iz = 0; iz < 2; ++iz) {
      const Box& b = boxes.boxes()[static_cast<std::size_t>(ix * 2 + iz)];
      EXPECT_NEAR(b[0], ix == 0 ? -0.05 : (10 * ix - 0.5) * dx, 1e-15);
      EXPECT_NEAR(b[3], ix == 3 ? 0.5 : (10 * ix + 9.5) * dx, 1e-15);
      EXPECT_NEAR(b[2], iz == 0 ? -0.05 : 4.5 * dx, 1e-15);
      EXPECT_NEAR(b[5], iz == 1 ? 0.2 : 4.5 * dx, 1e-15);
      EXPECT_EQ(b[1], 0.0);
      EXPECT_EQ(b[4], 0.0);
    }
}

TEST(SubdomainBoxes, UnevenCountsCutAtTheNearestPlane) {
  // 7 columns into 2: the split of 3.5 columns goes between columns 3 and 4 or 4 and 5; the
  // cut before the column holding the middle particle, the nearer of the two.
  const double dx = 0.01;
  const auto points = lattice2D(7, 3, dx);
  const SubdomainBoxes boxes = SubdomainBoxes::simple(points, {2, 1, 1}, {0, 0, 0}, {0.1, 0, 0.1});
  const auto n = counts(boxes, points);
  EXPECT_EQ(n[0] + n[1], 21u);
  EXPECT_EQ(std::max(n[0], n[1]) - std::min(n[0], n[1]), 3u);
}

TEST(SubdomainBoxes, EveryPointHasOneOwnerOutsideTheDomainToo) {
  const auto points = lattice2D(10, 10, 0.1);
  const SubdomainBoxes boxes = SubdomainBoxes::simple(points, {2, 1, 2}, {0, 0, 0}, {1, 0, 1});
  // Beyond the domain's sides the outer boxes own what is there; on a cut, the upper side.
  EXPECT_EQ(boxes.owner({-5.0, 0.0, -5.0}), 0);
  EXPECT_EQ(boxes.owner({5.0, 0.0, 5.0}), 3);
  EXPECT_EQ(boxes.owner({-5.0, 0.0, 5.0}), 1);
  EXPECT_EQ(boxes.owner({0.45, 0.0, 0.2}), 2);
  EXPECT_EQ(boxes.owner({0.4499, 0.0, 0.2}), 0);
}

TEST(SubdomainBoxes, MoreSubdomainsThanDistinctPlanesLeavesSomeEmpty) {
  // Two columns of particles into 4 slabs: no cut can split a column, so two slabs are empty
  // and the boxes still tile the domain.
  const auto points = lattice2D(2, 5, 0.1);
  const SubdomainBoxes boxes = SubdomainBoxes::simple(points, {4, 1, 1}, {-1, 0, -1}, {1, 0, 1});
  auto n = counts(boxes, points);
  std::sort(n.begin(), n.end());
  EXPECT_EQ(n, (std::vector<std::size_t>{0, 0, 5, 5}));
  for (std::size_t b = 1; b < boxes.size(); ++b) EXPECT_EQ(boxes.boxes()[b][0], boxes.boxes()[b - 1][3]);
  // With no particle at all: equal widths.
  const SubdomainBoxes empty = SubdomainBoxes::simple({}, {2, 1, 1}, {0, 0, 0}, {1, 0, 1});
  EXPECT_EQ(empty.boxes()[0][3], 0.5);
}

}  // namespace
}  // namespace sph::parallel
