#pragma once
// The clock of a run, as OpenFOAM's Time (doc/design.md section 4.4): the time and step index,
// the time step (CFL, landing on write times and on endTime), the write schedule and the names
// of the times written, stopAt, runTimeModifiable (controlDict re-read while it runs) and
// SIGINT/SIGTERM. A solver loops
//
//   while (runTime.loop()) { runTime.advance(sim); observers; if (runTime.writeTime()) write; }
//
// The state it advances (Simulation) keeps the time of its particles (the motions and the
// Shepard interval need it) and is told by advance() where each step ends.
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>

#include "core/errors.h"
#include "solver/caseState.h"
#include "solver/runControl.h"

namespace sph {

struct TimeStepLimits;

// What the floor of the stable step (deltaTFloor) follows from where minDeltaT is not given.
struct RestStep {
  double h = 0.0;   // smoothing length
  double c0 = 0.0;  // speed of sound
  double viscous = std::numeric_limits<double>::infinity();  // 0.125 h^2 / nu (laminar)
};

class RunTime {
 public:
  // The clock of the case in caseDir from its start time (value and step index), with the
  // settings of its controlDict (stamp: of the file as read, for runTimeModifiable). write()
  // writes the current state as a time directory; loop() calls it where a stop asks for the
  // state (a signal, stopAt writeNow, endTime) and it is not on disk yet.
  RunTime(std::filesystem::path caseDir, RunControl control, std::optional<FileStamp> stamp,
          double startTime, long startIndex, RestStep rest, std::function<void()> write);
  // A clock without a case (sphBench): from startTime to endTime (infinite: no end) with the
  // control's time step; no controlDict re-read, no signals, no write times.
  RunTime(RunControl control, double endTime, RestStep rest, double startTime = 0.0);

  const RunControl& control() const { return control_; }
  double value() const { return value_; }
  long timeIndex() const { return index_; }
  // io::timeName of the time now, at controlDict's timePrecision (for messages).
  std::string timeName() const;

  // Whether to take another step: no after a signal (the state is written), stopAt writeNow
  // (written) or noWriteNow, at endTime (written) and after the write time of stopAt nextWrite,
  // each stop logged. Re-reads controlDict first where it changed (runTimeModifiable). The
  // first call catches SIGINT and SIGTERM: the first one stops the run here, a second kills.
  bool loop();
  // A parallel run's ranks see a signal at different steps: loop() asks combine (each rank's
  // pending signal, 0 for none) for the one they all act on.
  void combineSignalsWith(std::function<int(int)> combine) { combineSignals_ = std::move(combine); }
  // And must apply an edit of controlDict (runTimeModifiable) at the same step: only the ranks
  // that `read` look at the file, and share hands every rank the edited text one of them read
  // (or none).
  using ShareEdit = std::function<std::optional<std::string>(const std::optional<std::string>&)>;
  void shareControlDictWith(bool read, ShareEdit share) {
    readsControlDict_ = read;
    shareControlDict_ = std::move(share);
  }
  // ok, or after a signal interrupted (SIGINT) or terminated (SIGTERM).
  int exitStatus() const { return exitStatus_; }

  // The step from the limits of the state now: the stable step (adjustTimeStep) or deltaT,
  // shortened to land on the next write time (adjustableRunTime) and on endTime. False, and no
  // step, where the stable step has collapsed below deltaTFloor (a breakdown).
  bool setDeltaT(const TimeStepLimits& limits);
  // Moves the clock on by the step set (onto the landing time where it lands).
  RunTime& operator++();
  // One step of sim on this clock: the rates now give the step, the clock moves on and sim
  // advances to its new time. False, with no step taken, where the stable step collapsed.
  template <typename Simulation>
  bool advance(Simulation& sim) {
    if (!setDeltaT(sim.evaluate())) return false;
    ++*this;
    sim.advance(deltaT_, value_);
    return true;
  }

  double deltaT() const { return deltaT_; }              // of the last step taken
  double stableDeltaT() const { return stableDeltaT_; }  // the CFL limit at the last setDeltaT
  bool collapsed() const { return collapsed_; }          // the last setDeltaT found no step
  // minDeltaT, or a hundredth of the stable step of water at rest (cflNumber h / c0, or the
  // viscous limit 0.125 h^2 / nu of laminar viscosity where that is smaller: a fine viscous
  // flow is limited by it alone): a healthy run never comes near it, a run whose particles
  // collide or whose pressure blows up does.
  double deltaTFloor() const;

  // Whether the state now is due to be written (writeControl, writeInterval).
  bool writeTime() const { return writeTime_; }
  // The name of the time directory of value, recorded as written: a name already taken by
  // another time of this run (too few digits for the step) gets more digits rather than
  // overwriting it, as OpenFOAM does (timePrecision raised, with a warning).
  std::string writeName(double value);
  double lastWrittenTime() const { return lastWrittenTime_; }  // the start state's at first
  const WriteSettings& writeSettings() const { return writeSettings_; }

 private:
  bool stop(int code = exitCode::ok);
  void writeIfNew();
  void readModifiedControlDict();
  bool dueToWrite();

  std::filesystem::path caseDir_;  // empty: a clock without a case
  RunControl control_;
  std::optional<FileStamp> controlDictStamp_;
  RestStep rest_;
  std::function<void()> write_;
  std::function<int(int)> combineSignals_;  // unset: this process's own
  bool readsControlDict_ = true;
  ShareEdit shareControlDict_;  // unset: this process's own edit
  double value_ = 0.0;
  long index_ = 0;
  double deltaT_ = 0.0;
  double stableDeltaT_ = 0.0;
  bool collapsed_ = false;
  bool lands_ = false;  // the step set lands on target_
  double target_ = 0.0;
  double nextWriteTime_ = 0.0;
  bool writeTime_ = false;
  bool started_ = false;  // loop() has been called (the signals are caught)
  int exitStatus_ = exitCode::ok;
  double lastWrittenTime_ = 0.0;
  WriteSettings writeSettings_;
  std::map<std::string, double> writtenValues_;  // name -> time, to catch name collisions
};

}  // namespace sph
