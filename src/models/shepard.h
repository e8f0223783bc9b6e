#pragma once
// Shepard (zeroth-order) density filter, applied to fluid particles every N steps:
//   rho_i = sum_j m_j W_ij / sum_j (m_j / rho_j) W_ij   (self term included).
#include <vector>

#include "core/vector.h"
#include "kernels/kernels.h"
#include "models/modelSettings.h"
#include "neighbours/cellList.h"
#include "particles/particleSet.h"

namespace sph {

template <int Dim, typename Kernel>
void shepardFilter(const ParticleSet<Dim>& p, const CellList<Dim>& cells, double h,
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
    double numerator = 0.0, denominator = 0.0;
    cells.forEachCandidate(i, [&](std::uint32_t j, const Vec<Dim>& shift) {
      const double r2 = (p.position[i] - (p.position[j] + shift)).squaredNorm();
      if (r2 >= kernel.support2) return;
      const double w = kernel.W(std::sqrt(r2));
      numerator += p.mass[j] * w;
      denominator += p.mass[j] / p.density[j] * w;
    });
    filtered[i] = numerator / denominator;
  }
}

template <int Dim>
using ShepardFunction = void (*)(const ParticleSet<Dim>&, const CellList<Dim>&, double,
                                 std::vector<double>&);

template <int Dim>
ShepardFunction<Dim> selectShepard(const ModelSettings& s) {
  return s.kernel == KernelType::wendlandC2 ? &shepardFilter<Dim, WendlandC2<Dim>>
                                            : &shepardFilter<Dim, CubicSpline<Dim>>;
}

}  // namespace sph
