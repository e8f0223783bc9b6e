#include "parallel/decomposeParDict.h"

#include <cmath>

#include <fmt/format.h>

#include "core/dictionary.h"

namespace sph::parallel {

DecomposeSettings readDecomposeParDict(const std::filesystem::path& caseDir, int dimension) {
  const Dictionary dict = Dictionary::read(caseDir / "system" / "decomposeParDict");
  dict.allowOnly({"numberOfSubdomains", "method", "simpleCoeffs", "rcbCoeffs", "rebalance"});
  DecomposeSettings s;
  s.subdomains = static_cast<int>(dict.integer("numberOfSubdomains", 1, maxSubdomains));
  const bool simple = dict.word("method", "simple", {"simple", "rcb"}) == "simple";
  s.method = simple ? DecompositionMethod::simple : DecompositionMethod::rcb;
#ifndef SPHFOAM_MPI
  if (!simple) dict.fail("method", "rcb needs the MPI build (Zoltan; doc/parallel.md section 2.1)");
#endif
  const Dictionary rebalance = dict.optionalSubDict("rebalance");
  rebalance.allowOnly({"method", "imbalance"});
  const bool rebalances = rebalance.word("method", "rcb", {"rcb", "none"}) == "rcb";
  const double imbalance = rebalance.scalar("imbalance", 1.1, Bounds::leftOpen(1.0, 100.0));
  s.rebalanceImbalance = rebalances ? imbalance : 0.0;
  const Dictionary coeffs = simple ? dict.subDict("simpleCoeffs") : dict.optionalSubDict("rcbCoeffs");
  coeffs.allowOnly(simple ? std::vector<std::string>{"n", "balance"} : std::vector<std::string>{"balance"});
  s.balanceFluid = coeffs.word("balance", "fluid", {"fluid", "particles"}) == "fluid";
  if (!simple) return s;
  const std::vector<double> n = coeffs.scalarList("n", {3}, Bounds::closed(1, maxSubdomains));
  for (int a = 0; a < 3; ++a) {
    if (n[a] != std::floor(n[a]))
      coeffs.fail("n", fmt::format("{} subdomains along {}: expected a whole number", n[a], "xyz"[a]));
    s.n[a] = static_cast<int>(n[a]);
  }
  if (dimension == 2 && s.n[1] != 1)
    coeffs.fail("n", fmt::format("the case is 2D (the x-z plane): n is [n_x, n_y, n_z] and its y "
                                 "count must be 1, not {}", s.n[1]));
  const long product = static_cast<long>(s.n[0]) * s.n[1] * s.n[2];
  if (product != s.subdomains)
    coeffs.fail("n", fmt::format("{} x {} x {} = {} subdomains, but numberOfSubdomains is {}",
                                 s.n[0], s.n[1], s.n[2], product, s.subdomains));
  return s;
}

}  // namespace sph::parallel
