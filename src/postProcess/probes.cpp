// Placeholder until the probes function object lands (issue 4, in progress).
#include "core/errors.h"
#include "postProcess/functionObject.h"

namespace sph::postProcess {

std::unique_ptr<FunctionObject> makeProbes(const Dictionary&, const FunctionObjectContext&) {
  throw InputError("probes is not implemented yet");
}

}  // namespace sph::postProcess
