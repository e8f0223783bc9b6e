#pragma once
// Which optional models this build contains, and the one table from a dictionary's model
// choices (system/sphSchemes) to the compiled specialisation of the interaction loop.
//
// Every build has all the models, except the benchmark's model-removed builds (CMake option
// SPHFOAM_BENCH_MODELS_REMOVED), which compile sphBench once without each model to show that a
// model switched off at run time costs as little as a model that was never written
// (doc/benchmark.md).
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/errors.h"
#include "models/modelSettings.h"

namespace sph::compiled {

#ifdef SPHFOAM_REMOVE_ARTIFICIAL_VISCOSITY
inline constexpr bool artificialViscosity = false;
#else
inline constexpr bool artificialViscosity = true;
#endif

#ifdef SPHFOAM_REMOVE_XSPH
inline constexpr bool xsph = false;
#else
inline constexpr bool xsph = true;
#endif

#ifdef SPHFOAM_REMOVE_SHEPARD
inline constexpr bool shepard = false;
#else
inline constexpr bool shepard = true;
#endif

// The name of the model this build lacks, "" in a full build.
inline constexpr const char* removedModel = !artificialViscosity ? "artificialViscosity"
                                            : !xsph              ? "xsph"
                                            : !shepard           ? "shepard"
                                                                 : "";

template <auto... Values>
struct ValueList {
  static constexpr std::size_t size = sizeof...(Values);
};

// The choices of each on/off model of the interaction loop that this build compiles (the
// specialisations and the generic loop: below).
using Viscosities = std::conditional_t<
    artificialViscosity,
    ValueList<ViscosityModel::artificial, ViscosityModel::laminar, ViscosityModel::none,
              ViscosityModel::riemann>,
    ValueList<ViscosityModel::laminar, ViscosityModel::none, ViscosityModel::riemann>>;
using XsphModes = std::conditional_t<xsph, ValueList<XsphMode::fluid, XsphMode::all, XsphMode::off>,
                                     ValueList<XsphMode::off>>;
using DensityDiffusions = ValueList<DensityDiffusion::molteniColagrossi,
                                    DensityDiffusion::fourtakas, DensityDiffusion::none>;

// Calls visit.template operator()<Value>() for each value of the list, in order.
template <auto... Values, class Visitor>
void forEachValue(ValueList<Values...>, Visitor&& visit) {
  (visit.template operator()<Values>(), ...);
}

template <auto First, auto... Rest>
constexpr bool contains(ValueList<First, Rest...>, decltype(First) value) {
  return value == First || ((value == Rest) || ...);
}

// Throws, for models this build was compiled without, the error that names the model to switch
// off. Inline, so that it is this translation unit's build that decides: the benchmark's
// model-removed builds link the full library.
inline void requireCompiled(const ModelSettings& s) {
  if (!contains(Viscosities{}, s.viscosity) || !contains(XsphModes{}, s.xsph) ||
      !contains(DensityDiffusions{}, s.densityDiffusion)) {
    throw InputError(std::string("this build was compiled without ") + removedModel +
                     " (a model-removed benchmark build); switch it off in system/sphSchemes");
  }
}

// The models of the interaction loop, fixed at compile time: the loop's tests of them are
// constants, so a specialisation holds no branch on a model (doc/design.md section 2.4).
template <ViscosityModel V, XsphMode X, DensityDiffusion D>
struct FixedModels {
  static constexpr ViscosityModel viscosity = V;
  static constexpr XsphMode xsph = X;
  static constexpr DensityDiffusion diffusion = D;
};

// The same models chosen at run time: the generic loop, one for every combination that is not
// specialised (its tests of the models are branches per pair, of the same arithmetic).
struct RuntimeModels {
  ViscosityModel viscosity = ViscosityModel::artificial;
  XsphMode xsph = XsphMode::fluid;
  DensityDiffusion diffusion = DensityDiffusion::none;
};

inline RuntimeModels runtimeModels(const ModelSettings& s) {
  return {s.viscosity, s.xsph, s.densityDiffusion};
}

template <typename... Models>
struct ModelsList {};

// The specialised combinations: those the tutorials, their studies and the benchmark's rows
// select (the seed's; damBreak3D's; the deltaSPH setting's, XSPH off; poiseuille2D's laminar flow;
// the benchmark's "xsph off" and "viscosity off"), and only those this build compiles (the
// model-removed benchmark builds lack some). Every other combination runs the generic loop,
// with the same results to the bit (tests/unit/interactionTest.cpp); a scene that needs the
// speed of another combination adds it here.
template <typename Models>
inline constexpr bool compiledIn = contains(Viscosities{}, Models::viscosity) &&
                                   contains(XsphModes{}, Models::xsph) &&
                                   contains(DensityDiffusions{}, Models::diffusion);

using Specialised = ModelsList<
    FixedModels<ViscosityModel::artificial, XsphMode::fluid, DensityDiffusion::none>,
    FixedModels<ViscosityModel::artificial, XsphMode::fluid, DensityDiffusion::fourtakas>,
    FixedModels<ViscosityModel::artificial, XsphMode::off, DensityDiffusion::fourtakas>,
    FixedModels<ViscosityModel::laminar, XsphMode::off, DensityDiffusion::none>,
    FixedModels<ViscosityModel::artificial, XsphMode::off, DensityDiffusion::none>,
    FixedModels<ViscosityModel::none, XsphMode::fluid, DensityDiffusion::none>>;

// One specialised combination and its function.
template <typename Function>
struct Combination {
  ViscosityModel viscosity;
  XsphMode xsph;
  DensityDiffusion diffusion;
  Function function;
};

// The table of the specialised combinations this build compiles, then the generic function:
// make.template operator()<Models>() gives the function of each (RuntimeModels: the generic).
template <typename Function, class Make, typename... Models>
std::vector<Combination<Function>> combinationTable(ModelsList<Models...>, Make&& make) {
  std::vector<Combination<Function>> table;
  const auto addIfCompiled = [&]<typename M>() {
    if constexpr (compiledIn<M>) {
      table.push_back({M::viscosity, M::xsph, M::diffusion, make.template operator()<M>()});
    }
  };
  (addIfCompiled.template operator()<Models>(), ...);
  return table;
}

// The function for the models of s, chosen once per run: its specialisation, else the generic.
// boundary.penetrationBeta is the generic loop's only: the specialisations spend no operation on
// it (doc/design.md section 4.5).
template <typename Function>
Function selectCombination(const std::vector<Combination<Function>>& table, Function generic,
                           const ModelSettings& s) {
  requireCompiled(s);
  if (s.penetrationBeta > 0.0) return generic;
  for (const Combination<Function>& c : table) {
    if (c.viscosity == s.viscosity && c.xsph == s.xsph && c.diffusion == s.densityDiffusion) {
      return c.function;
    }
  }
  return generic;
}

}  // namespace sph::compiled
