#pragma once
// The processor<N> directories of a decomposed case, as decomposePar writes them and
// reconstructPar and sphFoam -parallel read them (doc/parallel.md section 1).
#include <filesystem>
#include <string>
#include <vector>

#include "io/timeDirectories.h"

namespace sph::parallel {

std::filesystem::path processorDirectory(const std::filesystem::path& caseDir, int subdomain);

// processor0 ... processor<n-1> of caseDir, in order; none: the case is not decomposed.
// InputError if a number is missing (processor0 and processor2 without processor1).
std::vector<std::filesystem::path> processorDirectories(const std::filesystem::path& caseDir);

// The time directories with a particles.vtp that every processor directory holds, in time order.
// InputError, naming the time and a processor directory without it, if one holds a time that
// another lacks (mixed times: a hand-made copy, a time removed from one), unless it is the
// newest time of all (a write that a kill cut short between two ranks: left alone, and said
// so in skipped).
std::vector<io::TimeDirectory> commonTimes(const std::vector<std::filesystem::path>& processors,
                                           std::vector<std::string>& skipped);

}  // namespace sph::parallel
