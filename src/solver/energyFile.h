#pragma once
// postProcessing/energy/<first time of the case>/energy.dat: the mass and energy bookkeeping of
// the fluid at every time sphFoam writes (the start time included), so that a user sees how
// much energy the run dissipates. One row per time:
//
//   Time mass outflowMass kinetic potential internal mechanical boundaryWork outflowEnergy
//   dissipated
//
// mass + outflowMass is the initial mass; dissipated = (mechanical energy at the first time) +
// boundaryWork - outflowEnergy - mechanical, the energy lost to viscosity and the time scheme.
//
// Rows are appended and flushed one by one, the row of a time before its time directory is
// written. A run starting at time T (a restart) keeps the rows up to T and drops the later ones
// (they belong to a run that the restart supersedes), so that a run interrupted and restarted
// leaves the same file, byte for byte, as an uninterrupted one.
#include <filesystem>
#include <fstream>
#include <string>

#include "models/energy.h"

namespace sph {

struct EnergyRecord {
  double time = 0.0;
  FluidEnergy fluid;
  double outflowMass = 0.0, outflowEnergy = 0.0;
  double boundaryWork = 0.0;
  double initialEnergy = 0.0;  // mechanical energy of the fluid at the case's first time

  double dissipated() const {
    return initialEnergy + boundaryWork - outflowEnergy - fluid.mechanical();
  }
};

// The commented header naming the columns and their units (2D: per metre of width).
std::string energyHeader(int dimension);
// One row: the columns of the header, 10 significant digits (formatValue), then '\n'.
std::string energyRow(const EnergyRecord& record);

class EnergyFile {
 public:
  // Opens (creating its folder) the file for a run of a case of that dimension that starts at
  // startTime: keeps the rows up to the start time's, drops the later ones. A file with another
  // header (another dimension, an older format) is started anew.
  EnergyFile(std::filesystem::path file, int dimension, double startTime);

  // Whether the kept rows end with the start time's (a restart: it was written then).
  bool hasStartRow() const { return hasStartRow_; }
  const std::filesystem::path& path() const { return file_; }

  // Appends a row and flushes it; a failed write is an InputError naming the file.
  void append(const EnergyRecord& record);

 private:
  std::filesystem::path file_;
  std::ofstream out_;
  bool hasStartRow_ = false;
};

}  // namespace sph
