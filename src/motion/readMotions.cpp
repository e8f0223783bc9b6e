#include "motion/readMotions.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/dictionary.h"
#include "core/dictionaryVector.h"
#include "core/errors.h"
#include "core/log.h"
#include "core/selectionTable.h"
#include "motion/motionTableFile.h"

namespace sph {

namespace {

// startTime and the end of a motion that moves at speed (m/s or rad/s): endTime, or the end
// distance (m or rad) under endKey; exactly one of the two.
struct Span {
  double startTime = 0.0;
  double endTime = std::numeric_limits<double>::infinity();
  double endAmount = std::numeric_limits<double>::infinity();
};

Span readSpan(const Dictionary& m, const std::string& endKey, double speed) {
  Span span;
  span.startTime = m.scalar("startTime", 0.0, Bounds::nonNegative());
  if (m.found("endTime") && m.found(endKey)) {
    m.fail(endKey, fmt::format("give either endTime or {}, not both", endKey));
  }
  if (m.found("endTime")) {
    span.endTime = m.scalar("endTime", Bounds::nonNegative());
    if (span.endTime < span.startTime) {
      m.fail("endTime", fmt::format("must not be before startTime ({})", span.startTime));
    }
  } else if (m.found(endKey)) {
    span.endAmount = m.scalar(endKey, Bounds::nonNegative());
    span.endTime = speed > 0.0 ? span.startTime + span.endAmount / speed : span.startTime;
  } else {
    m.fail("", fmt::format("needs endTime or {}: a prescribed motion must end", endKey));
  }
  return span;
}

template <int Dim>
LinearMotion<Dim> readLinear(const Dictionary& m) {
  m.allowOnly({"type", "velocity", "startTime", "endTime", "endDisplacement"});
  LinearMotion<Dim> motion;
  motion.velocity = readVector<Dim>(m, "velocity");
  const Span span = readSpan(m, "endDisplacement", motion.velocity.norm());
  motion.startTime = span.startTime;
  motion.endTime = span.endTime;
  return motion;
}

template <int Dim>
RotationMotion<Dim> readRotation(const Dictionary& m) {
  m.allowOnly({"type", "centre", "axis", "angularVelocity", "startTime", "endTime", "endAngle"});
  RotationMotion<Dim> motion;
  motion.centre = readVector<Dim>(m, "centre");
  const std::vector<double> axis = m.scalarList("axis", {3});
  const Eigen::Vector3d a(axis[0], axis[1], axis[2]);
  const std::string given = fmt::format("[{}, {}, {}]", axis[0], axis[1], axis[2]);
  if (!(a.norm() > 0.0) || !std::isfinite(a.norm())) {
    m.fail("axis",
           fmt::format("expected a direction (a vector of non-zero length), got {}", given));
  }
  if (Dim == 2 && (a[0] != 0.0 || a[2] != 0.0)) {
    m.fail("axis", fmt::format("a 2D case lives in the x-z plane, so it turns about y: expected "
                               "[0, a, 0] with a != 0, got {}",
                               given));
  }
  motion.axis = Dim == 2 ? Eigen::Vector3d(0.0, std::copysign(1.0, a[1]), 0.0) : a.normalized();
  motion.angularVelocity = m.scalar("angularVelocity");
  const Span span = readSpan(m, "endAngle", std::abs(motion.angularVelocity));
  motion.startTime = span.startTime;
  motion.endTime = span.endTime;
  motion.endAngle = span.endAmount;
  return motion;
}

template <int Dim>
TableMotion<Dim> readTable(const Dictionary& m) {
  m.allowOnly({"type", "file", "positions"});
  if (m.found("file") && m.found("positions")) {
    m.fail("positions", "give either file or positions, not both");
  }
  if (!m.found("file") && !m.found("positions")) {
    m.fail("", "needs file (rows 't dx dy dz' in constant/) or positions (inline rows)");
  }
  // Rows with where each one is, for the errors found while checking them.
  std::vector<MotionTableRow> rows;
  std::vector<std::string> where;
  if (m.found("file")) {
    const std::filesystem::path name = m.text("file");
    const std::filesystem::path file =
        name.is_absolute() ? name : std::filesystem::path(m.fileName()).parent_path() / name;
    try {
      rows = readMotionTableFile(file);
    } catch (const InputError& e) {
      m.fail("file", e.what());
    }
    for (const MotionTableRow& row : rows) {
      where.push_back(
          fmt::format("{}: {}.file: {}:{}", m.where("file"), m.scope(), file.string(), row.line));
    }
  } else {
    const auto lists = m.scalarLists("positions", {4});
    for (std::size_t k = 0; k < lists.size(); ++k) {
      rows.push_back({lists[k][0], {lists[k][1], lists[k][2], lists[k][3]}, 0});
      where.push_back(m.whereElement("positions", k));
    }
  }
  const std::string key = m.found("file") ? "file" : "positions";
  if (rows.size() < 2) {
    m.fail(key, fmt::format("a table needs at least two rows (t dx dy dz), got {}", rows.size()));
  }
  std::vector<double> times;
  std::vector<Vec<Dim>> displacements;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const MotionTableRow& row = rows[k];
    if (k > 0 && !(row.time > rows[k - 1].time)) {
      throw InputError(
          fmt::format("{}: time {} is not after the previous row's {}: times must "
                      "increase",
                      where[k], row.time, rows[k - 1].time));
    }
    if (Dim == 2 && row.displacement[1] != 0.0) {
      throw InputError(
          fmt::format("{}: dy is {}: a 2D case lives in the x-z plane, so it must "
                      "be 0",
                      where[k], row.displacement[1]));
    }
    times.push_back(row.time);
    displacements.push_back(fromXyz<Dim>(row.displacement));
  }
  return TableMotion<Dim>(std::move(times), std::move(displacements));
}

// The motion types by name: the one list of them (the error for another names them).
template <int Dim>
const SelectionTable<Motion<Dim>, const Dictionary&>& motionTypes() {
  static const auto table =
      SelectionTable<Motion<Dim>, const Dictionary&>("motion type")
          .add("linear", [](const Dictionary& m) { return Motion<Dim>(readLinear<Dim>(m)); })
          .add("rotation", [](const Dictionary& m) { return Motion<Dim>(readRotation<Dim>(m)); })
          .add("table", [](const Dictionary& m) { return Motion<Dim>(readTable<Dim>(m)); });
  return table;
}

}  // namespace

template <int Dim>
BodyMotions<Dim> readMotions(const Dictionary& dict, const std::vector<std::string>& bodyNames,
                             const std::vector<bool>& bodyMoves) {
  BodyMotions<Dim> motions(bodyNames.size());
  std::vector<std::string> movingNames;
  for (std::size_t b = 0; b < bodyNames.size(); ++b) {
    if (bodyMoves[b]) movingNames.push_back(bodyNames[b]);
  }
  dict.allowOnly(movingNames);
  for (std::size_t b = 0; b < bodyNames.size(); ++b) {
    if (!bodyMoves[b]) continue;
    if (!dict.found(bodyNames[b])) {
      log::warning("moving body '{}' has no entry in {}: it stays put", bodyNames[b],
                   dict.fileName());
      continue;
    }
    const Dictionary m = dict.subDict(bodyNames[b]);
    const auto& types = motionTypes<Dim>();
    motions[b] = types.select(m.word("type", types.names()), m, "type", m);
  }
  return motions;
}

template BodyMotions<2> readMotions<2>(const Dictionary&, const std::vector<std::string>&,
                                       const std::vector<bool>&);
template BodyMotions<3> readMotions<3>(const Dictionary&, const std::vector<std::string>&,
                                       const std::vector<bool>&);

}  // namespace sph
