#include "solver/runControl.h"

#include <cmath>

#include <fmt/format.h>

#include "core/selectionTable.h"
#include "io/particleFile.h"

namespace sph {

namespace {

// controlDict's words, each list written once (OpenFOAM's names and meanings).
const SelectionTable<RunControl::StartFrom>& startFromWords() {
  using S = RunControl::StartFrom;
  static const auto table = SelectionTable<S>("startFrom")
                                .add("startTime", [] { return S::startTime; })
                                .add("firstTime", [] { return S::firstTime; })
                                .add("latestTime", [] { return S::latestTime; });
  return table;
}

const SelectionTable<RunControl::StopAt>& stopAtWords() {
  using S = RunControl::StopAt;
  static const auto table = SelectionTable<S>("stopAt")
                                .add("endTime", [] { return S::endTime; })
                                .add("writeNow", [] { return S::writeNow; })
                                .add("noWriteNow", [] { return S::noWriteNow; })
                                .add("nextWrite", [] { return S::nextWrite; });
  return table;
}

const SelectionTable<RunControl::WriteControl>& writeControlWords() {
  using W = RunControl::WriteControl;
  static const auto table = SelectionTable<W>("writeControl")
                                .add("timeStep", [] { return W::timeStep; })
                                .add("runTime", [] { return W::runTime; })
                                .add("adjustableRunTime", [] { return W::adjustableRunTime; });
  return table;
}

}  // namespace

RunControl readRunControl(const Dictionary& dict) {
  dict.allowOnly({"application", "startFrom", "startTime", "stopAt", "endTime", "deltaT",
                  "adjustTimeStep", "cflNumber", "maxDeltaT", "minDeltaT", "maxEnergyGrowth",
                  "writeControl", "writeInterval", "purgeWrite", "writeFormat", "writePrecision", "writeCompression", "timeFormat",
                  "timePrecision", "runTimeModifiable", "followFreeCores", "functions"});
  RunControl c;
  dict.word("application", "sphFoam", {"sphFoam"});

  c.startFrom = startFromWords().read(dict, "startFrom", "latestTime");
  c.startTime = dict.scalar("startTime", 0.0, Bounds::nonNegative());

  c.stopAt = stopAtWords().read(dict, "stopAt", "endTime");
  c.endTime = dict.scalar("endTime", Bounds::positive());
  if (c.startFrom == RunControl::StartFrom::startTime && c.endTime <= c.startTime) {
    dict.fail("endTime",
              fmt::format("must be after startTime ({}), got {}", c.startTime, c.endTime));
  }

  c.adjustTimeStep = dict.boolean("adjustTimeStep", true);
  c.deltaT = dict.scalar("deltaT", 1e-4, Bounds::positive());
  c.cflNumber = dict.scalar("cflNumber", 0.2, Bounds::leftOpen(0.0, 0.4));
  c.maxDeltaT = dict.scalar("maxDeltaT", 1.0, Bounds::positive());
  if (dict.found("minDeltaT")) c.minDeltaT = dict.scalar("minDeltaT", Bounds::positive());
  c.maxEnergyGrowth = dict.scalar("maxEnergyGrowth", 0.01, Bounds::positive());

  c.writeControl = writeControlWords().read(dict, "writeControl", "adjustableRunTime");
  if (c.writeControl == RunControl::WriteControl::timeStep) {
    c.writeInterval = static_cast<double>(dict.integer("writeInterval", 1, 1000000000));
  } else {
    c.writeInterval = dict.scalar("writeInterval", Bounds::positive());
  }
  c.purgeWrite = static_cast<int>(dict.integer("purgeWrite", 0, 0, 1000000));
  const io::WriteOptions format = io::readWriteOptions(dict);
  c.binary = format.binary;
  c.compression = format.compressed;
  c.writePrecision = static_cast<int>(dict.integer("writePrecision", 17, 1, 17));
  dict.word("timeFormat", "general", {"general"});
  c.timePrecision = static_cast<int>(dict.integer("timePrecision", 6, 1, 17));
  c.runTimeModifiable = dict.boolean("runTimeModifiable", true);
  c.followFreeCores = dict.boolean("followFreeCores", true);

  // functions: read by FunctionObjectList.
  return c;
}

std::optional<FileStamp> fileStamp(const std::filesystem::path& file) {
  std::error_code ec;
  FileStamp stamp;
  stamp.time = std::filesystem::last_write_time(file, ec);
  if (ec) return std::nullopt;
  stamp.size = std::filesystem::file_size(file, ec);
  if (ec) return std::nullopt;
  return stamp;
}

}  // namespace sph
