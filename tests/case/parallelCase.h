#pragma once
// Helpers of the tests of sphFoam -parallel (doc/parallel.md section 2.4): decompose a case, run
// it under mpirun, compare its reconstructed times with a serial run's.
#include <array>
#include <functional>
#include <string>

#include <fmt/format.h>

#include "caseRunner.h"

namespace sph::test {

// decomposePar -force on c with that system/decomposeParDict.
inline void decomposeWith(const Case& c, const std::string& decomposeParDict, const std::string& options = "") {
  writeText(c.dir() / "system" / "decomposeParDict", decomposeParDict);
  const RunResult r = c.run("decomposePar", 1, "-force " + options);
  ASSERT_EQ(r.exitCode, 0) << r.errors;
}

// method simple, n_x x n_y x n_z.
inline void decompose(const Case& c, const std::array<int, 3>& n, const std::string& options = "") {
  decomposeWith(c,
            fmt::format("numberOfSubdomains: {}\nmethod: simple\nsimpleCoeffs:\n  n: [{}, {}, {}]\n",
                        n[0] * n[1] * n[2], n[0], n[1], n[2]),
            options);
}

// mpirun -np ranks sphFoam -parallel [options] on c, one thread a rank; -q: without mpirun's
// own lines about a rank's non-zero exit, only the solver's.
inline RunResult runParallel(const Case& c, int ranks, const std::string& options = "") {
  return runShell(fmt::format("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 {} "
                              "-q --oversubscribe -np {} -x OMP_NUM_THREADS=1 {} -parallel {} -case {}",
                              SPH_MPIEXEC, ranks, applicationPath("sphFoam").string(), options,
                              c.dir().string()),
                  c.dir() / "log.sphFoam.parallel", c.dir() / "err.sphFoam.parallel");
}

// Every time directory of serial after `from`, particles and clock, in joined (reconstructed),
// and energy.dat; compared as bytes, reported without them (a file is a megabyte).
inline void expectSameTimes(const Case& serial, const Case& joined, double from, const std::string& what) {
  int compared = 0;
  for (const auto& t : serial.times()) {
    if (t.value <= from + 1e-12) continue;
    ++compared;
    EXPECT_TRUE(readText(joined.dir() / t.name / "particles.vtp") == readText(serial.dir() / t.name / "particles.vtp"))
        << what << ": particles.vtp of " << t.name << " differs from the serial run's";
    EXPECT_TRUE(readText(joined.dir() / t.name / "uniform" / "time") == readText(serial.dir() / t.name / "uniform" / "time"))
        << what << ": uniform/time of " << t.name;
  }
  EXPECT_GT(compared, 0) << what;
  const fs::path energy = fs::path("postProcessing") / "energy" / serial.times().front().name / "energy.dat";
  EXPECT_TRUE(readText(joined.dir() / energy) == readText(serial.dir() / energy))
      << what << ": " << energy.string() << " differs from the serial run's";
}

// A tutorial shortened to endTime, written twice, set up by configure (dictionary entries, before
// preProcess): its serial run, and its start (before the run) for copies.
struct Prepared {
  Case serial, start;
};

inline Prepared prepare(const std::string& tutorial, double endTime, const std::string& prefix,
                        const std::function<void(const Case&)>& configure = {}) {
  Case serial(tutorial, prefix + "_serial");
  serial.runUntil(endTime, endTime / 2);
  if (configure) configure(serial);
  EXPECT_EQ(serial.run("preProcess").exitCode, 0) << tutorial;
  Case start(serial, prefix + "_start");
  const RunResult r = serial.run("sphFoam");
  EXPECT_EQ(r.exitCode, 0) << tutorial << ": " << r.errors;
  return {std::move(serial), std::move(start)};
}

// start (a case before its run) decomposed n_x x n_y x n_z, run on that many ranks and
// reconstructed, in its copy `<prefix>_<n>`, against serial (the same case, run serially): every
// written time the same bytes. Returns the parallel run's output.
inline RunResult expectParallelRunIsSerial(const Case& start, const Case& serial,
                                           const std::array<int, 3>& n, const std::string& prefix) {
  const int ranks = n[0] * n[1] * n[2];
  const std::string what = fmt::format("{} ranks ({} x {} x {})", ranks, n[0], n[1], n[2]);
  Case c(start, fmt::format("{}_{}x{}x{}", prefix, n[0], n[1], n[2]));
  decompose(c, n);
  const RunResult r = runParallel(c, ranks);
  EXPECT_EQ(r.exitCode, 0) << what << ": " << r.errors;
  if (r.exitCode != 0) return r;
  EXPECT_EQ(c.run("reconstructPar").exitCode, 0) << what;
  expectSameTimes(serial, c, 0.0, what);
  return r;
}

}  // namespace sph::test
