#pragma once
// Reading and writing the full state of a case at one time: <time>/particles.vtp plus
// <time>/uniform/time (exact time, step index, anything the scheme carries), so that a
// restart from any time directory continues bitwise identically.
#include <filesystem>
#include <optional>
#include <string>

#include "io/particleFile.h"

namespace sph {

struct TimeState {
  double value = 0.0;   // exact time
  long index = 0;       // step index (the Shepard filter counts with it)
  double deltaT = 0.0;  // last step taken (informative: the next one follows from the state)
  long outflowParticles = 0;  // fluid removed at outflow sides since the case started
  double outflowMass = 0.0;   // their mass (kg; per metre of width in 2D)
  double outflowEnergy = 0.0;  // their mechanical energy as they left (J; per metre in 2D)
  double boundaryWork = 0.0;   // work done on the fluid by moving boundaries since the start
  // Mechanical energy of the fluid at the case's first time: the reference of the dissipated
  // column of postProcessing/energy (absent in a time directory of an older sphFoam).
  std::optional<double> initialEnergy;
};

struct WriteSettings {
  io::WriteOptions file;
  int timePrecision = 6;
};

// Writes <case>/<timeName>/ crash-safely (staged under .tmp and renamed) and returns its name.
std::string writeTimeDirectory(const std::filesystem::path& caseDir,
                               const io::ParticleFileData& data, const TimeState& time,
                               const WriteSettings& settings);

// Writes a broken state to <case>/<timeName>.failed/ for inspection; never a time directory.
std::filesystem::path writeFailedState(const std::filesystem::path& caseDir,
                                       const io::ParticleFileData& data, const TimeState& time,
                                       const WriteSettings& settings);

// Reads <dir>/uniform/time if present; otherwise the time is the directory's value, index 0.
TimeState readTimeState(const std::filesystem::path& timeDir, double directoryValue);

}  // namespace sph
