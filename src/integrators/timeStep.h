#pragma once
// Stable time step of Monaghan & Kos (1999), as SPHysics uses it:
//   dt = cfl min( min_i sqrt(h / |a_i|),  min_i h / (c_i + max_j |mu_ij|) ),
// and with laminar viscosity at most 0.125 h^2 / nu (Morris et al. 1997).
// min is exact in floating point, so the result does not depend on the thread count.
#include <algorithm>
#include <cmath>
#include <limits>

#include "models/pairState.h"
#include "models/rates.h"
#include "particles/particleSet.h"

namespace sph {

struct TimeStepLimits {
  double force = std::numeric_limits<double>::infinity();     // min sqrt(h/|a|) over fluid
  double acoustic = std::numeric_limits<double>::infinity();  // min h/(c + max mu)
  double viscous = std::numeric_limits<double>::infinity();   // 0.125 h^2/nu (laminar, Morris 1997)
  double stable(double cfl) const { return std::min(cfl * std::min(force, acoustic), viscous); }
};

template <int Dim>
TimeStepLimits timeStepLimits(const Rates<Dim>& rates, const std::vector<PairState<Dim>>& state,
                              const Kind* kind, double h, const std::uint8_t* counted = nullptr) {
  const std::size_t n = state.size();
  double maxAcc2 = 0.0, minAcoustic = std::numeric_limits<double>::infinity();
  const long count = static_cast<long>(n);
#pragma omp parallel for reduction(max : maxAcc2) reduction(min : minAcoustic)
  for (long ii = 0; ii < count; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    if (counted && !counted[i]) continue;  // a parallel run's halo: its own rank counts it
    if (kind[i] == Kind::fluid) maxAcc2 = std::max(maxAcc2, rates.acceleration[i].squaredNorm());
    minAcoustic = std::min(minAcoustic, h / (state[i].soundSpeed + rates.maxMu[i]));
  }
  TimeStepLimits limits;
  if (maxAcc2 > 0.0) limits.force = std::sqrt(h / std::sqrt(maxAcc2));
  limits.acoustic = minAcoustic;
  return limits;
}

// The particle that sets the step (smallest limit; ties by id, so the answer does not depend on
// memory order), for diagnostics when the step collapses; counted as in timeStepLimits.
struct StepLimiter {
  std::size_t index = 0;
  bool byForce = false;  // the force criterion, else the acoustic one
  double limit = std::numeric_limits<double>::infinity();
};

template <int Dim>
StepLimiter stepLimiter(const Rates<Dim>& rates, const std::vector<PairState<Dim>>& state,
                        const Kind* kind, const std::int64_t* id, double h,
                        const std::uint8_t* counted = nullptr) {
  StepLimiter worst;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (counted && !counted[i]) continue;
    const double a = rates.acceleration[i].norm();
    const double force = kind[i] == Kind::fluid && a > 0.0
                             ? std::sqrt(h / a)
                             : std::numeric_limits<double>::infinity();
    const double acoustic = h / (state[i].soundSpeed + rates.maxMu[i]);
    const double limit = std::min(force, acoustic);
    if (limit < worst.limit || (limit == worst.limit && id[i] < id[worst.index])) {
      worst = {i, force < acoustic, limit};
    }
  }
  return worst;
}

}  // namespace sph
