#pragma once
// The kernel that post-processing interpolates with: the run's own (system/sphSchemes), so that
// probes, gauges and the free surface see the water as the solver does; the kernel objects are
// the solver's (kernels/kernels.h), made by kernels/withKernel.h.
#include <filesystem>

#include "kernels/kernels.h"
#include "models/modelSettings.h"

namespace sph::postProcess {

struct SphInterpolation {
  KernelType kernel = KernelType::cubicSpline;
  double hdx = defaultHdx;  // h = hdx dx
};

// system/sphSchemes of the case (kernel, hdx) if it exists, else the cubic spline, hdx = 1.3.
SphInterpolation readInterpolation(const std::filesystem::path& caseDir);

}  // namespace sph::postProcess
