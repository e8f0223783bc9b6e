#pragma once
// The definition of selectRatesFor: every combination of the on/off models for one dimension
// and kernel. Included only by the interaction<Dim>D<Kernel>.cpp files that instantiate it.
#include "models/interaction.h"

namespace sph {

template <int Dim, typename Kernel>
RatesFunction<Dim> selectRatesFor(const ModelSettings& s) {
  auto byDiffusion = [&]<ViscosityModel Viscosity, XsphMode Xsph>() -> RatesFunction<Dim> {
    switch (s.densityDiffusion) {
      case DensityDiffusion::molteniColagrossi:
        return &computeRates<Dim, Kernel, Viscosity, Xsph, DensityDiffusion::molteniColagrossi>;
      case DensityDiffusion::fourtakas:
        return &computeRates<Dim, Kernel, Viscosity, Xsph, DensityDiffusion::fourtakas>;
      case DensityDiffusion::none: break;
    }
    return &computeRates<Dim, Kernel, Viscosity, Xsph, DensityDiffusion::none>;
  };
  auto byXsph = [&]<ViscosityModel Viscosity>() -> RatesFunction<Dim> {
    if constexpr (compiled::xsph) {
      if (s.xsph == XsphMode::fluid)
        return byDiffusion.template operator()<Viscosity, XsphMode::fluid>();
      if (s.xsph == XsphMode::all) return byDiffusion.template operator()<Viscosity, XsphMode::all>();
    }
    return byDiffusion.template operator()<Viscosity, XsphMode::off>();
  };
  if constexpr (compiled::artificialViscosity) {
    if (s.viscosity == ViscosityModel::artificial)
      return byXsph.template operator()<ViscosityModel::artificial>();
  }
  if (s.viscosity == ViscosityModel::laminar)
    return byXsph.template operator()<ViscosityModel::laminar>();
  return byXsph.template operator()<ViscosityModel::none>();
}

}  // namespace sph
