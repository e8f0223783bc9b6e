#include "motion/motionTableFile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "core/errors.h"

namespace sph {

namespace {

bool parseNumber(std::string token, double& value) {
  if (!token.empty() && token[0] == '+') token.erase(0, 1);  // from_chars takes no '+'
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return ec == std::errc() && ptr == end && !token.empty();
}

}  // namespace

std::vector<MotionTableRow> readMotionTableFile(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw InputError(
        fmt::format("{}: cannot read the table: {}", file.string(),
                    std::filesystem::exists(file, ec) ? "not a regular file" : "no such file"));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot read the table", file.string()));
  std::vector<MotionTableRow> rows;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    std::istringstream words(line.substr(0, line.find('#')));
    std::vector<std::string> fields;
    for (std::string w; words >> w;) fields.push_back(w);
    if (fields.empty()) continue;
    MotionTableRow row;
    row.line = number;
    bool ok = fields.size() == 4 && parseNumber(fields[0], row.time);
    for (std::size_t c = 0; ok && c < 3; ++c) ok = parseNumber(fields[c + 1], row.displacement[c]);
    if (!ok) {
      throw InputError(fmt::format("{}:{}: expected four numbers 't dx dy dz' (s, m), got '{}'",
                                   file.string(), number, shownLine(line)));
    }
    bool finite = std::isfinite(row.time);
    for (const double d : row.displacement) finite = finite && std::isfinite(d);
    if (!finite) {
      throw InputError(fmt::format("{}:{}: expected finite numbers, got '{}'", file.string(),
                                   number, shownLine(line)));
    }
    rows.push_back(row);
  }
  if (in.bad()) throw InputError(fmt::format("{}: read failed", file.string()));
  if (rows.empty()) {
    throw InputError(fmt::format("{}:{}: no rows (lines of four numbers 't dx dy dz')",
                                 file.string(), std::max(number, 1)));
  }
  return rows;
}

}  // namespace sph
