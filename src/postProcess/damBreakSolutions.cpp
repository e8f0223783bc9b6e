#include "postProcess/damBreakSolutions.h"

#include <cmath>

#include "core/errors.h"

namespace sph::postProcess {

StokerState stoker(double h0, double h1, double g) {
  if (!(h1 > 0.0 && h1 < h0 && g > 0.0)) {
    throw InputError("Stoker's solution needs 0 < h1 < h0 and g > 0");
  }
  // The rarefaction's u2 falls and the bore's u2 rises with h2: one root in (h1, h0).
  const auto mismatch = [&](double h2) {
    const double uRarefaction = 2.0 * (std::sqrt(g * h0) - std::sqrt(g * h2));
    const double uBore = (h2 - h1) * std::sqrt(g * (h2 + h1) / (2.0 * h1 * h2));
    return uRarefaction - uBore;
  };
  double lo = h1, hi = h0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * h0; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mismatch(mid) > 0.0 ? lo : hi) = mid;
  }
  StokerState s;
  s.h2 = 0.5 * (lo + hi);
  s.u2 = 2.0 * (std::sqrt(g * h0) - std::sqrt(g * s.h2));
  s.boreSpeed = s.u2 * s.h2 / (s.h2 - h1);
  return s;
}

double ritterFrontSpeed(double h0, double g) {
  return 2.0 * std::sqrt(g * h0);
}

}  // namespace sph::postProcess
