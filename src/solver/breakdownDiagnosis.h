#pragma once
// The breakdown diagnosis of a run (doc/design.md section 8.3), an observer of its time loop: a
// state that breaks in a step (non-finite values, density out of its limits, fluid outside the
// domain, the stable step collapsed) stops the run; the broken state goes to <time>.failed/ and
// the one-line message names the time, the step, what broke and its likely cause. A start state
// that is already broken is bad input, not a breakdown of this run.
#include <cstdio>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "core/errors.h"
#include "io/timeDirectories.h"
#include "solver/breakdownEvidence.h"
#include "solver/caseState.h"
#include "solver/runObserver.h"
#include "solver/runTime.h"
#include "solver/simulation.h"

namespace sph {

template <int Dim>
class BreakdownDiagnosis final : public RunObserver<Dim> {
 public:
  // startFile: the start state's particles.vtp, which a broken start state is blamed on.
  BreakdownDiagnosis(const Simulation<Dim>& sim, const RunTime& runTime,
                     std::filesystem::path caseDir, std::filesystem::path startFile)
      : sim_(sim),
        runTime_(runTime),
        caseDir_(std::move(caseDir)),
        startFile_(std::move(startFile)),
        startIndex_(runTime.timeIndex()) {
    if (const std::string broken = sim_.breakdown(); !broken.empty()) throw unsoundStart(broken);
  }

  // What broke in the step, or why no step could be taken (at the first step: bad input).
  std::string afterStep() override {
    if (!runTime_.collapsed()) return sim_.breakdown();
    const std::string what = collapsedStep(evidenceOf(sim_), runTime_, sim_.smoothingLength());
    if (runTime_.timeIndex() == startIndex_) throw unsoundStart(what);
    return what;
  }

  // The broken state to <time>.failed, and the one-line diagnosis.
  void atBreakdown(const std::string& what, const io::ParticleFileData& broken,
                   const TimeState& time, double goodTime) override {
    const std::filesystem::path failed =
        writeFailedState(caseDir_, broken, time, runTime_.writeSettings());
    fmt::print(stderr, "{}",
               breakdownLine(time, what, io::timeName(goodTime, runTime_.control().timePrecision),
                             failed.filename().string(),
                             likelyCause(evidenceOf(sim_), runTime_, sim_.setup().models,
                                         sim_.equationOfState().c0)));
  }

 private:
  InputError unsoundStart(const std::string& what) const {
    return InputError(
        fmt::format("{}: the start state is not sound: {}", startFile_.string(), what));
  }

  const Simulation<Dim>& sim_;
  const RunTime& runTime_;
  std::filesystem::path caseDir_, startFile_;
  long startIndex_;
};

}  // namespace sph
