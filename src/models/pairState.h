#pragma once
// The state a neighbour contributes to the pair terms, packed per particle so that one gather
// brings all of it: what the interaction loop, the moving boundaries' power and the time step
// read at the state an evaluation is taken at (current or predicted).
#include <vector>

#include "core/vector.h"
#include "models/tait.h"
#include "particles/particleSet.h"

namespace sph {

template <int Dim>
struct PairState {
  Vec<Dim> position;
  Vec<Dim> velocity;
  double density;
  double mass;
  double pressureOverRho2;  // P / rho^2
  double soundSpeed;
};

// Packs the state an evaluation is taken at (current or predicted) for the pair loop.
template <int Dim>
void packState(const std::vector<Vec<Dim>>& x, const std::vector<Vec<Dim>>& v,
               const std::vector<double>& rho, const ParticleSet<Dim>& p, const Tait& eos,
               std::vector<PairState<Dim>>& out) {
  const long n = static_cast<long>(x.size());
  out.resize(x.size());
#pragma omp parallel for schedule(static)
  for (long ii = 0; ii < n; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const double r = rho[i];
    PairState<Dim>& s = out[i];
    s.position = x[i];
    s.velocity = v[i];
    s.density = r;
    s.mass = p.mass[i];
    s.pressureOverRho2 = eos.pressure(r) / (r * r);
    s.soundSpeed = eos.soundSpeed(r);
  }
}

}  // namespace sph
