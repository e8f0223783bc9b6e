#pragma once
// Shepard (zeroth-order) density filter, applied to fluid particles every N steps:
//   rho_i = sum_j m_j W_ij / sum_j (m_j / rho_j) W_ij   (self term included).
#include <vector>

#include "core/vector.h"
#include "core/errors.h"
#include "kernels/kernels.h"
#include "kernels/withKernel.h"
#include "models/compiledModels.h"
#include "models/modelSettings.h"
#include "neighbours/neighbourList.h"
#include "particles/particleSet.h"

namespace sph {

// list must be valid for p's positions (not stale).
template <int Dim, typename Kernel>
void shepardFilter(const ParticleSet<Dim>& p, const NeighbourList<Dim>& list, double h,
                   std::vector<double>& filtered) {
  const Kernel kernel(h);
  const long n = static_cast<long>(p.size());
  filtered.resize(p.size());
#pragma omp parallel for schedule(dynamic, 256)
  for (long ii = 0; ii < n; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    if (p.kind[i] != Kind::fluid) {
      filtered[i] = p.density[i];
      continue;
    }
    const double w0 = kernel.W(0.0);  // the self term
    double numerator = p.mass[i] * w0, denominator = p.mass[i] / p.density[i] * w0;
    for (const std::uint32_t* e = list.begin(i); e != list.end(i); ++e) {
      const std::uint32_t j = NeighbourList<Dim>::index(*e);
      const double r2 = (p.position[i] - (p.position[j] + list.shift(*e))).squaredNorm();
      if (r2 >= kernel.support2) continue;
      const double w = kernel.W(std::sqrt(r2));
      numerator += p.mass[j] * w;
      denominator += p.mass[j] / p.density[j] * w;
    }
    filtered[i] = numerator / denominator;
  }
}

template <int Dim>
using ShepardFunction = void (*)(const ParticleSet<Dim>&, const NeighbourList<Dim>&, double,
                                 std::vector<double>&);

template <int Dim>
ShepardFunction<Dim> selectShepard(const ModelSettings& s) {
  if constexpr (!compiled::shepard) {
    if (s.shepard) {
      throw InputError(
          "this build was compiled without shepard (a model-removed benchmark build); switch it "
          "off in system/sphSchemes");
    }
    return nullptr;
  }
  return withKernelType<Dim>(s.kernel, []<typename Kernel>() -> ShepardFunction<Dim> {
    return &shepardFilter<Dim, Kernel>;
  });
}

}  // namespace sph
