#pragma once
// What one evaluation of the interaction loop produces, per particle: the rates the time
// integrators (src/integrators/) advance the particles with.
#include <cstddef>
#include <vector>

#include "core/vector.h"

namespace sph {

template <int Dim>
struct Rates {
  std::vector<Vec<Dim>> acceleration;  // dv/dt (fluid; zero for boundaries)
  std::vector<Vec<Dim>> xsph;          // XSPH velocity correction (fluid); empty if XSPH is off
  std::vector<double> densityRate;     // drho/dt
  std::vector<double> maxMu;           // max_j |h v_ij.x_ij / (r^2 + 0.01 h^2)|, for the time step

  void resize(std::size_t n, bool withXsph) {
    acceleration.resize(n);
    xsph.resize(withXsph ? n : 0);
    densityRate.resize(n);
    maxMu.resize(n);
  }
};

}  // namespace sph
