// Placeholder until the waveFront function object lands (issue 4, in progress).
#include "core/errors.h"
#include "postProcess/functionObject.h"

namespace sph::postProcess {

std::unique_ptr<FunctionObject> makeWaveFront(const Dictionary&, const FunctionObjectContext&) {
  throw InputError("waveFront is not implemented yet");
}

}  // namespace sph::postProcess
