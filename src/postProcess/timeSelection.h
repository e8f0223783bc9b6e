#pragma once
// Which time directories a post-processing application works on: -time RANGE and -latestTime,
// as in OpenFOAM. RANGE is a comma-separated list of times and ranges: "0.3", "0.1:0.5", ":0.2",
// "1:" (bounds included).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/timeDirectories.h"

namespace sph::postProcess {

// The selected time directories holding a particles.vtp, in time order. InputError if the case
// has none, the range is malformed, or it selects none (naming the times there are).
std::vector<io::TimeDirectory> selectTimes(const std::filesystem::path& caseDir,
                                           const std::optional<std::string>& range,
                                           bool latestTime);

// The same choice among the given times (in time order) of `where` (named in the errors).
std::vector<io::TimeDirectory> selectTimes(std::vector<io::TimeDirectory> all,
                                           const std::string& where,
                                           const std::optional<std::string>& range,
                                           bool latestTime);

}  // namespace sph::postProcess
