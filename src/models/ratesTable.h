#pragma once
// The definition of selectRatesFor: the table of the interaction loop's specialisations for one
// dimension and kernel, one for every combination of the on/off models this build compiles
// (models/compiledModels.h). Included only by the interaction<Dim>D<Kernel>.cpp files that
// instantiate it, so that no other file compiles the loop.
#include "models/compiledModels.h"
#include "models/interaction.h"

namespace sph {

template <int Dim, typename Kernel>
RatesFunction<Dim> selectRatesFor(const ModelSettings& s) {
  static const auto table = compiled::combinationTable<RatesFunction<Dim>>(
      []<ViscosityModel Viscosity, XsphMode Xsph, DensityDiffusion Diffusion>() {
        return &computeRates<Dim, Kernel, Viscosity, Xsph, Diffusion>;
      });
  return compiled::selectCombination(table, s);
}

}  // namespace sph
