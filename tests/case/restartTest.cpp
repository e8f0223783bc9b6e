// A restart from a time directory continues exactly as the uninterrupted run, and the output
// is the same byte for byte on every run and for any number of threads.
#include "caseRunner.h"

namespace sph::test {

namespace {

Case wetBedTo(const std::string& name, double endTime) {
  Case c("wetDamBreak", name);
  c.set("system/controlDict", "endTime", std::to_string(endTime));
  c.set("system/controlDict", "writeInterval", "0.05");
  return c;
}

}  // namespace

TEST(Restart, RestartFromPointOneGivesTheSameStateAtPointTwo) {
  Case full = wetBedTo("restart_full", 0.2);
  ASSERT_EQ(full.run("preProcess").exitCode, 0);
  ASSERT_EQ(full.run("sphFoam").exitCode, 0);

  // Keep 0 .. 0.1, drop the later directories, and restart from the latest (0.1).
  Case restarted(full, "restart_from_0.1");
  for (const auto& t : restarted.times()) {
    if (t.value > 0.1 + 1e-9) fs::remove_all(restarted.dir() / t.name);
  }
  const RunResult r = restarted.run("sphFoam");
  ASSERT_EQ(r.exitCode, 0) << r.errors;
  EXPECT_NE(r.output.find("Starting time loop at t = 0.1"), std::string::npos);
  for (const std::string t : {"0.15", "0.2"}) {
    EXPECT_EQ(readText(full.dir() / t / "particles.vtp"), readText(restarted.dir() / t / "particles.vtp"))
        << "particles.vtp at " << t << " differs after restart";
    EXPECT_EQ(readText(full.dir() / t / "uniform" / "time"), readText(restarted.dir() / t / "uniform" / "time"));
  }
}

TEST(Determinism, SameOutputOnRepeatedRunsAndAnyThreadCount) {
  std::vector<std::string> outputs;
  for (const auto& [name, threads] : std::vector<std::pair<std::string, int>>{
           {"determinism_2threads_a", 2}, {"determinism_2threads_b", 2}, {"determinism_1thread", 1}}) {
    Case c = wetBedTo(name, 0.1);
    ASSERT_EQ(c.run("preProcess").exitCode, 0);
    ASSERT_EQ(c.run("sphFoam", threads).exitCode, 0);
    outputs.push_back(readText(c.dir() / "0.1" / "particles.vtp"));
    ASSERT_GT(outputs.back().size(), 1000u);
  }
  EXPECT_EQ(outputs[0], outputs[1]) << "two runs with 2 threads differ";
  EXPECT_EQ(outputs[0], outputs[2]) << "1 and 2 threads differ";
}

}  // namespace sph::test
