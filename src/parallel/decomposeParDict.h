#pragma once
// system/decomposeParDict: into how many subdomains decomposePar splits a case, and how
// (doc/parallel.md section 1).
#include <array>
#include <filesystem>

namespace sph::parallel {

enum class DecompositionMethod {
  simple,  // n_x x n_y x n_z boxes of equal particle counts (simpleCoeffs.n)
};

constexpr int maxSubdomains = 65536;

struct DecomposeSettings {
  int subdomains = 1;  // numberOfSubdomains
  DecompositionMethod method = DecompositionMethod::simple;
  std::array<int, 3> n{1, 1, 1};  // simpleCoeffs.n: subdomains along x, y, z
  // simpleCoeffs.balance: the particles whose counts the boxes equal: the fluid ones (the work
  // of a step follows the water), or all.
  bool balanceFluid = true;
};

// Reads caseDir/system/decomposeParDict for a case of the given dimension (2: the x-z plane,
// so n's y count must be 1). Errors are InputError "<file>:<line>: <key>: <what>".
DecomposeSettings readDecomposeParDict(const std::filesystem::path& caseDir, int dimension);

}  // namespace sph::parallel
