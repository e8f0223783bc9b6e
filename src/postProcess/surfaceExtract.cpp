// Placeholder until the surfaceExtract function object lands (issue 4, in progress).
#include "core/errors.h"
#include "postProcess/functionObject.h"

namespace sph::postProcess {

std::unique_ptr<FunctionObject> makeSurfaceExtract(const Dictionary&, const FunctionObjectContext&) {
  throw InputError("surfaceExtract is not implemented yet");
}

}  // namespace sph::postProcess
