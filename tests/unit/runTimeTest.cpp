// The clock of a run (src/solver/runTime.h) without a simulation: the step landing on write
// times and endTime, the write schedule, the names of written times, stopAt and the clock of
// sphBench (no write times). The case tests (runControlTest, crashTest) drive it through sphFoam.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "integrators/timeStep.h"
#include "solver/runTime.h"

namespace fs = std::filesystem;
using sph::RunControl;
using sph::RunTime;
using sph::TimeStepLimits;

namespace {

// A stable step of cflNumber * acoustic.
TimeStepLimits limits(double acoustic) {
  TimeStepLimits l;
  l.acoustic = acoustic;
  return l;
}

RunControl control(double endTime, double writeInterval) {
  RunControl c;
  c.endTime = endTime;
  c.writeInterval = writeInterval;
  c.cflNumber = 0.2;
  c.runTimeModifiable = false;  // no controlDict to re-read
  return c;
}

const sph::RestStep rest{0.01, 10.0};  // floor: 0.01 * 0.2 * 0.01 / 10 = 2e-6 s

// The case clock of a directory that exists (no files are read or written by these tests).
RunTime caseClock(const RunControl& c, std::function<void()> write = {}) {
  return RunTime(fs::temp_directory_path(), c, std::nullopt, 0.0, 0, rest, std::move(write));
}

TEST(RunTime, LandsOnEveryWriteTimeAndOnEndTime) {
  RunTime runTime = caseClock(control(0.3, 0.1));
  std::vector<double> writes;
  int steps = 0;
  while (runTime.loop()) {
    ASSERT_TRUE(runTime.setDeltaT(limits(0.15)));  // 0.03 s
    ++runTime;
    ++steps;
    if (runTime.writeTime()) writes.push_back(runTime.value());
  }
  EXPECT_EQ(writes, (std::vector<double>{0.1, 0.2, 0.3}));  // exactly, no tiny last step
  EXPECT_EQ(runTime.value(), 0.3);
  EXPECT_EQ(runTime.timeIndex(), steps);
  EXPECT_EQ(steps, 12);  // 4 to each write time (0.025 s; 0.03, 0.03, 0.02, 0.02 to the last)
  EXPECT_EQ(runTime.exitStatus(), 0);
}

TEST(RunTime, EndTimeIsLandedOnOverTheLastTwoStepsOnly) {
  RunTime runTime = caseClock(control(0.1, 1.0));  // no write time before endTime
  std::vector<double> steps;
  while (runTime.loop()) {
    ASSERT_TRUE(runTime.setDeltaT(limits(0.2)));  // 0.04 s
    ++runTime;
    steps.push_back(runTime.deltaT());
  }
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_DOUBLE_EQ(steps[0], 0.04);
  EXPECT_DOUBLE_EQ(steps[1], 0.03);  // the 0.06 s left in two even steps
  EXPECT_EQ(runTime.value(), 0.1);
}

TEST(RunTime, TimeStepWriteControlCountsSteps) {
  RunControl c = control(1.0, 3.0);
  c.writeControl = RunControl::WriteControl::timeStep;
  RunTime runTime = caseClock(c);
  std::vector<long> writes;
  for (int s = 0; s < 9; ++s) {
    ASSERT_TRUE(runTime.setDeltaT(limits(0.01)));
    ++runTime;
    if (runTime.writeTime()) writes.push_back(runTime.timeIndex());
  }
  EXPECT_EQ(writes, (std::vector<long>{3, 6, 9}));
}

TEST(RunTime, ACollapsedStableStepTakesNoStep) {
  RunTime runTime = caseClock(control(1.0, 0.1));
  ASSERT_TRUE(runTime.setDeltaT(limits(0.05)));
  ++runTime;
  const double value = runTime.value(), dt = runTime.deltaT();
  EXPECT_DOUBLE_EQ(runTime.deltaTFloor(), 2e-6);
  EXPECT_FALSE(runTime.setDeltaT(limits(1e-6)));  // 2e-7 s, below the floor
  EXPECT_TRUE(runTime.collapsed());
  EXPECT_DOUBLE_EQ(runTime.stableDeltaT(), 2e-7);
  EXPECT_EQ(runTime.deltaT(), dt);  // the last step taken
  EXPECT_EQ(runTime.value(), value);
}

TEST(RunTime, AWriteNameTakenByAnotherTimeGetsMoreDigits) {
  RunControl c = control(1.0, 0.1);
  c.timePrecision = 2;
  RunTime runTime = caseClock(c);
  EXPECT_EQ(runTime.writeName(0.101), "0.1");
  EXPECT_EQ(runTime.writeName(0.101), "0.1");  // the same time again
  EXPECT_EQ(runTime.writeName(0.102), "0.102");
  EXPECT_EQ(runTime.writeSettings().timePrecision, 3);
  EXPECT_EQ(runTime.lastWrittenTime(), 0.102);
}

TEST(RunTime, StopAtWritesTheStateOnlyWhereItIsNew) {
  int written = 0;
  RunControl c = control(1.0, 0.5);
  c.stopAt = RunControl::StopAt::writeNow;
  RunTime atStart = caseClock(c, [&] { ++written; });
  EXPECT_FALSE(atStart.loop());  // the start state is on disk already
  EXPECT_EQ(written, 0);

  c.stopAt = RunControl::StopAt::endTime;
  c.endTime = 0.2;
  RunTime runTime = caseClock(c, [&] { ++written; });
  while (runTime.loop()) {
    ASSERT_TRUE(runTime.setDeltaT(limits(0.5)));
    ++runTime;
    EXPECT_FALSE(runTime.writeTime());
  }
  EXPECT_EQ(runTime.value(), 0.2);
  EXPECT_EQ(written, 1);  // endTime, not a write time: written at the stop

  c.stopAt = RunControl::StopAt::noWriteNow;
  RunTime noWrite = caseClock(c, [&] { ++written; });
  ASSERT_TRUE(noWrite.setDeltaT(limits(0.5)));
  ++noWrite;
  EXPECT_FALSE(noWrite.loop());
  EXPECT_EQ(written, 1);
}

TEST(RunTime, TheBenchClockHasNoWriteTimes) {
  RunTime clock(control(1.0, 0.01), std::numeric_limits<double>::infinity(), rest);
  for (int s = 0; s < 10; ++s) {
    ASSERT_TRUE(clock.setDeltaT(limits(0.015)));  // 0.003 s: would land on 0.01 with writes
    ++clock;
    EXPECT_DOUBLE_EQ(clock.deltaT(), 0.003);
    EXPECT_FALSE(clock.writeTime());
  }
  EXPECT_TRUE(clock.loop());
  RunTime toTime(control(1.0, 0.01), 0.005, rest);
  int steps = 0;
  for (; toTime.loop(); ++steps) {
    ASSERT_TRUE(toTime.setDeltaT(limits(0.015)));
    ++toTime;
  }
  EXPECT_EQ(steps, 2);
  EXPECT_EQ(toTime.value(), 0.005);
}

}  // namespace
