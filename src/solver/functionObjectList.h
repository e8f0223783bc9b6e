#pragma once
// The function objects of system/controlDict (functions), run by sphFoam while it solves:
//
//   functions:
//     front:                      # name: output in postProcessing/front/<start time>/
//       type: waveFront           # waveFront | surfaceExtract | probes | hydrostaticError
//       executeControl: writeTime # writeTime (default) | timeStep | runTime
//       executeInterval: 1        # steps (timeStep), seconds (runTime), writes (writeTime)
//       ...                       # the type's own keys, as in system/<type>Dict
//
// Every function object also runs on the start state. It sees the state exactly as the solver
// writes it, so on a written time it gives the same numbers as the application run afterwards.
#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "core/dictionary.h"
#include "postProcess/functionObject.h"

namespace sph {

class FunctionObjectList {
 public:
  FunctionObjectList() = default;
  // Reads the functions entry of controlDict (absent: none).
  FunctionObjectList(const Dictionary& controlDict, const std::filesystem::path& caseDir,
                     int timePrecision);

  bool empty() const { return entries_.empty(); }
  // Checks every function object against the start state (all before any writes a file),
  // then runs each on it.
  void executeStart(const io::ParticleFileData& state, long step);
  // After a step: the function objects due and not yet run at this step; state() makes the
  // state only if one is. writeStep: the solver writes this step.
  void execute(double time, long step, bool writeStep,
               const std::function<const io::ParticleFileData&()>& state);
  // Whether execute(time, step, writeStep, ...) would run any of them (it changes nothing): a
  // parallel run gathers the state only then.
  bool anyDue(double time, long step, bool writeStep) const;
  // At the end of the run (plots and summaries).
  void end();

  // When an entry executes (its executeControl).
  enum class Control { writeTime, timeStep, runTime };

 private:
  struct Entry {
    std::unique_ptr<postProcess::FunctionObject> object;
    Control control = Control::writeTime;
    double interval = 1.0;
    double nextTime = 0.0;  // runTime: the next multiple of the interval
    long writes = 0;        // writeTime: writes seen
    long lastStep = -1;     // the step it last ran at
  };
  static bool due(const Entry& e, double time, long step, bool writeStep);
  std::vector<Entry> entries_;
};

}  // namespace sph
