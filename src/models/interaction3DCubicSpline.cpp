// The 3D cubicSpline instantiations of the interaction loop (one file per dimension and kernel,
// so that they compile in parallel).
#include "models/ratesTable.h"

namespace sph {

template RatesFunction<3> selectRatesFor<3, CubicSpline<3>>(const ModelSettings&);

}  // namespace sph
