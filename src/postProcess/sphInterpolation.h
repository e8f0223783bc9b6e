#pragma once
// The kernel that post-processing interpolates with: the run's own (system/sphSchemes), so that
// probes, gauges and the free surface see the water as the solver does.
#include <filesystem>

#include "kernels/kernels.h"
#include "models/modelSettings.h"

namespace sph::postProcess {

struct SphInterpolation {
  KernelType kernel = KernelType::cubicSpline;
  double hdx = 1.3;  // h = hdx dx
};

// system/sphSchemes of the case (kernel, hdx) if it exists, else the cubic spline, hdx = 1.3.
SphInterpolation readInterpolation(const std::filesystem::path& caseDir);

// Calls visit(kernel) with the kernel of the given type and dimension (2 or 3).
template <class Visitor>
decltype(auto) withKernel(KernelType type, int dimension, double h, Visitor&& visit) {
  if (dimension == 2) {
    if (type == KernelType::wendlandC2) return visit(WendlandC2<2>(h));
    return visit(CubicSpline<2>(h));
  }
  if (type == KernelType::wendlandC2) return visit(WendlandC2<3>(h));
  return visit(CubicSpline<3>(h));
}

}  // namespace sph::postProcess
