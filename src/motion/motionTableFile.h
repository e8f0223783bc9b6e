#pragma once
// The file of a table motion (constant/<file> of constant/motionProperties): one row per line,
// four numbers "t dx dy dz" (s; m, the displacement from the body's start position), separated
// by blanks; '#' starts a comment; blank lines are skipped.
#include <array>
#include <filesystem>
#include <vector>

namespace sph {

struct MotionTableRow {
  double time = 0.0;
  std::array<double, 3> displacement{};
  int line = 0;  // 1-based line of the file, for errors found later
};

// The rows as written (finite numbers, at least one row); a file that is missing, not a regular
// file or malformed is an InputError "<file>:<line>: <what is wrong>".
std::vector<MotionTableRow> readMotionTableFile(const std::filesystem::path& file);

}  // namespace sph
