// The 2D cubicSpline instantiations of the interaction loop (one file per dimension and kernel,
// so that they compile in parallel).
#include "models/ratesTable.h"

namespace sph {

template RatesFunction<2> selectRatesFor<2, CubicSpline<2>>(const ModelSettings&);

}  // namespace sph
