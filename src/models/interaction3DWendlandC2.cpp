// The 3D wendlandC2 instantiations of the interaction loop (one file per dimension and kernel,
// so that they compile in parallel).
#include "models/ratesTable.h"

namespace sph {

template RatesFunction<3> selectRatesFor<3, WendlandC2<3>>(const ModelSettings&);

}  // namespace sph
