#include "postProcess/sphInterpolation.h"

#include "core/dictionary.h"

namespace sph::postProcess {

SphInterpolation readInterpolation(const std::filesystem::path& caseDir) {
  SphInterpolation k;
  const std::filesystem::path schemes = caseDir / "system" / "sphSchemes";
  if (!std::filesystem::exists(schemes)) return k;
  const ModelSettings models = readModelSettings(Dictionary::read(schemes));
  k.kernel = models.kernel;
  k.hdx = models.hdx;
  return k;
}

}  // namespace sph::postProcess
