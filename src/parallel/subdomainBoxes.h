#pragma once
// The subdomains of a decomposed case as boxes that tile its domain, and who owns a point
// (doc/parallel.md section 1). Every processor<N> file carries all the boxes, so that each
// rank knows where every particle belongs.
#include <array>
#include <vector>

#include "io/particleFile.h"

namespace sph::parallel {

using Box = std::array<double, 6>;  // min x, y, z, max x, y, z

class SubdomainBoxes {
 public:
  explicit SubdomainBoxes(std::vector<Box> boxes);

  // method simple: n[0] slabs along x of equal particle counts, each cut into n[1] along y and
  // each of those into n[2] along z (the order of OpenFOAM's simple method); subdomain
  // (i_x n_y + i_y) n_z + i_z. A cut lies halfway between two distinct particle coordinates,
  // the pair nearest the equal split, so no particle of a lattice sits on one. The outer sides
  // are the domain's bounds.
  static SubdomainBoxes simple(const std::vector<io::Vec3>& position, const std::array<int, 3>& n,
                               const io::Vec3& domainMin, const io::Vec3& domainMax);

  std::size_t size() const { return boxes_.size(); }
  const std::vector<Box>& boxes() const { return boxes_; }
  // The outer bounds of all the boxes (the domain's, as decomposed).
  const io::Vec3& outerMin() const { return lo_; }
  const io::Vec3& outerMax() const { return hi_; }

  // The subdomain that owns x: the first box with min <= x < max along every axis, a side on
  // the boxes' outer bound counting as unbounded (a particle that left the domain still has
  // an owner until the solver removes it).
  int owner(const io::Vec3& x) const;

  // Periodic axes (x, y, z) of the case: their period is the boxes' outer extent, and distance()
  // counts across the seam (a particle near the max is near a box at the min).
  void setPeriodic(const std::array<bool, 3>& periodic) { periodic_ = periodic; }

  // How far x is from box b (0 inside; its outer sides unbounded, as for owner(), except on a
  // periodic axis: there the nearest image's distance).
  double distance(std::size_t b, const io::Vec3& x) const;

  // The halo each other subdomain needs from subdomain self: for every b != self, the indices
  // (in order) of the positions within radius of b's box; none for self.
  std::vector<std::vector<std::size_t>> haloFor(int self, const std::vector<io::Vec3>& position,
                                                double radius) const;

 private:
  std::vector<Box> boxes_;
  io::Vec3 lo_, hi_;  // the outer bounds of all boxes
  std::array<bool, 3> periodic_{};
};

}  // namespace sph::parallel
