#pragma once
// What watches the time loop besides the function objects of controlDict (doc/design.md
// section 4.4): the energy bookkeeping (energyBookkeeping.h) and the breakdown diagnosis
// (breakdownDiagnosis.h). Like a function object, an observer is told of the run's start, of
// each step, of each time written and of the end; unlike one, it sees the solver's state itself
// and may stop the run as a numerical breakdown. Called once per step at most, never per
// particle.
#include <string>

#include "io/particleFile.h"
#include "particles/particleSet.h"
#include "solver/caseState.h"

namespace sph {

template <int Dim>
class RunObserver {
 public:
  virtual ~RunObserver() = default;

  // Before the first step; now: the start state's time.
  virtual void begin(const TimeState& /*now*/) {}
  // After each step (or a step not taken: the stable step collapsed): what broke, "" if
  // nothing. The last good state is then the one before the step.
  virtual std::string afterStep() { return ""; }
  // At a write time, before the state is written: what is wrong with it, "" if nothing. The
  // last good state is then the last written one.
  virtual std::string beforeWrite(const TimeState& /*now*/) { return ""; }
  // Each time directory, before it is written: the particles and time as written.
  virtual void atWrite(const ParticleSet<Dim>& /*particles*/, const TimeState& /*time*/) {}
  // The run stops at a breakdown: what broke, the broken state and its time (as particles.vtp
  // and uniform/time would hold them) and the time of the last good state, on disk.
  virtual void atBreakdown(const std::string& /*what*/, const io::ParticleFileData& /*broken*/,
                           const TimeState& /*time*/, double /*goodTime*/) {}
  // At the end of the run, in its summary.
  virtual void end() {}
};

}  // namespace sph
