#pragma once
// The one place a KernelType (system/sphSchemes' kernel) becomes a kernel class: the solver
// picks its compiled loops through withKernelType, post-processing interpolates with the object
// withKernel makes, so both see the water through the same kernel (doc/design.md section 4.1).
#include <utility>

#include "kernels/kernels.h"

namespace sph {

// Returns visit.template operator()<Kernel>() for the kernel class of the type in dimension Dim.
template <int Dim, class Visitor>
decltype(auto) withKernelType(KernelType type, Visitor&& visit) {
  switch (type) {
    case KernelType::wendlandC2: return visit.template operator()<WendlandC2<Dim>>();
    case KernelType::cubicSpline: break;
  }
  return visit.template operator()<CubicSpline<Dim>>();
}

// Returns visit(kernel) with the kernel of the type, dimension (2, else 3) and smoothing length h.
template <class Visitor>
decltype(auto) withKernel(KernelType type, int dimension, double h, Visitor&& visit) {
  const auto make = [&]<class Kernel>() -> decltype(auto) { return visit(Kernel(h)); };
  if (dimension == 2) return withKernelType<2>(type, make);
  return withKernelType<3>(type, make);
}

}  // namespace sph
