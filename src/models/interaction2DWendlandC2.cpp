// The 2D wendlandC2 instantiations of the interaction loop (one file per dimension and kernel,
// so that they compile in parallel).
#include "models/ratesTable.h"

namespace sph {

template RatesFunction<2> selectRatesFor<2, WendlandC2<2>>(const ModelSettings&);

}  // namespace sph
