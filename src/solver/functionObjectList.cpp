#include "solver/functionObjectList.h"

#include <cmath>

#include "core/log.h"
#include "core/selectionTable.h"
#include "solver/runControl.h"

namespace sph {

namespace {

const SelectionTable<FunctionObjectList::Control>& executeControlWords() {
  using C = FunctionObjectList::Control;
  static const auto table = SelectionTable<C>("executeControl")
                                .add("writeTime", [] { return C::writeTime; })
                                .add("timeStep", [] { return C::timeStep; })
                                .add("runTime", [] { return C::runTime; });
  return table;
}

}  // namespace

FunctionObjectList::FunctionObjectList(const Dictionary& controlDict,
                                       const std::filesystem::path& caseDir, int timePrecision) {
  const Dictionary functions = controlDict.optionalSubDict("functions");
  for (const std::string& name : functions.keys()) {
    const Dictionary dict = functions.subDict(name);
    Entry e;
    const std::string type = dict.word("type", postProcess::functionObjectTypes());
    e.control = executeControlWords().read(dict, "executeControl", "writeTime");
    e.interval = e.control == Control::runTime
                     ? dict.scalar("executeInterval", Bounds::positive())
                     : static_cast<double>(dict.integer("executeInterval", 1, 1, 1000000000));
    e.object = postProcess::makeFunctionObject(type, dict, {caseDir, name, timePrecision});
    entries_.push_back(std::move(e));
  }
}

void FunctionObjectList::executeStart(const io::ParticleFileData& state, long step) {
  for (const auto& e : entries_) e.object->check(state);
  for (auto& e : entries_) {
    e.nextTime = nextMultipleAfter(state.time, e.interval);
    e.lastStep = step;
    e.object->execute(state);
  }
}

bool FunctionObjectList::due(const Entry& e, double time, long step, bool writeStep) {
  if (e.lastStep == step) return false;
  switch (e.control) {
    case Control::timeStep: return step % static_cast<long>(e.interval) == 0;
    case Control::runTime: return time >= e.nextTime * (1.0 - 1e-12);
    case Control::writeTime: return writeStep && (e.writes + 1) % static_cast<long>(e.interval) == 0;
  }
  return false;
}

bool FunctionObjectList::anyDue(double time, long step, bool writeStep) const {
  for (const auto& e : entries_)
    if (due(e, time, step, writeStep)) return true;
  return false;
}

void FunctionObjectList::execute(double time, long step, bool writeStep,
                                 const std::function<const io::ParticleFileData&()>& state) {
  for (auto& e : entries_) {
    if (e.lastStep == step) continue;
    const bool run = due(e, time, step, writeStep);
    if (e.control == Control::writeTime && writeStep) ++e.writes;
    if (!run) continue;
    if (e.control == Control::runTime) e.nextTime = nextMultipleAfter(time, e.interval);
    e.lastStep = step;
    e.object->execute(state());
  }
}

void FunctionObjectList::end() {
  for (auto& e : entries_) e.object->end();
}

}  // namespace sph
