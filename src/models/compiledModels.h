#pragma once
// Which optional models this build contains. Every build has all of them, except the
// benchmark's model-removed builds (CMake option SPHFOAM_BENCH_MODELS_REMOVED), which compile
// sphBench once without each model to show that a model switched off at run time costs as
// little as a model that was never written (doc/benchmark.md).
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

}  // namespace sph::compiled
