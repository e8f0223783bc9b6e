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

// The choices of each on/off model of the interaction loop that this build compiles: the loop
// is a specialisation for every combination (3 x 3 x 3 per dimension and kernel in a full build).
using Viscosities = std::conditional_t<
    artificialViscosity,
    ValueList<ViscosityModel::artificial, ViscosityModel::laminar, ViscosityModel::none>,
    ValueList<ViscosityModel::laminar, ViscosityModel::none>>;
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
bool contains(ValueList<First, Rest...>, decltype(First) value) {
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

// One compiled combination of the models and its function.
template <typename Function>
struct Combination {
  ViscosityModel viscosity;
  XsphMode xsph;
  DensityDiffusion diffusion;
  Function function;
};

inline constexpr std::size_t combinations =
    Viscosities::size * XsphModes::size * DensityDiffusions::size;

// The table of every compiled combination: make.template operator()<Viscosity, Xsph,
// Diffusion>() gives the function of each.
template <typename Function, class Make>
std::array<Combination<Function>, combinations> combinationTable(Make&& make) {
  std::array<Combination<Function>, combinations> table{};
  std::size_t k = 0;
  forEachValue(Viscosities{}, [&]<ViscosityModel V>() {
    forEachValue(XsphModes{}, [&]<XsphMode X>() {
      forEachValue(DensityDiffusions{}, [&]<DensityDiffusion D>() {
        table[k++] = {V, X, D, make.template operator()<V, X, D>()};
      });
    });
  });
  return table;
}

// The function of the table for the models of s, chosen once per run.
template <typename Function>
Function selectCombination(const std::array<Combination<Function>, combinations>& table,
                           const ModelSettings& s) {
  requireCompiled(s);
  for (const Combination<Function>& c : table) {
    if (c.viscosity == s.viscosity && c.xsph == s.xsph && c.diffusion == s.densityDiffusion) {
      return c.function;
    }
  }
  throw std::logic_error("the table of compiled model combinations is incomplete");
}

}  // namespace sph::compiled
