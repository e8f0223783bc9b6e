#pragma once
// system/decomposeParDict: into how many subdomains decomposePar splits a case, and how
// (doc/parallel.md section 1).
#include <array>
#include <filesystem>

namespace sph::parallel {

enum class DecompositionMethod {
  simple,  // n_x x n_y x n_z boxes of equal particle counts (simpleCoeffs.n)
  rcb,     // recursive coordinate bisection by Zoltan (rcbCoeffs), MPI builds only
};

constexpr int maxSubdomains = 65536;

struct DecomposeSettings {
  int subdomains = 1;  // numberOfSubdomains
  DecompositionMethod method = DecompositionMethod::simple;
  std::array<int, 3> n{1, 1, 1};  // simpleCoeffs.n: subdomains along x, y, z
  // <method>Coeffs.balance: the particles whose counts the boxes equal: the fluid ones (the work
  // of a step follows the water), or all.
  bool balanceFluid = true;
  // rebalance (sphFoam -parallel): new boxes by RCB (method: rcb | none) once the most loaded
  // rank holds more than `imbalance` times the mean load (the balance's particles); 0: none.
  double rebalanceImbalance = 1.1;

  // Zoltan's RCB tolerance (heaviest part over the mean): half the rebalancing threshold's
  // allowance, so that a fresh partition is well inside it (1.05 for the default 1.1).
  double rcbTolerance() const { return 1.0 + 0.5 * ((rebalanceImbalance > 0 ? rebalanceImbalance : 1.1) - 1.0); }
};

// The weight of a particle of that kind in the balance (1 or 0; every particle 1 where the
// case has no fluid, hasFluid false).
inline double balanceWeight(const DecomposeSettings& s, int kind, bool hasFluid) {
  return !s.balanceFluid || !hasFluid || kind == 0 ? 1.0 : 0.0;
}

// Reads caseDir/system/decomposeParDict for a case of the given dimension (2: the x-z plane,
// so n's y count must be 1). Errors are InputError "<file>:<line>: <key>: <what>".
DecomposeSettings readDecomposeParDict(const std::filesystem::path& caseDir, int dimension);

}  // namespace sph::parallel
