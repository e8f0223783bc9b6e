#include "solver/caseState.h"

#include <fmt/format.h>

#include "core/dictionary.h"
#include "core/errors.h"
#include "io/timeDirectories.h"

namespace sph {

namespace {

std::string uniformTimeText(const TimeState& t, const std::string& name) {
  std::string text = fmt::format(
      "# written by sphFoam: the exact state of the time loop at this time\n"
      "value: {:.17g}\nname: \"{}\"\nindex: {}\ndeltaT: {:.17g}\n",
      t.value, name, t.index, t.deltaT);
  if (t.outflowParticles > 0) {
    text += fmt::format("outflowParticles: {}\noutflowMass: {:.17g}\noutflowEnergy: {:.17g}\n",
                        t.outflowParticles, t.outflowMass, t.outflowEnergy);
  }
  if (t.boundaryWork != 0.0) text += fmt::format("boundaryWork: {:.17g}\n", t.boundaryWork);
  if (t.initialEnergy) text += fmt::format("initialEnergy: {:.17g}\n", *t.initialEnergy);
  return text;
}

void writeStateFiles(const std::filesystem::path& dir, const io::ParticleFileData& data,
                     const TimeState& time, const std::string& name,
                     const WriteSettings& settings) {
  io::writeParticles(dir / "particles.vtp", data, settings.file);
  std::filesystem::create_directories(dir / "uniform");
  io::writeFileAtomically(dir / "uniform" / "time", uniformTimeText(time, name));
}

}  // namespace

std::string writeTimeDirectory(const std::filesystem::path& caseDir,
                               const io::ParticleFileData& data, const TimeState& time,
                               const WriteSettings& settings) {
  const std::string name = io::timeName(time.value, settings.timePrecision);
  io::StagedDirectory staged(caseDir / name);
  writeStateFiles(staged.path(), data, time, name, settings);
  staged.commit();
  io::writePvd(caseDir);
  return name;
}

std::filesystem::path writeFailedState(const std::filesystem::path& caseDir,
                                       const io::ParticleFileData& data, const TimeState& time,
                                       const WriteSettings& settings) {
  const std::string name = io::timeName(time.value, settings.timePrecision);
  const auto dir = caseDir / (name + ".failed");
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  writeStateFiles(dir, data, time, name, settings);
  return dir;
}

TimeState readTimeState(const std::filesystem::path& timeDir, double directoryValue) {
  TimeState t;
  t.value = directoryValue;
  const auto file = timeDir / "uniform" / "time";
  if (!std::filesystem::exists(file)) return t;
  const Dictionary dict = Dictionary::read(file);
  dict.allowOnly({"value", "name", "index", "deltaT", "outflowParticles", "outflowMass",
                  "outflowEnergy", "boundaryWork", "initialEnergy"});
  t.value = dict.scalar("value", Bounds::nonNegative());
  t.index = dict.integer("index", 0, 0, std::numeric_limits<long>::max());
  t.deltaT = dict.scalar("deltaT", 0.0, Bounds::nonNegative());
  t.outflowParticles =
      dict.integer("outflowParticles", 0, 0, std::numeric_limits<long>::max());
  t.outflowMass = dict.scalar("outflowMass", 0.0, Bounds::nonNegative());
  t.outflowEnergy = dict.scalar("outflowEnergy", 0.0, Bounds::any());
  t.boundaryWork = dict.scalar("boundaryWork", 0.0, Bounds::any());
  if (dict.found("initialEnergy")) t.initialEnergy = dict.scalar("initialEnergy", Bounds::any());
  return t;
}

}  // namespace sph
