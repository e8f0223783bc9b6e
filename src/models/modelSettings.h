#pragma once
// system/sphSchemes: which models are active and their coefficients. The combination is chosen
// once per run; the interaction loop is compiled for each combination, so an inactive model
// costs nothing in the loop.
#include <string>
#include <vector>

#include "core/dictionary.h"
#include "kernels/kernels.h"

namespace sph {

enum class XsphMode { off, fluid, all };  // all: boundary neighbours too, as SPHysics does

struct ModelSettings {
  KernelType kernel = KernelType::cubicSpline;
  double hdx = 1.3;  // h = hdx dx

  bool artificialViscosity = true;
  double alpha = 0.08;
  double beta = 0.0;

  XsphMode xsph = XsphMode::fluid;
  double xsphEpsilon = 0.5;

  bool shepard = false;
  int shepardInterval = 30;

  double densityMin = 0.7;  // breakdown limits, relative to rho0
  double densityMax = 1.3;

  // One line per model for the log: "kernel cubicSpline (h = 1.301 dx)", ...
  std::vector<std::string> describe(double dx) const;
};

ModelSettings readModelSettings(const Dictionary& dict);

}  // namespace sph
