#pragma once
// Subdomain boxes by recursive coordinate bisection (RCB), computed by Zoltan (Sandia's
// partitioning library; doc/parallel.md section 1.4): for decomposePar's `method: rcb` and the
// rebalancing of sphFoam -parallel. Built only with MPI (SPHFOAM_MPI).
#include <vector>

#include "io/particleFile.h"
#include "parallel/communicator.h"
#include "parallel/subdomainBoxes.h"

namespace sph::parallel {

// `parts` boxes that split the weighted points held by every rank of world (each rank passes
// its own) into parts of equal weight, within Zoltan's tolerance `imbalanceTolerance` (the
// heaviest part over the mean), by cuts normal to an axis, each the longest of its region.
// Every rank gets the same boxes; their outer sides lie on the bounds of `outer` (the boxes'
// sides beyond the points, unbounded in owner(), as before). Part p is the subdomain (rank) p.
// An InputError if Zoltan fails.
SubdomainBoxes rcbBoxes(const Communicator& world, const std::vector<io::Vec3>& position,
                        const std::vector<double>& weight, int parts, const io::Vec3& outerMin,
                        const io::Vec3& outerMax, double imbalanceTolerance);

}  // namespace sph::parallel
