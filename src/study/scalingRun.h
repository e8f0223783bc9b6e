#pragma once
// Strong scaling on this machine (doc/parallel.md 2.6, sphBench's scaling rows): one case, from
// one start, run by sphFoam in one process on 1 and 2 OpenMP threads and under mpirun on 1 and 2
// ranks of one thread each; each row sphFoam's own figures (its time loop's wall time and
// particle-steps per second) and whether the run's last written time is the first row's, byte
// for byte (the error a parallel run buys: none, or the row says so).
#include <filesystem>
#include <string>
#include <vector>

#include "study/studyRun.h"

namespace sph::study {

struct ScalingCase {
  std::string name;              // the row's case label ("wetBed dx=0.00125")
  std::filesystem::path source;  // a case directory (system/, constant/)
  double dx = 0.0;
  double endTime = 0.0;  // written there only; no function objects
};

struct ScalingRow {
  std::string name;
  int ranks = 0;    // 0: one process without MPI
  int threads = 0;  // OpenMP threads per process
  RunResult run;    // its failure, if any, in run.failure
  bool sameBits = false;  // the last written time is the first row's, byte for byte
};

// The rows of one case, run in workDir/<case name>/ (made anew) with the applications of
// binDir and mpiexec (OpenMPI's mpirun): serial 1 thread (the reference), serial 2 threads,
// 1 rank, 2 ranks. A failure is recorded in its row, never thrown.
std::vector<ScalingRow> runScaling(const ScalingCase& c, const std::filesystem::path& workDir,
                                   const std::filesystem::path& binDir, const std::string& mpiexec);

}  // namespace sph::study
