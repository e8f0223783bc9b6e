#include "solver/caseInput.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "core/errors.h"
#include "core/log.h"
#include "io/timeDirectories.h"

namespace sph {

namespace fs = std::filesystem;

namespace {

// Picks the start time directory as controlDict's startFrom says.
io::TimeDirectory startDirectory(const fs::path& caseDir, const RunControl& control,
                                 const std::string& controlFile) {
  const auto times = io::listTimeDirectories(caseDir);
  if (times.empty()) {
    throw InputError(fmt::format("{}: startFrom: no time directory in '{}' (run preProcess first)",
                                 controlFile, caseDir.string()));
  }
  switch (control.startFrom) {
    case RunControl::StartFrom::firstTime: return times.front();
    case RunControl::StartFrom::latestTime: return times.back();
    case RunControl::StartFrom::startTime: break;
  }
  for (const auto& t : times) {
    if (std::abs(t.value - control.startTime) <= 1e-12 * std::max(1.0, control.startTime)) return t;
  }
  throw InputError(fmt::format("{}: startTime: no time directory {} in '{}'", controlFile,
                               io::timeName(control.startTime, control.timePrecision),
                               caseDir.string()));
}

}  // namespace

CaseInput readCase(const fs::path& caseDir, const fs::path& timesDir) {
  // A run that could not write its results is stopped before it computes them.
  if (access(caseDir.c_str(), W_OK) != 0) {
    throw InputError(fmt::format(
        "{}: the case directory is not writable ({}); sphFoam writes its time directories there",
        caseDir.string(), std::strerror(errno)));
  }
  CaseInput in;
  in.caseDir = caseDir;
  const fs::path controlFile = caseDir / "system" / "controlDict";
  const Dictionary controlDict = Dictionary::read(controlFile);
  in.control = readRunControl(controlDict);
  in.controlDictStamp = fileStamp(controlFile);
  in.functions = FunctionObjectList(controlDict, caseDir, in.control.timePrecision);

  const io::TimeDirectory start = startDirectory(timesDir, in.control, controlFile.string());
  const fs::path startDir = timesDir / start.name;
  in.start = io::readParticles(startDir / "particles.vtp");
  in.startTime = readTimeState(startDir, start.value);
  in.startName = start.name;
  // Restarting a finished case from its latest time has nothing left to do (as in OpenFOAM);
  // an explicit start at or after endTime is a mistake.
  in.finished = in.control.startFrom == RunControl::StartFrom::latestTime &&
                in.control.endTime <= in.startTime.value;
  if (!in.finished && in.control.endTime <= in.startTime.value) {
    controlDict.fail("endTime", fmt::format("must be after the start time {} ({}), got {}",
                                            start.name, in.startTime.value, in.control.endTime));
  }

  const Dictionary fluidDict = Dictionary::read(caseDir / "constant" / "fluidProperties");
  in.fluid = readFluidProperties(fluidDict, in.start.referenceDepth, in.start.dimension);
  const Dictionary schemesDict = Dictionary::read(caseDir / "system" / "sphSchemes");
  in.models = readModelSettings(schemesDict);
  const fs::path motionFile = caseDir / "constant" / "motionProperties";
  if (fs::exists(motionFile)) in.motionDict = Dictionary::read(motionFile);

  log::settings(controlFile.string(), controlDict.settings());
  log::settings(fluidDict.fileName(), fluidDict.settings());
  log::settings(schemesDict.fileName(), schemesDict.settings());
  return in;
}


}  // namespace sph
