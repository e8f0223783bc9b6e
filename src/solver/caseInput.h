#pragma once
// What sphFoam reads from a case before its time loop starts: the dictionaries and the start
// time directory (doc/design.md sections 3 and 6); the serial and the parallel run alike.
#include <filesystem>
#include <optional>
#include <string>

#include "core/dictionary.h"
#include "io/particleFile.h"
#include "models/fluidProperties.h"
#include "models/modelSettings.h"
#include "solver/caseState.h"
#include "solver/functionObjectList.h"
#include "solver/runControl.h"

namespace sph {

// Everything read from the case before the time loop starts.
struct CaseInput {
  std::filesystem::path caseDir;
  RunControl control;
  std::optional<FileStamp> controlDictStamp;
  io::ParticleFileData start;
  TimeState startTime;
  std::string startName;
  bool finished = false;  // the latest time is at endTime already
  FluidProperties fluid;
  ModelSettings models;
  std::optional<Dictionary> motionDict;
  FunctionObjectList functions;
};


// Reads the dictionaries of caseDir and the start time directory (as controlDict's startFrom
// says) among those of timesDir: the case itself, or a processor directory of a decomposed
// case. InputError for any bad input, before anything is written.
CaseInput readCase(const std::filesystem::path& caseDir, const std::filesystem::path& timesDir);

}  // namespace sph
