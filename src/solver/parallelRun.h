#pragma once
// sphFoam -parallel: a decomposed case run over MPI ranks, each advancing its subdomain's
// particles with a halo of its neighbours', so that the result is the serial run's bit for bit
// (doc/parallel.md section 2.4). Built only with MPI (SPHFOAM_MPI).
#include <filesystem>

namespace sph {

namespace parallel {
class Communicator;
}

// Runs the case in caseDir from processor<rank>/ of every rank; returns the exit code (the same
// on every rank). Bad input is one InputError, the same on every rank, before any file changes.
// logRanks: the output of each rank but 0 (whose output is the run's log) goes to
// processor<rank>/log.sphFoam instead of nowhere.
int runParallel(const std::filesystem::path& caseDir, parallel::Communicator& world, bool logRanks);

}  // namespace sph
