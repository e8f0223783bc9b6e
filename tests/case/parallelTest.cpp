// sphFoam -parallel (doc/parallel.md section 2.4): a decomposed case run with mpirun on 1 to 4
// ranks (more ranks than cores: --oversubscribe), joined by reconstructPar, is the serial run
// byte for byte at every written time: the wet bed with its moving gate and a 3D block; so is a
// restart, in parallel and from a reconstructed time on another number of ranks; SIGTERM stops
// every rank at the same step, and a rank killed leaves every written time readable; the function
// objects write the serial run's files. What it does not run yet, and a decomposition that does
// not fit mpirun's ranks, are one line and no file changed.
#include <map>
#include <regex>
#include <string>

#include <fmt/format.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPPolyDataReader.h>

#include "breakdownCases.h"
#include "caseRunner.h"
#include "io/timeDirectories.h"
#include "parallelCase.h"

namespace sph::test {

namespace {

// The wet bed to 0.05 s, written every 0.01 s, without function objects (not run in parallel
// yet): about 700 steps.
Case wetBed(const std::string& name) {
  Case c("wetDamBreak", name);
  c.runUntil(0.05, 0.01);
  c.set("system/controlDict", "functions", "{}");
  return c;
}

// Every file under dir with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().filename().string().rfind("log.", 0) != 0 &&
        entry.path().filename().string().rfind("err.", 0) != 0)
      files[fs::relative(entry.path(), dir).string()] = readText(entry.path());
  return files;
}

}  // namespace

TEST(Parallel, WetBedEqualsTheSerialRunBitForBitOnOneToFourRanks) {
  Case serial = wetBed("parallel_wetBed_serial");
  ASSERT_EQ(serial.run("preProcess").exitCode, 0);
  Case start(serial, "parallel_wetBed_start");  // 0/ only
  ASSERT_EQ(serial.run("sphFoam").exitCode, 0);
  for (const std::array<int, 3> n : {std::array{1, 1, 1}, {2, 1, 1}, {3, 1, 1}, {2, 1, 2}, {4, 1, 1}}) {
    const int ranks = n[0] * n[1] * n[2];
    const RunResult r = expectParallelRunIsSerial(start, serial, n, "parallel_wetBed");
    EXPECT_NE(r.output.find(fmt::format("Parallel: {} ranks, 4535 particles", ranks)), std::string::npos) << r.output;
    // A refresh travels between neighbours only: along one axis, each box to the one beside it
    // (the boxes are wider than the halo).
    if (n[1] * n[2] == 1)
      EXPECT_NE(r.output.find(fmt::format("each {} messages", 2 * (ranks - 1))), std::string::npos) << r.output;
    // Only rank 0 prints: one banner.
    EXPECT_EQ(r.output.find("Application : sphFoam", r.output.find("Application : sphFoam") + 1),
              std::string::npos) << ranks << " ranks";
  }
}

TEST(Parallel, BlockIn3DEqualsTheSerialRunBitForBit) {
  Case serial("", "stillWater3D", "parallel_block3D_serial");
  serial.runUntil(0.04, 0.02);
  ASSERT_EQ(serial.run("preProcess").exitCode, 0);
  Case start(serial, "parallel_block3D_start");
  ASSERT_EQ(serial.run("sphFoam").exitCode, 0);
  for (const std::array<int, 3> n : {std::array{2, 2, 1}, {1, 1, 3}})
    expectParallelRunIsSerial(start, serial, n, "parallel_block3D");
}

// A parallel run stopped at 0.03 s and started again goes on as the serial run; so does one
// reconstructed at 0.03 s and decomposed again for another number of ranks.
TEST(Parallel, RestartsEqualTheSerialRunOnTheSameOrAnotherNumberOfRanks) {
  Case serial = wetBed("parallel_restart_serial");
  ASSERT_EQ(serial.run("preProcess").exitCode, 0);
  Case start(serial, "parallel_restart_start");
  ASSERT_EQ(serial.run("sphFoam").exitCode, 0);

  Case c(start, "parallel_restart");
  c.set("system/controlDict", "endTime", "0.03");
  decompose(c, {2, 1, 1});
  ASSERT_EQ(runParallel(c, 2).exitCode, 0);
  c.set("system/controlDict", "endTime", "0.05");
  const RunResult again = runParallel(c, 2);
  ASSERT_EQ(again.exitCode, 0) << again.errors;
  EXPECT_NE(again.output.find("Starting time loop at t = 0.03"), std::string::npos) << again.output;
  // Post-processing reads the case's own times: before reconstructPar it says so.
  {
    Case decomposedOnly(c, "parallel_restart_decomposedOnly");
    for (const auto& t : decomposedOnly.times()) fs::remove_all(decomposedOnly.dir() / t.name);
    const RunResult front = decomposedOnly.run("waveFront", 1);
    EXPECT_EQ(front.exitCode, 1);
    EXPECT_NE(front.errors.find("the case is decomposed (processor0 ...): run reconstructPar first"),
              std::string::npos) << front.errors;
  }
  ASSERT_EQ(c.run("reconstructPar").exitCode, 0);
  expectSameTimes(serial, c, 0.0, "2 ranks, restarted at 0.03 s");

  Case other(start, "parallel_restart_otherRanks");
  other.set("system/controlDict", "endTime", "0.03");
  decompose(other, {3, 1, 1});
  ASSERT_EQ(runParallel(other, 3).exitCode, 0);
  ASSERT_EQ(other.run("reconstructPar", 1, "-latestTime").exitCode, 0);
  other.set("system/controlDict", "endTime", "0.05");
  decompose(other, {2, 1, 2}, "-latestTime");
  const RunResult four = runParallel(other, 4);
  ASSERT_EQ(four.exitCode, 0) << four.errors;
  ASSERT_EQ(other.run("reconstructPar").exitCode, 0);
  expectSameTimes(serial, other, 0.03, "3 ranks to 0.03 s, then 4 from the reconstructed time");
}

namespace {

// postProcessing/balance/<start>/balance.dat: Time step imbalance rebalanced imbalanceAfter.
DataTable balance(const Case& c, const std::string& start) {
  return readDataTable(c.dir() / "postProcessing" / "balance" / start / "balance.dat");
}

double largestImbalance(const DataTable& rows) {
  double most = 0.0;
  for (std::size_t k = 0; k < rows.rows.size(); ++k) most = std::max(most, rows.value(k, "imbalance"));
  return most;
}

}  // namespace

// Rebalancing (doc/parallel.md 2.5): the wet bed to 0.3 s on 3 ranks, decomposed by RCB, whose
// water runs downstream out of the reservoir's subdomain. Without rebalancing the most loaded
// rank holds 1.25 times the mean by then; with a threshold of 1.02 Zoltan draws new boxes many
// times, each within its tolerance (1.01), the imbalance stays near the threshold, and the
// particles are the serial run's bit for bit, also across a restart from boxes rebalanced.
TEST(Parallel, RebalancingKeepsTheLoadEvenAndTheSerialRunsBits) {
  Case serial("wetDamBreak", "parallel_rebalance_serial");
  serial.runUntil(0.3, 0.05);
  serial.set("system/controlDict", "functions", "{}");
  ASSERT_EQ(serial.run("preProcess").exitCode, 0);
  Case start(serial, "parallel_rebalance_start");
  ASSERT_EQ(serial.run("sphFoam").exitCode, 0);
  const std::string rcb = "numberOfSubdomains: 3\nmethod: rcb\nrebalance:\n";

  Case fixed(start, "parallel_rebalance_none");
  decomposeWith(fixed, rcb + "  method: none\n");
  ASSERT_EQ(runParallel(fixed, 3).exitCode, 0);
  const DataTable drifting = balance(fixed, "0");
  ASSERT_FALSE(drifting.rows.empty());
  EXPECT_GT(largestImbalance(drifting), 1.2);
  for (std::size_t k = 0; k < drifting.rows.size(); ++k)
    EXPECT_EQ(drifting.value(k, "rebalanced"), 0.0) << "rebalanced at " << drifting.text(k, "Time");

  Case c(start, "parallel_rebalance");
  decomposeWith(c, rcb + "  imbalance: 1.02\n");
  c.set("system/controlDict", "endTime", "0.2");
  ASSERT_EQ(runParallel(c, 3).exitCode, 0);
  c.set("system/controlDict", "endTime", "0.3");
  const RunResult again = runParallel(c, 3);
  ASSERT_EQ(again.exitCode, 0) << again.errors;
  int rebalances = 0;
  for (const std::string& from : {"0", "0.2"}) {
    const DataTable rows = balance(c, from);
    ASSERT_FALSE(rows.rows.empty()) << from;
    // Checked at each repartition (a few steps apart), the load drifts past the threshold by at
    // most what it gains between two: under 0.011 in the run without rebalancing, at 1.2.
    EXPECT_LT(largestImbalance(rows), 1.03) << "from " << from;
    for (std::size_t k = 0; k < rows.rows.size(); ++k) {
      if (rows.value(k, "rebalanced") == 0.0) continue;
      ++rebalances;
      EXPECT_GT(rows.value(k, "imbalance"), 1.02) << "rebalanced at " << rows.text(k, "Time") << " below the threshold";
      EXPECT_LE(rows.value(k, "imbalanceAfter"), 1.01) << "Zoltan's boxes at " << rows.text(k, "Time") << " beyond its tolerance";
    }
  }
  EXPECT_GE(rebalances, 5);
  EXPECT_EQ(c.run("reconstructPar").exitCode, 0);
  expectSameTimes(serial, c, 0.0, "3 ranks rebalanced, restarted at 0.2 s");
}

namespace {

// serial's start copied as c, both set up to break down, run serially and on n ranks: the
// parallel run stops as the serial one, with its exit code 2 and its stderr line (the time, the
// step, the particle, the likely cause); the same last good state (reconstructed) and energy.dat;
// and the broken state, gathered, in the same <time>.failed/, to the byte.
void expectTheSerialRunsBreakdown(const Case& serial, const Case& c, const std::array<int, 3>& n,
                                  const std::string& what) {
  const RunResult alone = serial.run("sphFoam");
  ASSERT_EQ(alone.exitCode, 2) << alone.errors;
  decompose(c, n);
  const RunResult r = runParallel(c, n[0] * n[1] * n[2]);
  EXPECT_EQ(r.exitCode, 2) << what << ": " << r.errors;
  EXPECT_EQ(r.errors, alone.errors) << what;
  ASSERT_EQ(c.run("reconstructPar").exitCode, 0) << what;
  EXPECT_EQ(c.times().back().name, serial.times().back().name) << what;
  expectSameTimes(serial, c, 0.0, what);
  int failed = 0;
  for (const auto& e : fs::directory_iterator(serial.dir())) {
    const std::string name = e.path().filename().string();
    if (name.size() < 7 || name.substr(name.size() - 7) != ".failed") continue;
    ++failed;
    for (const char* file : {"particles.vtp", "uniform/time"})
      EXPECT_TRUE(fs::exists(c.dir() / name / file) && readText(c.dir() / name / file) == readText(e.path() / file))
          << what << ": " << name << "/" << file << " is not the serial run's";
  }
  EXPECT_EQ(failed, 1) << what;
}

}  // namespace

// The breakdown diagnosis under -parallel (doc/parallel.md 2.4) as in the serial run
// (doc/design.md 8.3), for each kind of breakdown: a fixed step 50 times the stable one breaks
// the wet bed's densities within two steps (3 ranks); a gate yanked at 60 m/s collapses the
// stable step below its floor (2 ranks: the limiting particle is a moving one near a border);
// the wet bed without viscosity gains energy past 0.4% (2 ranks, the check at a write time).
TEST(Parallel, BreakdownsAreDiagnosedAsInTheSerialRun) {
  {
    Case serial = wetBed("parallel_breakdown_serial");
    serial.set("system/controlDict", "adjustTimeStep", "false");
    serial.set("system/controlDict", "deltaT", "0.004");
    ASSERT_EQ(serial.run("preProcess").exitCode, 0);
    expectTheSerialRunsBreakdown(serial, Case(serial, "parallel_breakdown"), {3, 1, 1}, "a fixed step");
  }
  {
    Case serial = collapsingStepCase("parallel_collapse_serial");  // function objects on
    ASSERT_EQ(serial.run("preProcess").exitCode, 0);
    expectTheSerialRunsBreakdown(serial, Case(serial, "parallel_collapse"), {2, 1, 1}, "a collapsed step");
  }
  {
    Case serial = energyGrowthCase("parallel_energyGrowth_serial");
    ASSERT_EQ(serial.run("preProcess").exitCode, 0);
    expectTheSerialRunsBreakdown(serial, Case(serial, "parallel_energyGrowth"), {2, 1, 1}, "energy growth");
  }
}

// A start state that is not sound is bad input under -parallel too (exit 1, one line naming the
// processor directory's file that holds the broken particle), and changes no file.
TEST(Parallel, UnsoundStartStateIsBadInput) {
  Case c = wetBed("parallel_unsoundStart");
  c.set("system/sphSchemes", "densityLimits", "[0.999, 1.0001]");
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  decompose(c, {2, 1, 1});
  const auto before = snapshot(c.dir());
  const RunResult r = runParallel(c, 2);
  EXPECT_EQ(r.exitCode, 1) << r.errors;
  EXPECT_EQ(std::count(r.errors.begin(), r.errors.end(), '\n'), 1) << r.errors;
  EXPECT_NE(r.errors.find("/particles.vtp: the start state is not sound: density"), std::string::npos) << r.errors;
  EXPECT_NE(r.errors.find("processor"), std::string::npos) << r.errors;
  EXPECT_TRUE(snapshot(c.dir()) == before);
}

// ParaView opens a decomposed case as one (doc/parallel.md 2.5): the case's particles.pvd lists
// processors/<time>/particles.pvtp for every time written in parallel; VTK's parallel reader
// (ParaView's) reads each as the serial run's particles of that time; purgeWrite purges them
// with the processors' times; after reconstructPar the list names the joined files.
TEST(Parallel, ParaViewOpensTheDecomposedCaseAsOne) {
  Case serial = wetBed("parallel_pvtp_serial");
  serial.set("system/controlDict", "purgeWrite", "3");
  ASSERT_EQ(serial.run("preProcess").exitCode, 0);
  Case c(serial, "parallel_pvtp");
  ASSERT_EQ(serial.run("sphFoam").exitCode, 0);
  decompose(c, {3, 1, 1});
  ASSERT_EQ(runParallel(c, 3).exitCode, 0);
  const std::string pvd = readText(c.dir() / "particles.pvd");
  EXPECT_NE(pvd.find("file=\"0/particles.vtp\""), std::string::npos) << pvd;
  int summaries = 0;
  for (const auto& t : io::listTimeDirectories(c.dir() / "processors")) {
    ++summaries;
    EXPECT_NE(pvd.find(fmt::format("file=\"processors/{}/particles.pvtp\"", t.name)), std::string::npos) << pvd;
    vtkNew<vtkXMLPPolyDataReader> reader;
    reader->SetFileName((c.dir() / "processors" / t.name / "particles.pvtp").c_str());
    reader->Update();
    vtkPolyData* joined = reader->GetOutput();
    const io::ParticleFileData expected = serial.particles(t.name);
    ASSERT_EQ(joined->GetNumberOfPoints(), static_cast<vtkIdType>(expected.size())) << t.name;
    vtkDataArray* id = joined->GetPointData()->GetArray("id");  // ids below 2^53: exact as doubles
    auto* density = vtkDoubleArray::SafeDownCast(joined->GetPointData()->GetArray("density"));
    ASSERT_TRUE(id && density && joined->GetPointData()->GetArray("referencePosition")) << t.name;
    std::map<std::int64_t, double> byId;
    for (vtkIdType i = 0; i < joined->GetNumberOfPoints(); ++i) byId[static_cast<std::int64_t>(id->GetComponent(i, 0))] = density->GetValue(i);
    ASSERT_EQ(byId.size(), expected.size()) << t.name << ": an id twice";
    for (std::size_t i = 0; i < expected.size(); ++i)
      ASSERT_EQ(byId[expected.id[i]], expected.density[i]) << t.name << ", particle " << expected.id[i];
  }
  EXPECT_EQ(summaries, 3);  // purgeWrite 3: the last three times
  EXPECT_TRUE(fs::exists(c.dir() / "processors" / "0.05"));
  ASSERT_EQ(c.run("reconstructPar").exitCode, 0);
  const std::string joinedPvd = readText(c.dir() / "particles.pvd");
  EXPECT_EQ(joinedPvd.find(".pvtp"), std::string::npos) << joinedPvd;
  EXPECT_NE(joinedPvd.find("file=\"0.05/particles.vtp\""), std::string::npos) << joinedPvd;
}

// The function objects run on rank 0 on the state of all ranks, where they are due: the wet
// bed's waveFront at every write and probes at every step write the serial run's files.
TEST(Parallel, FunctionObjectsWriteWhatTheSerialRunWrites) {
  Case serial("wetDamBreak", "parallel_functions_serial");
  serial.runUntil(0.03, 0.01);
  serial.set("system/controlDict", "functions.gauge",
             "{type: probes, executeControl: timeStep, probeLocations: [[0.5, 0, 0.01]]}");
  ASSERT_EQ(serial.run("preProcess").exitCode, 0);
  Case c(serial, "parallel_functions");
  const RunResult s = serial.run("sphFoam");
  ASSERT_EQ(s.exitCode, 0) << s.errors;
  decompose(c, {3, 1, 1});
  const RunResult r = runParallel(c, 3);
  ASSERT_EQ(r.exitCode, 0) << r.errors;
  for (const std::string file : {"waveFront/0/waveFront.dat", "gauge/0/p", "gauge/0/U"}) {
    const fs::path path = fs::path("postProcessing") / file;
    ASSERT_TRUE(fs::exists(c.dir() / path)) << path;
    // The header names the case (its directory): the rest is the serial run's to the byte.
    const auto body = [](const std::string& text) {
      return text.rfind("# ", 0) == 0 && text.find(" of case ") < text.find('\n')
                 ? text.substr(text.find('\n'))
                 : text;
    };
    EXPECT_TRUE(body(readText(c.dir() / path)) == body(readText(serial.dir() / path))) << path << " differs";
  }
  EXPECT_FALSE(fs::exists(c.dir() / "processor1" / "postProcessing"));
}

// SIGTERM to mpirun (which passes it to the ranks) stops every rank at the same step, each
// writing that time, which reconstructPar joins.
TEST(Parallel, SigtermStopsEveryRankAtTheSameStep) {
  Case c = wetBed("parallel_sigterm");
  c.set("system/controlDict", "endTime", "1.5");
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  decompose(c, {2, 1, 1});
  const std::string command = fmt::format(
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 {} -q --oversubscribe -np 2 -x "
      "OMP_NUM_THREADS=1 {} -parallel -case {} > {} 2>&1 & pid=$!; sleep 3; kill -TERM $pid; wait $pid",
      SPH_MPIEXEC, applicationPath("sphFoam").string(), c.dir().string(),
      (c.dir() / "log.sigterm").string());
  std::system(command.c_str());
  const std::string log = readText(c.dir() / "log.sigterm");
  ASSERT_NE(log.find("Stopped by signal 15"), std::string::npos) << log;
  const auto times0 = io::listTimeDirectories(c.dir() / "processor0");
  const auto times1 = io::listTimeDirectories(c.dir() / "processor1");
  ASSERT_FALSE(times0.empty());
  EXPECT_EQ(times0.back().name, times1.back().name);
  EXPECT_GT(times0.back().value, 0.0);
  EXPECT_LT(times0.back().value, 1.5);
  EXPECT_EQ(c.run("reconstructPar", 1, "-latestTime").exitCode, 0);
  EXPECT_TRUE(fs::exists(c.dir() / times0.back().name / "particles.vtp"));
}

// runTimeModifiable under -parallel (doc/parallel.md 2.4): rank 0 reads an edit of controlDict
// and every rank applies it at the same step. The wet bed started to 1.5 s and, once 0.01 s is
// written, cut to endTime 0.05: the serial run to 0.05 s, to the byte; started again and told
// stopAt writeNow: every rank writes the same step's time, which reconstructPar joins.
TEST(Parallel, ControlDictEditsReachEveryRankAtTheSameStep) {
  Case serial = wetBed("parallel_edit_serial");
  ASSERT_EQ(serial.run("preProcess").exitCode, 0);
  Case start(serial, "parallel_edit_start");
  ASSERT_EQ(serial.run("sphFoam").exitCode, 0);
  start.set("system/controlDict", "endTime", "1.5");
  start.set("system/controlDict", "stopAt", "endTime");
  const auto runEditing = [&](const Case& c, const std::string& edit) {
    decompose(c, {2, 1, 1});
    const std::string command = fmt::format(
        "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 {} -q --oversubscribe -np 2 -x "
        "OMP_NUM_THREADS=1 {} -parallel -case {} > {} 2>&1 & pid=$!; "
        "while [ ! -f {}/processor0/0.01/uniform/time ] && kill -0 $pid 2>/dev/null; do sleep 0.01; done; "
        "sed -i '{}' {}/system/controlDict; wait $pid",
        SPH_MPIEXEC, applicationPath("sphFoam").string(), c.dir().string(), (c.dir() / "log.edit").string(),
        c.dir().string(), edit, c.dir().string());
    const int status = std::system(command.c_str());
    return std::pair{WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(c.dir() / "log.edit")};
  };
  {
    Case c(start, "parallel_edit_endTime");
    const auto [code, log] = runEditing(c, "s/^endTime:.*/endTime: 0.05/");
    ASSERT_EQ(code, 0) << log;
    EXPECT_NE(log.find("Re-read"), std::string::npos) << log;
    ASSERT_EQ(c.run("reconstructPar").exitCode, 0);
    EXPECT_EQ(c.times().back().name, "0.05");
    expectSameTimes(serial, c, 0.0, "2 ranks, endTime edited while running");
  }
  {
    Case c(start, "parallel_edit_writeNow");
    const auto [code, log] = runEditing(c, "s/^stopAt:.*/stopAt: writeNow/");
    ASSERT_EQ(code, 0) << log;
    std::smatch stopped;
    ASSERT_TRUE(std::regex_search(log, stopped, std::regex("stopAt writeNow: stopped at t = ([0-9.e+-]+)"))) << log;
    const double t = std::stod(stopped[1]);
    EXPECT_GT(t, 0.01);
    EXPECT_LT(t, 1.5) << "not stopped by the edit";
    const auto times0 = io::listTimeDirectories(c.dir() / "processor0");
    const auto times1 = io::listTimeDirectories(c.dir() / "processor1");
    ASSERT_FALSE(times0.empty());
    EXPECT_EQ(times0.back().name, io::timeName(t));
    EXPECT_EQ(times1.back().name, times0.back().name);
    ASSERT_EQ(c.run("reconstructPar", 1, "-latestTime").exitCode, 0);
    EXPECT_EQ(c.particles(times0.back().name).time, t);
  }
}

// A log per rank only on request (doc/parallel.md 2.4): by default only rank 0 prints (the
// run's log, with every rank's work summed up); with -logRanks each other rank writes its own
// to processor<rank>/log.sphFoam, and the run is the same. -logRanks alone is bad input.
TEST(Parallel, ALogPerRankOnlyOnRequest) {
  Case serial = wetBed("parallel_logRanks_serial");
  ASSERT_EQ(serial.run("preProcess").exitCode, 0);
  Case c(serial, "parallel_logRanks");
  ASSERT_EQ(serial.run("sphFoam").exitCode, 0);
  const RunResult bad = serial.run("sphFoam", 1, "-logRanks");
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.errors.find("-logRanks: only with -parallel"), std::string::npos) << bad.errors;
  decompose(c, {2, 1, 1});
  const RunResult quiet = runParallel(c, 2);
  ASSERT_EQ(quiet.exitCode, 0) << quiet.errors;
  EXPECT_NE(quiet.output.find("Computing its particles' steps: "), std::string::npos) << quiet.output;
  EXPECT_NE(quiet.output.find("This rank (0 of 2): "), std::string::npos) << quiet.output;
  EXPECT_EQ(quiet.output.find("This rank (1 of 2)"), std::string::npos) << quiet.output;
  EXPECT_FALSE(fs::exists(c.dir() / "processor1" / "log.sphFoam"));

  decompose(c, {2, 1, 1});
  const RunResult logged = runParallel(c, 2, "-logRanks");
  ASSERT_EQ(logged.exitCode, 0) << logged.errors;
  EXPECT_FALSE(fs::exists(c.dir() / "processor0" / "log.sphFoam"));
  const std::string rank1 = readText(c.dir() / "processor1" / "log.sphFoam");
  EXPECT_NE(rank1.find("the log of rank 1 of 2"), std::string::npos) << rank1;
  EXPECT_NE(rank1.find("Time = 0.05"), std::string::npos) << rank1;
  EXPECT_NE(rank1.find("This rank (1 of 2): "), std::string::npos) << rank1;
  EXPECT_EQ(logged.output.find("This rank (1 of 2)"), std::string::npos) << logged.output;
  ASSERT_EQ(c.run("reconstructPar").exitCode, 0);
  expectSameTimes(serial, c, 0.0, "2 ranks, -logRanks");
}

// A rank killed with SIGKILL mid-run (mpirun then ends the others) leaves every written time of
// every processor directory readable (each written under a temporary name and renamed), and
// reconstructPar joins the times they all hold.
TEST(Parallel, ARankKilledLeavesEveryWrittenTimeReadable) {
  Case c = wetBed("parallel_sigkill");
  c.set("system/controlDict", "endTime", "1.5");
  c.set("system/controlDict", "writeInterval", "0.002");
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  decompose(c, {2, 1, 1});
  const std::string command = fmt::format(
      "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 {} -q --oversubscribe -np 2 -x "
      "OMP_NUM_THREADS=1 {} -parallel -case {} > {} 2>&1 & pid=$!; sleep 3; "
      "pkill -KILL -n -f -- '-parallel -case {}'; wait $pid",
      SPH_MPIEXEC, applicationPath("sphFoam").string(), c.dir().string(),
      (c.dir() / "log.sigkill").string(), c.dir().string());
  std::system(command.c_str());
  std::size_t written = 0;
  for (const std::string processor : {"processor0", "processor1"}) {
    for (const auto& t : io::listTimeDirectories(c.dir() / processor)) {
      EXPECT_NO_THROW(io::readParticles(c.dir() / processor / t.name / "particles.vtp"))
          << processor << "/" << t.name;
      ++written;
    }
  }
  EXPECT_GT(written, 4u);  // a few writes before the kill, and not to the end
  EXPECT_FALSE(fs::exists(c.dir() / "processor0" / "1.5"));
  const RunResult r = c.run("reconstructPar", 1, "-latestTime");
  EXPECT_EQ(r.exitCode, 0) << r.errors;
}

// Refusals: one line on stderr naming the file or the entry, exit code 1, no file changed.
TEST(Parallel, BadInputIsOneLineAndChangesNoFile) {
  Case c = wetBed("parallel_badInput");
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  const auto refused = [&](int ranks, const std::vector<std::string>& words) {
    const auto before = snapshot(c.dir());
    const RunResult r = runParallel(c, ranks);
    EXPECT_NE(r.exitCode, 0) << ranks << " ranks";
    EXPECT_EQ(std::count(r.errors.begin(), r.errors.end(), '\n'), 1) << r.errors;
    for (const std::string& w : words)
      EXPECT_NE(r.errors.find(w), std::string::npos) << "'" << w << "' missing from: " << r.errors;
    EXPECT_TRUE(snapshot(c.dir()) == before) << "a refused run changed a file";
  };
  refused(2, {"no processor0 for rank 0 of 2", "decomposePar"});
  decompose(c, {2, 1, 1});
  refused(3, {"holds subdomain 0 of 2, but this is rank 0 of mpirun -np 3"});
  c.set("system/controlDict", "functions", "{gauge: {type: probes, probeLocations: [[30, 0, 0.1]]}}");
  refused(2, {"probe point (30 0 0.1) is outside the domain"});
  c.set("system/controlDict", "functions", "{}");
  // A processor directory whose latest time the other lacks.
  fs::create_directories(c.dir() / "processor1" / "0.01");
  fs::copy(c.dir() / "processor1" / "0" / "particles.vtp", c.dir() / "processor1" / "0.01");
  refused(2, {"start from different times (0 to 0.01)"});
}

}  // namespace sph::test
