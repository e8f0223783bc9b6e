// PhaseClock (src/core/phaseClock.h): exclusive times per phase that add up to the wall
// time, and the table sphFoam prints read back as sphBench reads it.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/phaseClock.h"

namespace sph {
namespace {

using namespace std::chrono_literals;

TEST(PhaseClock, InnerScopesAreTakenOutOfTheOuterOne) {
  const auto start = PhaseClock::Clock::now();  // before the clock starts
  PhaseClock clock;
  {
    const auto step = clock.time(Phase::update);
    {
      const auto search = clock.time(Phase::neighbourSearch);
      std::this_thread::sleep_for(40ms);
    }
    const auto forces = clock.time(Phase::forces);  // ends with the update scope
    std::this_thread::sleep_for(20ms);
  }
  clock.settle();
  const double wall = std::chrono::duration<double>(PhaseClock::Clock::now() - start).count();
  // A sleep lasts at least its time; the update scope itself did almost nothing, and the
  // 60 ms slept inside it were charged to the inner phases.
  EXPECT_GE(clock.seconds(Phase::neighbourSearch), 0.040);
  EXPECT_GE(clock.seconds(Phase::forces), 0.020);
  EXPECT_LT(clock.seconds(Phase::update), clock.seconds(Phase::forces));
  // Every moment is charged to exactly one phase (the total to the rounding of its sum).
  EXPECT_LE(clock.total(), wall + 1e-9);
  EXPECT_GE(clock.total(), clock.seconds(Phase::neighbourSearch) + clock.seconds(Phase::forces));
}

TEST(PhaseClock, TableReadsBack) {
  PhaseClock clock;
  {
    const auto writes = clock.time(Phase::writes);
    std::this_thread::sleep_for(10ms);
  }
  clock.settle();
  const std::string log = "Wall time 1 s\n" + phaseTable(clock, 1e6) + "\nEnd\n";
  const auto seconds = readPhaseTable(log);
  ASSERT_EQ(seconds.size(), phaseNames.size()) << log;
  EXPECT_NEAR(seconds.at("writes"), clock.seconds(Phase::writes), 5e-4);
  EXPECT_EQ(seconds.at("forces"), 0.0);
  EXPECT_TRUE(readPhaseTable("no table here\n").empty());
}

}  // namespace
}  // namespace sph
