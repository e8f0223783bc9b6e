#include "postProcess/functionObject.h"

#include <cmath>

#include <fmt/format.h>

#include "core/errors.h"
#include "core/log.h"
#include "core/process.h"
#include "core/selectionTable.h"
#include "io/timeDirectories.h"

namespace fs = std::filesystem;

namespace sph::postProcess {

fs::path FunctionObject::outputDirectory(double startTime) const {
  const fs::path dir = context_.caseDir / "postProcessing" / context_.name /
                       io::timeName(startTime, context_.timePrecision);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(fmt::format("{}: cannot create the directory: {}", dir.string(), ec.message()));
  return dir;
}

std::string formatValue(double v) {
  if (std::isnan(v)) return "nan";
  return fmt::format("{:.10g}", v == 0.0 ? 0.0 : v);
}

bool runGnuplot(const fs::path& directory, const std::string& script) {
  ProcessOptions inDirectory;
  inDirectory.workingDirectory = directory;
  if (runProcess({"gnuplot", script}, inDirectory) == 0) return true;
  log::warning("no plot: gnuplot (Debian package gnuplot-nox) failed or is missing; the data and "
               "{} are there to plot by hand",
               (directory / script).string());
  return false;
}

namespace {

using FunctionObjectTable = SelectionTable<std::unique_ptr<FunctionObject>, const Dictionary&,
                                           const FunctionObjectContext&>;

// The one list of function object types (each type's maker is in its own file).
const FunctionObjectTable& functionObjectTable() {
  static const FunctionObjectTable table = [] {
    FunctionObjectTable t("function object type");
    t.add("waveFront", makeWaveFront)
        .add("surfaceExtract", makeSurfaceExtract)
        .add("probes", makeProbes)
        .add("hydrostaticError", makeHydrostaticError)
        .add("velocityProfile", makeVelocityProfile)
        .add("probeComparison", makeProbeComparison);
    return t;
  }();
  return table;
}

}  // namespace

const std::vector<std::string>& functionObjectTypes() {
  static const std::vector<std::string> types = functionObjectTable().names();
  return types;
}

std::unique_ptr<FunctionObject> makeFunctionObject(const std::string& type, const Dictionary& dict,
                                                   const FunctionObjectContext& context) {
  return functionObjectTable().select(type, dict, "type", dict, context);
}

}  // namespace sph::postProcess
