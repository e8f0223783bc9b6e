// The run controls a user relies on, each as README.md documents it (system/controlDict,
// "Exit codes", "Post-processing"): stopAt (also edited in a running solver, OpenFOAM's habit),
// startFrom and startTime, runTimeModifiable (writeInterval, endTime, writeFormat edited while
// sphFoam runs; a bad edit ignored; runTimeModifiable false), SIGINT and SIGTERM, maxDeltaT,
// every writeFormat and writeCompression, -case of every application, the -time selections of
// the post-processing utilities, and post-processing of a periodic case.
//
// The case is tutorials/stillWater at dx = 0.02 m (about 600 particles, a step of 3e-4 s), so
// each run takes a fraction of a second. A run that is edited or signalled while it runs is
// started in the background; every wait is bounded, and a run still going when its test ends
// is killed, so no test can hang.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <optional>
#include <regex>
#include <thread>

#include "caseRunner.h"

extern char** environ;

namespace sph::test {

namespace {

using namespace std::chrono_literals;

constexpr double writeInterval = 0.01;  // s: of the runs that are stopped while they run

// The still-water tank at dx = 0.02 m, preProcessed, to endTime writing every interval.
Case stillWater(const std::string& name, double endTime, double interval) {
  Case c("stillWater", "runControl_" + name);
  c.set("system/preProcessDict", "dx", "0.02");
  c.runUntil(endTime, interval);
  const RunResult r = c.run("preProcess");
  EXPECT_EQ(r.exitCode, 0) << r.errors;
  return c;
}

// The exact time of a time directory (uniform/time "value", 17 digits).
double exactTime(const Case& c, const std::string& name) {
  const std::string text = readText(c.dir() / name / "uniform" / "time");
  const auto at = text.find("value: ");
  if (at == std::string::npos) return std::nan("");
  return std::stod(text.substr(at + 7));
}

bool onGrid(double t, double interval) {
  return std::abs(t / interval - std::round(t / interval)) < 1e-6;
}

std::vector<std::string> timeNames(const Case& c) {
  std::vector<std::string> names;
  for (const auto& t : c.times()) names.push_back(t.name);
  return names;
}

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

// Edits keys of system/controlDict as an editor that saves through a new file and a rename
// does (no reader ever sees half a file).
void editControlDict(const Case& c, const std::vector<std::pair<std::string, std::string>>& keys) {
  const fs::path file = c.dir() / "system" / "controlDict";
  YAML::Node root = YAML::LoadFile(file.string());
  for (const auto& [key, value] : keys) root[key] = YAML::Load(value);
  YAML::Emitter out;
  out << root;
  const fs::path staged = file.string() + ".edit";
  writeText(staged, out.c_str());
  fs::rename(staged, file);
}

// The first capture of pattern in text, or "".
std::string firstMatch(const std::string& text, const std::string& pattern) {
  std::smatch m;
  return std::regex_search(text, m, std::regex(pattern)) ? m[1].str() : std::string();
}

// sphFoam on a case in the background (stdout to log.sphFoam, stderr to err.sphFoam).
class BackgroundRun {
 public:
  explicit BackgroundRun(const Case& c, int threads = Case::defaultThreads()) : case_(c) {
    const std::string app = applicationPath("sphFoam").string(), dir = c.dir().string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, (c.dir() / "log.sphFoam").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, (c.dir() / "err.sphFoam").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> words = {app, "-case", dir};
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    std::vector<std::string> env = {"OMP_NUM_THREADS=" + std::to_string(threads)};
    for (char** e = environ; *e; ++e) {
      if (std::string(*e).rfind("OMP_NUM_THREADS=", 0) != 0) env.emplace_back(*e);
    }
    std::vector<char*> envp;
    for (auto& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    const int spawned = posix_spawn(&pid_, app.c_str(), &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    EXPECT_EQ(spawned, 0) << "cannot start " << app;
    if (spawned != 0) pid_ = 0;
  }
  BackgroundRun(const BackgroundRun&) = delete;
  BackgroundRun& operator=(const BackgroundRun&) = delete;

  // A run still going when the test ends (a failed wait) is killed.
  ~BackgroundRun() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGCONT);
      kill(pid_, SIGKILL);
      waitpid(pid_, &status_, 0);
    }
  }

  // Polls until done() or the run ends or timeout; done()'s last answer.
  bool waitFor(const std::function<bool()>& done, std::chrono::seconds timeout = 30s) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      if (done()) return true;
      if (!running()) return done();
      std::this_thread::sleep_for(1ms);
    }
    return done();
  }

  // Until the time directory `name` is complete (renamed from its .tmp).
  bool waitForTime(const std::string& name) {
    return waitFor([&] { return fs::exists(case_.dir() / name / "uniform" / "time"); });
  }

  void signal(int s) const {
    if (pid_ > 0 && !exited_) kill(pid_, s);
  }

  // SIGSTOP, and waits (at most 5 s) until every thread has stopped, so that what is on disk
  // then stays as it is until resume().
  void pause() {
    signal(SIGSTOP);
    const fs::path tasks = fs::path("/proc") / std::to_string(pid_) / "task";
    waitFor(
        [&] {
          std::error_code ec;
          for (const auto& task : fs::directory_iterator(tasks, ec)) {
            const std::string stat = readText(task.path() / "stat");
            const auto state = stat.rfind(") ");  // the state follows the command's ')'
            if (state == std::string::npos || (stat[state + 2] != 'T' && stat[state + 2] != 't'))
              return false;
          }
          return !ec;
        },
        5s);
  }
  void resume() const { signal(SIGCONT); }

  // Its exit code; -1 if it did not end within timeout (it is killed then), 128 + the signal
  // if a signal ended it.
  int wait(std::chrono::seconds timeout = 60s) {
    waitFor([] { return false; }, timeout);
    if (running()) return -1;
    if (WIFEXITED(status_)) return WEXITSTATUS(status_);
    return WIFSIGNALED(status_) ? 128 + WTERMSIG(status_) : -1;
  }

  std::string log() const { return readText(case_.dir() / "log.sphFoam"); }
  std::string errors() const { return readText(case_.dir() / "err.sphFoam"); }

 private:
  bool running() {
    if (pid_ <= 0 || exited_) return false;
    if (waitpid(pid_, &status_, WNOHANG) == pid_) exited_ = true;
    return !exited_;
  }

  const Case& case_;
  pid_t pid_ = 0;
  int status_ = 0;
  bool exited_ = false;
};

// The latest time directory's value.
double latestTime(const Case& c) {
  const auto times = c.times();
  return times.empty() ? std::nan("") : times.back().value;
}

// A run stopped at time `stopped` (its latest time directory) continues from there exactly as an
// uninterrupted run: restarted to R, the first time on the write grid at least two intervals
// later, it has the same particles.vtp at R, byte for byte, as a fresh run of `fresh` (a copy
// of the same preProcessed case) to R.
void expectExactRestart(const Case& fresh, const Case& stoppedCase, const std::string& label) {
  const double stopped = latestTime(stoppedCase);
  const double R = (std::floor(stopped / writeInterval + 1e-9) + 2.0) * writeInterval;
  const std::string end = io::timeName(R);
  Case restarted(stoppedCase, stoppedCase.dir().filename().string() + "_restarted");
  editControlDict(restarted, {{"stopAt", "endTime"}, {"endTime", fmt::format("{}", R)}});
  const RunResult r = restarted.run("sphFoam");
  ASSERT_EQ(r.exitCode, 0) << label << ": " << r.errors;
  EXPECT_NE(r.output.find(fmt::format("Starting time loop at t = {}", exactTime(stoppedCase,
                                      stoppedCase.times().back().name))),
            std::string::npos)
      << label << ": the restart did not start from the stopped state";
  Case reference(fresh, stoppedCase.dir().filename().string() + "_uninterrupted");
  editControlDict(reference, {{"stopAt", "endTime"},
                              {"endTime", fmt::format("{}", R)},
                              {"writeInterval", fmt::format("{}", writeInterval)}});
  const RunResult u = reference.run("sphFoam");
  ASSERT_EQ(u.exitCode, 0) << u.errors;
  EXPECT_TRUE(readText(restarted.dir() / end / "particles.vtp") ==
              readText(reference.dir() / end / "particles.vtp"))
      << label << ": the restart from t = " << stopped << " differs at " << end
      << " from the uninterrupted run";
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// stopAt

// stopAt writeNow, edited into controlDict while sphFoam runs: it writes the state it has
// reached (not a write time of the grid, in general), stops with exit 0 long before endTime,
// and that state is a restart point that continues bitwise as the uninterrupted run.
TEST(StopAt, WriteNowEditedWhileRunningWritesTheCurrentState) {
  const Case fresh = stillWater("writeNow_fresh", 100, writeInterval);
  Case c(fresh, "runControl_writeNow");
  BackgroundRun run(c);
  ASSERT_TRUE(run.waitForTime("0.02")) << run.log();
  editControlDict(c, {{"stopAt", "writeNow"}});
  ASSERT_EQ(run.wait(), 0) << run.errors();
  const std::string log = run.log();
  const std::string stoppedAt = firstMatch(log, "stopAt writeNow: stopped at t = ([0-9.e+-]+)");
  ASSERT_FALSE(stoppedAt.empty()) << log;
  const double t = std::stod(stoppedAt);
  // The state of the stop is the latest time directory, with the exact time.
  const auto times = c.times();
  EXPECT_EQ(times.back().name, io::timeName(t)) << joined(timeNames(c));
  EXPECT_EQ(exactTime(c, times.back().name), t);
  EXPECT_EQ(c.particles(times.back().name).time, t);
  EXPECT_GE(t, 0.02);
  EXPECT_LT(t, 1.0) << "not stopped by the edit";
  EXPECT_NE(log.find("Re-read"), std::string::npos);
  expectExactRestart(fresh, c, "writeNow");
}

// stopAt noWriteNow: stops at the next step without writing: every time directory is a
// regular write time (on the 0.01 s grid), the last one before the time the log says it
// stopped at.
TEST(StopAt, NoWriteNowEditedWhileRunningStopsWithoutWriting) {
  Case c = stillWater("noWriteNow", 100, writeInterval);
  BackgroundRun run(c);
  ASSERT_TRUE(run.waitForTime("0.02")) << run.log();
  run.pause();  // the time directories on disk now bound where it is
  const double latest = latestTime(c);
  editControlDict(c, {{"stopAt", "noWriteNow"}});
  run.resume();
  ASSERT_EQ(run.wait(), 0) << run.errors();
  const std::string log = run.log();
  const std::string stoppedAt =
      firstMatch(log, "stopAt noWriteNow: stopped at t = ([0-9.e+-]+) without writing");
  ASSERT_FALSE(stoppedAt.empty()) << log;
  const double t = std::stod(stoppedAt);
  for (const auto& d : c.times()) {
    EXPECT_TRUE(onGrid(d.value, writeInterval)) << d.name << " is not a write time: written by the stop";
  }
  EXPECT_LE(latestTime(c), t);
  // It was at most two intervals past the latest directory when stopped (one write in flight).
  EXPECT_LE(latestTime(c), latest + 2 * writeInterval + 1e-9);
}

// stopAt nextWrite: runs on to the next write time, writes it and stops there.
TEST(StopAt, NextWriteEditedWhileRunningStopsAtTheNextWriteTime) {
  Case c = stillWater("nextWrite", 100, writeInterval);
  BackgroundRun run(c);
  ASSERT_TRUE(run.waitForTime("0.02")) << run.log();
  run.pause();
  const double latest = latestTime(c);
  editControlDict(c, {{"stopAt", "nextWrite"}});
  run.resume();
  ASSERT_EQ(run.wait(), 0) << run.errors();
  const std::string log = run.log();
  const std::string stoppedAt = firstMatch(log, "stopAt nextWrite: stopped at t = ([0-9.e+-]+)");
  ASSERT_FALSE(stoppedAt.empty()) << log;
  const double t = std::stod(stoppedAt);
  EXPECT_TRUE(onGrid(t, writeInterval)) << t;
  EXPECT_EQ(latestTime(c), std::stod(io::timeName(t))) << "the stop time is the last written";
  EXPECT_EQ(exactTime(c, c.times().back().name), t);
  // At most two intervals were done or in flight when stopped; the next write ends it.
  EXPECT_LE(t, latest + 3 * writeInterval + 1e-9);
  EXPECT_GT(t, latest - 1e-9);
}

// stopAt in controlDict from the start: endTime (the default) runs to endTime; nextWrite to
// the first write time; writeNow and noWriteNow stop before the first step (the start state is
// on disk already: nothing is written).
TEST(StopAt, FromTheStart) {
  const Case base = stillWater("stopAtStart", 0.03, writeInterval);
  const auto runWith = [&](const std::string& stopAt) {
    Case c(base, "runControl_stopAtStart_" + stopAt);
    c.set("system/controlDict", "stopAt", stopAt);
    const RunResult r = c.run("sphFoam");
    EXPECT_EQ(r.exitCode, 0) << stopAt << ": " << r.errors;
    return joined(timeNames(c));
  };
  EXPECT_EQ(runWith("endTime"), "0 0.01 0.02 0.03");
  EXPECT_EQ(runWith("nextWrite"), "0 0.01");
  EXPECT_EQ(runWith("writeNow"), "0");
  EXPECT_EQ(runWith("noWriteNow"), "0");
}

// ---------------------------------------------------------------------------------------------
// startFrom, startTime

// Each startFrom starts from the time directory README says (the log names the start), and
// the run from an earlier time writes the same states again; a startTime without its directory,
// or an endTime not after it, is one line and exit 1.
TEST(StartFrom, LatestFirstAndStartTime) {
  Case c = stillWater("startFrom", 0.06, 0.02);
  ASSERT_EQ(c.run("sphFoam").exitCode, 0);
  ASSERT_EQ(joined(timeNames(c)), "0 0.02 0.04 0.06");
  const fs::path last = c.dir() / "0.06" / "particles.vtp";
  const std::string at006 = readText(last);
  const auto written = fs::last_write_time(last);

  // latestTime (the default) at endTime: nothing to do, exit 0, nothing rewritten.
  RunResult r = c.run("sphFoam");
  EXPECT_EQ(r.exitCode, 0) << r.errors;
  EXPECT_NE(r.output.find("nothing to do"), std::string::npos) << r.output;
  EXPECT_EQ(fs::last_write_time(last), written);

  // firstTime: from 0 again, the same states (the run is deterministic).
  c.set("system/controlDict", "startFrom", "firstTime");
  r = c.run("sphFoam");
  EXPECT_EQ(r.exitCode, 0) << r.errors;
  EXPECT_NE(r.output.find("Starting time loop at t = 0 "), std::string::npos);
  EXPECT_TRUE(readText(c.dir() / "0.06" / "particles.vtp") == at006);

  // startTime 0.02: from that directory; again the same state at 0.06.
  c.set("system/controlDict", "startFrom", "startTime");
  c.set("system/controlDict", "startTime", "0.02");
  r = c.run("sphFoam");
  EXPECT_EQ(r.exitCode, 0) << r.errors;
  EXPECT_NE(r.output.find("Starting time loop at t = 0.02 "), std::string::npos) << r.output;
  EXPECT_TRUE(readText(c.dir() / "0.06" / "particles.vtp") == at006);

  // startTime that is not a time directory: one line naming the key and the time, exit 1.
  c.set("system/controlDict", "startTime", "0.03");
  r = c.run("sphFoam");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.errors.find("startTime: no time directory 0.03"), std::string::npos) << r.errors;
  EXPECT_EQ(std::count(r.errors.begin(), r.errors.end(), '\n'), 1) << r.errors;

  // endTime not after startTime: refused.
  c.set("system/controlDict", "startTime", "0.06");
  r = c.run("sphFoam");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.errors.find("endTime: must be after startTime"), std::string::npos) << r.errors;

  // latestTime with a later endTime continues from the latest time.
  c.set("system/controlDict", "startFrom", "latestTime");
  c.set("system/controlDict", "endTime", "0.08");
  r = c.run("sphFoam");
  EXPECT_EQ(r.exitCode, 0) << r.errors;
  EXPECT_NE(r.output.find("Starting time loop at t = 0.06 "), std::string::npos) << r.output;
  EXPECT_EQ(joined(timeNames(c)), "0 0.02 0.04 0.06 0.08");
}

// ---------------------------------------------------------------------------------------------
// runTimeModifiable

// writeInterval, endTime and writeFormat edited while sphFoam runs take effect: the times
// written after the edit follow the new interval, the run ends at the new endTime (the old one,
// 100 s, would not end within the test's timeout), and they are written in ascii.
TEST(RunTimeModifiable, WriteIntervalEndTimeAndWriteFormatTakeEffect) {
  Case c = stillWater("modifiable", 100, writeInterval);
  BackgroundRun run(c);
  ASSERT_TRUE(run.waitForTime("0.02")) << run.log();
  run.pause();
  // It is at most two intervals past the latest directory (one write may be in flight), and
  // writes up to there may still follow the old settings.
  const double latest = latestTime(c), before = latest + 2 * writeInterval;
  const double newInterval = 0.05;
  const double newEnd = (std::ceil(before / newInterval + 1e-9) + 2.0) * newInterval;
  editControlDict(c, {{"writeInterval", fmt::format("{}", newInterval)},
                      {"endTime", fmt::format("{}", newEnd)},
                      {"writeFormat", "ascii"}});
  run.resume();
  ASSERT_EQ(run.wait(), 0) << run.errors();
  EXPECT_NE(run.log().find(fmt::format("Re-read {}: endTime = {}, writeInterval = {}",
                                       (c.dir() / "system" / "controlDict").string(), newEnd,
                                       newInterval)),
            std::string::npos)
      << run.log();
  const auto times = c.times();
  ASSERT_FALSE(times.empty());
  EXPECT_EQ(times.back().name, io::timeName(newEnd)) << joined(timeNames(c));
  int after = 0;
  for (const auto& t : times) {
    const std::string file = readText(c.dir() / t.name / "particles.vtp");
    if (t.value > before + 1e-9) {
      ++after;
      EXPECT_TRUE(onGrid(t.value, newInterval)) << t.name << ": not on the new interval";
      EXPECT_NE(file.find("format=\"ascii\""), std::string::npos) << t.name << " is not ascii";
    } else {
      EXPECT_TRUE(onGrid(t.value, writeInterval)) << t.name;
      if (t.value <= latest + 1e-9) {
        EXPECT_EQ(file.find("format=\"ascii\""), std::string::npos) << t.name << " is ascii";
      }
    }
  }
  EXPECT_GE(after, 2) << joined(timeNames(c));
}

// runTimeModifiable false: the same edit is ignored; the run goes to its endTime at its
// interval.
TEST(RunTimeModifiable, FalseIgnoresEdits) {
  Case c = stillWater("notModifiable", 0.2, writeInterval);
  c.set("system/controlDict", "runTimeModifiable", "false");
  BackgroundRun run(c);
  ASSERT_TRUE(run.waitForTime("0.02")) << run.log();
  editControlDict(c, {{"writeInterval", "0.05"}, {"endTime", "0.05"}, {"stopAt", "writeNow"}});
  ASSERT_EQ(run.wait(), 0) << run.errors();
  EXPECT_EQ(c.times().size(), 21u) << joined(timeNames(c));
  EXPECT_EQ(c.times().back().name, "0.2");
  EXPECT_EQ(run.log().find("Re-read"), std::string::npos);
}

// A bad edit is ignored with a warning, the previous settings kept; the edit that repairs it
// takes effect even when it lands within the same tick of the file clock (the same
// modification time: a shell's '>' truncates and writes, and the solver may read in between).
TEST(RunTimeModifiable, BadEditIsIgnoredAndItsRepairTakesEffect) {
  Case c = stillWater("badEdit", 100, writeInterval);
  const fs::path file = c.dir() / "system" / "controlDict";
  const std::string good = readText(file);
  BackgroundRun run(c);
  ASSERT_TRUE(run.waitForTime("0.02")) << run.log();
  run.pause();
  writeText(file, "endTime: [\n");  // half a file, as a reader can catch it
  const auto stamp = fs::last_write_time(file);
  run.resume();
  ASSERT_TRUE(run.waitFor([&] {
    return run.log().find("(keeping the previous settings)") != std::string::npos;
  })) << run.log();
  run.pause();
  std::string repaired = good;
  const std::string stopAt = "stopAt: endTime";
  ASSERT_NE(repaired.find(stopAt), std::string::npos);
  repaired.replace(repaired.find(stopAt), stopAt.size(), "stopAt: writeNow");
  writeText(file, repaired);
  fs::last_write_time(file, stamp);
  run.resume();
  ASSERT_EQ(run.wait(30s), 0) << "the repaired controlDict was not read: " << run.log();
  EXPECT_NE(run.log().find("stopAt writeNow: stopped"), std::string::npos);
  EXPECT_LT(latestTime(c), 50.0);
}

// ---------------------------------------------------------------------------------------------
// Signals

// SIGINT and SIGTERM: sphFoam finishes its step, writes the current state, exits 130 and 143;
// the state is the latest time directory, and a restart from it continues bitwise as the
// uninterrupted run.
TEST(Signals, SigintAndSigtermWriteTheStateAndTheRestartIsExact) {
  const Case fresh = stillWater("signal_fresh", 100, writeInterval);
  for (const auto& [signal, code] : std::vector<std::pair<int, int>>{{SIGINT, 130}, {SIGTERM, 143}}) {
    Case c(fresh, fmt::format("runControl_signal{}", signal));
    BackgroundRun run(c);
    ASSERT_TRUE(run.waitForTime("0.02")) << run.log();
    run.signal(signal);
    ASSERT_EQ(run.wait(), code) << "signal " << signal << ": " << run.errors();
    EXPECT_EQ(run.errors(), "");
    const std::string log = run.log();
    const std::regex stopped(fmt::format("Stopped by signal {} at t = ([0-9.e+-]+): state in ([0-9.e+-]+)", signal));
    std::smatch m;
    ASSERT_TRUE(std::regex_search(log, m, stopped)) << log.substr(log.size() > 3000 ? log.size() - 3000 : 0);
    const double t = std::stod(m[1].str());
    EXPECT_EQ(c.times().back().name, m[2].str());
    EXPECT_EQ(exactTime(c, m[2].str()), t);
    EXPECT_GE(t, 0.02);
    expectExactRestart(fresh, c, fmt::format("signal {}", signal));
  }
}

// ---------------------------------------------------------------------------------------------
// maxDeltaT

// maxDeltaT caps the step: at 1e-4 s (a third of the stable step of this tank) a write interval
// of 0.01 s takes exactly 100 steps of 1e-4 s; without it, far fewer.
TEST(MaxDeltaT, CapsTheTimeStep) {
  Case c = stillWater("maxDeltaT", 0.02, writeInterval);
  Case free(c, "runControl_maxDeltaT_free");
  c.set("system/controlDict", "maxDeltaT", "1.0e-4");
  const RunResult r = c.run("sphFoam");
  ASSERT_EQ(r.exitCode, 0) << r.errors;
  const auto index = [](const Case& k, const std::string& t) {
    const std::string text = readText(k.dir() / t / "uniform" / "time");
    return std::stol(firstMatch(text, "index: ([0-9]+)"));
  };
  const auto step = [](const Case& k, const std::string& t) {
    return std::stod(firstMatch(readText(k.dir() / t / "uniform" / "time"), "deltaT: ([0-9.e+-]+)"));
  };
  EXPECT_EQ(index(c, "0.01"), 100);
  EXPECT_EQ(index(c, "0.02"), 200);
  EXPECT_NEAR(step(c, "0.02"), 1e-4, 1e-16);
  ASSERT_EQ(free.run("sphFoam").exitCode, 0);
  EXPECT_LT(index(free, "0.02"), 100) << "the stable step is not above maxDeltaT: no test";
  EXPECT_GT(step(free, "0.02"), 2e-4);
}

// ---------------------------------------------------------------------------------------------
// writeFormat, writeCompression

// Every writeFormat and writeCompression writes a particles.vtp that reads back as the same
// state (every array, every value) as binary; the binary ones (compressed or not) restart
// bitwise, as README says; ascii restarts give the same values too.
TEST(WriteFormat, EveryFormatReadsBackTheSameStateAndRestarts) {
  const Case base = stillWater("format", 0.04, 0.02);
  struct Format {
    std::string name, writeFormat, compression, marker;
    bool bitwise;
  };
  const std::vector<Format> formats = {
      {"binary", "binary", "false", "format=\"appended\"", true},
      {"binaryCompressed", "binary", "true", "compressor=\"vtkZLibDataCompressor\"", true},
      {"ascii", "ascii", "false", "format=\"ascii\"", false},
      {"asciiCompressed", "ascii", "true", "format=\"ascii\"", false}};
  std::optional<io::ParticleFileData> reference;
  for (const Format& f : formats) {
    Case c(base, "runControl_format_" + f.name);
    c.set("system/controlDict", "writeFormat", f.writeFormat);
    c.set("system/controlDict", "writeCompression", f.compression);
    const RunResult r = c.run("sphFoam");
    ASSERT_EQ(r.exitCode, 0) << f.name << ": " << r.errors;
    const std::string bytes = readText(c.dir() / "0.04" / "particles.vtp");
    EXPECT_NE(bytes.find(f.marker), std::string::npos) << f.name;
    if (f.compression == "false") {
      EXPECT_EQ(bytes.find("compressor="), std::string::npos) << f.name;
    }
    const io::ParticleFileData p = c.particles("0.04");
    if (!reference) {
      reference = p;
    } else {
      EXPECT_EQ(p.id, reference->id) << f.name;
      EXPECT_TRUE(p.position == reference->position) << f.name << ": position differs";
      EXPECT_TRUE(p.velocity == reference->velocity) << f.name << ": velocity differs";
      EXPECT_TRUE(p.density == reference->density) << f.name << ": density differs";
      EXPECT_TRUE(p.pressure == reference->pressure) << f.name << ": pressure differs";
      EXPECT_TRUE(p.mass == reference->mass) << f.name << ": mass differs";
      EXPECT_EQ(p.kind, reference->kind) << f.name;
      EXPECT_EQ(p.body, reference->body) << f.name;
      EXPECT_EQ(p.time, reference->time) << f.name;
      EXPECT_EQ(p.bodyNames, reference->bodyNames) << f.name;
    }
    // The restart from 0.02 in this format.
    Case restarted(c, "runControl_format_" + f.name + "_restarted");
    fs::remove_all(restarted.dir() / "0.04");
    const RunResult rr = restarted.run("sphFoam");
    ASSERT_EQ(rr.exitCode, 0) << f.name << ": " << rr.errors;
    if (f.bitwise) {
      EXPECT_TRUE(readText(restarted.dir() / "0.04" / "particles.vtp") == bytes)
          << f.name << ": the restart is not bitwise the uninterrupted run";
    }
    const io::ParticleFileData q = restarted.particles("0.04");
    EXPECT_TRUE(q.position == reference->position && q.velocity == reference->velocity &&
                q.density == reference->density)
        << f.name << ": the restart from 0.02 ends elsewhere";
  }
}

// ---------------------------------------------------------------------------------------------
// -case

namespace {

// An application run in the working directory cwd, its output in logs/<app>.out and .err.
RunResult runIn(const fs::path& cwd, const fs::path& logs, const std::string& app,
                const std::string& arguments) {
  return runShell("cd '" + cwd.string() + "' && OMP_NUM_THREADS=" +
                      std::to_string(Case::defaultThreads()) + " " + applicationPath(app).string() +
                      " " + arguments,
                  logs / (app + ".out"), logs / (app + ".err"));
}

}  // namespace

// Every application works on the case -case names, relative to the working directory, and
// writes nothing where it runs; without -case it works on the working directory; a -case that
// does not exist is one line naming it, exit 1. sphBench, which has no case, refuses -case.
TEST(CaseOption, EveryApplicationWorksOnTheCaseItNames) {
  Case c("stillWater", "runControl_caseOption");
  c.set("system/preProcessDict", "dx", "0.02");
  c.runUntil(0.04, 0.02);
  c.set("system/controlDict", "functions",
        "{probes: {type: probes, probeLocations: [[0.3, 0, 0.1]]}}");
  c.set("system/hydrostaticErrorDict", "plot", "false");
  writeText(c.dir() / "system" / "velocityProfileDict", "plot: false\n");
  writeText(c.dir() / "system" / "waveFrontDict", "plot: false\n");
  writeText(c.dir() / "system" / "probeComparisonDict",
            "probes: probes\nplot: false\nreferences:\n  tank:\n    file: tank.csv\n");
  fs::create_directories(c.dir() / "constant" / "experiments");
  writeText(c.dir() / "constant" / "experiments" / "tank.csv",
            "t,p\n0,0\n0.02,1000\n0.04,1900\n");
  writeText(c.dir() / "system" / "studyDict",
            "resolutions: [0.04]\nthreads: 1\ncommands: [preProcess, sphFoam]\n"
            "edits:\n  system/controlDict: {endTime: 0.02, functions: {}}\n"
            "models:\n  seed: {}\n"
            "error:\n  file: postProcessing/energy/0/energy.dat\n  column: mass\n");
  writeText(c.dir() / "system" / "decomposeParDict",
            "numberOfSubdomains: 2\nmethod: simple\nsimpleCoeffs:\n  n: [2, 1, 1]\n");
  const fs::path cwd = c.dir().parent_path() / "runControl_caseOption_cwd";
  const fs::path logs = c.dir().parent_path() / "runControl_caseOption_logs";
  for (const fs::path& d : {cwd, logs}) {
    fs::remove_all(d);
    fs::create_directories(d);
  }
  const std::string relative = "-case ../" + c.dir().filename().string();
  const fs::path pp = c.dir() / "postProcessing";
  const std::vector<std::pair<std::string, fs::path>> applications = {
      {"preProcess", c.dir() / "0" / "particles.vtp"},
      {"sphFoam", c.dir() / "0.04" / "particles.vtp"},
      {"waveFront", pp / "waveFront" / "0" / "waveFront.dat"},
      {"surfaceExtract", pp / "surfaceExtract" / "0.04" / "surface.vtp"},
      {"probes", pp / "probes" / "0" / "p"},
      {"hydrostaticError", pp / "hydrostaticError" / "0" / "hydrostaticError.dat"},
      {"velocityProfile", pp / "velocityProfile" / "0" / "velocityProfile.dat"},
      {"probeComparison", pp / "probeComparison" / "0" / "probeComparison.dat"},
      {"sphStudy", pp / "sphStudy" / "study.dat"},
      {"decomposePar", c.dir() / "processor1" / "0.04" / "particles.vtp"},
      {"reconstructPar", c.dir() / "0.04" / "particles.vtp"}};
  for (const auto& [app, output] : applications) {
    if (app == "probes") fs::remove_all(pp / "probes");  // sphFoam's function object wrote it
    const RunResult r = runIn(cwd, logs, app, relative);
    EXPECT_EQ(r.exitCode, 0) << app << ": " << r.errors;
    EXPECT_TRUE(fs::exists(output)) << app << " did not write " << output;
    EXPECT_TRUE(fs::is_empty(cwd)) << app << " wrote into its working directory";
    // A case that is not there: one line naming it, before anything is done.
    const RunResult missing = runIn(cwd, logs, app, "-case ../runControl_noSuchCase");
    EXPECT_EQ(missing.exitCode, 1) << app;
    EXPECT_EQ(missing.errors,
              app + ": error: -case: case directory '../runControl_noSuchCase' does not exist\n");
  }
  // sphBench builds its cases in memory: it refuses -case instead of ignoring it.
  const RunResult bench = runIn(cwd, logs, "sphBench", relative + " -quick");
  EXPECT_EQ(bench.exitCode, 1);
  EXPECT_EQ(bench.errors.rfind("sphBench: error: -case: sphBench reads no case directory", 0), 0u)
      << bench.errors;
  EXPECT_EQ(std::count(bench.errors.begin(), bench.errors.end(), '\n'), 1) << bench.errors;
  EXPECT_TRUE(fs::is_empty(cwd)) << "sphBench wrote into its working directory";
  // No -case: the working directory is the case.
  c.set("system/controlDict", "endTime", "0.06");
  RunResult r = runIn(c.dir(), logs, "sphFoam", "");
  EXPECT_EQ(r.exitCode, 0) << r.errors;
  EXPECT_TRUE(fs::exists(c.dir() / "0.06" / "particles.vtp"));
  r = runIn(c.dir(), logs, "probes", "-latestTime");
  EXPECT_EQ(r.exitCode, 0) << r.errors;
  EXPECT_TRUE(fs::exists(pp / "probes" / "0.06" / "p"));
}

// ---------------------------------------------------------------------------------------------
// -time, -latestTime

// Each post-processing utility processes exactly the times -time and -latestTime select (its
// log and its output), writes into postProcessing/<name>/<first time processed>/, and refuses a
// selection of no time or a malformed one with one line.
TEST(TimeSelection, EveryUtilityProcessesTheSelectedTimes) {
  Case c = stillWater("timeSelection", 0.2, 0.05);
  c.set("system/hydrostaticErrorDict", "plot", "false");
  writeText(c.dir() / "system" / "velocityProfileDict", "plot: false\n");
  writeText(c.dir() / "system" / "waveFrontDict", "plot: false\n");
  writeText(c.dir() / "system" / "probesDict", "probeLocations: [[0.3, 0, 0.1]]\n");
  ASSERT_EQ(c.run("sphFoam").exitCode, 0);
  ASSERT_EQ(joined(timeNames(c)), "0 0.05 0.1 0.15 0.2");

  const std::map<std::string, std::string> tables = {
      {"waveFront", "waveFront.dat"},
      {"probes", "p"},
      {"hydrostaticError", "hydrostaticError.dat"},
      {"velocityProfile", "velocityProfile.dat"}};
  const std::vector<std::pair<std::string, std::string>> selections = {
      {"", "0 0.05 0.1 0.15 0.2"},
      {"-time 0.1", "0.1"},
      {"-time 1e-1", "0.1"},
      {"-time 0.1:0.2", "0.1 0.15 0.2"},
      {"-time :0.05", "0 0.05"},
      {"-time 0.15:", "0.15 0.2"},
      {"-time 0,0.1:0.15", "0 0.1 0.15"},
      {"-latestTime", "0.2"},
      {"-time :0.1 -latestTime", "0.1"}};
  for (const std::string utility :
       {"waveFront", "surfaceExtract", "probes", "hydrostaticError", "velocityProfile"}) {
    const fs::path out = c.dir() / "postProcessing" / utility;
    for (const auto& [selection, expected] : selections) {
      fs::remove_all(out);
      const RunResult r = c.run(utility, 1, selection);
      ASSERT_EQ(r.exitCode, 0) << utility << " " << selection << ": " << r.errors;
      std::vector<std::string> logged;
      std::istringstream lines(r.output);
      for (std::string line; std::getline(lines, line);) {
        if (line.rfind("Time = ", 0) == 0) logged.push_back(line.substr(7));
      }
      EXPECT_EQ(joined(logged), expected) << utility << " " << selection;
      // What it wrote: surfaces one folder per time, tables one row per time in the folder of
      // the first.
      std::vector<std::string> written;
      if (utility == "surfaceExtract") {
        for (const auto& t : io::listTimeDirectories(out)) {
          if (fs::exists(out / t.name / "surface.vtp")) written.push_back(t.name);
        }
      } else {
        const std::string first = expected.substr(0, expected.find(' '));
        for (const auto& row : readDataTable(out / first / tables.at(utility)).rows) {
          written.push_back(row.at(0));
        }
        EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1)
            << utility << " " << selection << ": one output folder";
      }
      EXPECT_EQ(joined(written), expected) << utility << " " << selection;
    }
    // No time in the range; not a time.
    RunResult r = c.run(utility, 1, "-time 0.12");
    EXPECT_EQ(r.exitCode, 1) << utility;
    EXPECT_NE(r.errors.find("-time '0.12': no time directory"), std::string::npos) << r.errors;
    EXPECT_NE(r.errors.find("(times 0 to 0.2)"), std::string::npos) << r.errors;
    EXPECT_EQ(std::count(r.errors.begin(), r.errors.end(), '\n'), 1) << r.errors;
    r = c.run(utility, 1, "-time 0.1:x");
    EXPECT_EQ(r.exitCode, 1) << utility;
    EXPECT_NE(r.errors.find("-time '0.1:x': 'x' is not a time"), std::string::npos) << r.errors;
  }
}

// ---------------------------------------------------------------------------------------------
// A periodic case (tutorials/poiseuille2D: periodic along x, the flow along x)

// probes interpolates across the periodic seam: at x = 0, x = L (the same point) and x = L/2
// the uniform channel flow reads the same pressure, velocity and water height (a gauge at the
// seam sums the water beyond it through its periodic image; without it the fluid indicator
// there is about half and the height meaningless). waveFront (a front along a periodic axis has
// no meaning) and surfaceExtract (a surface across the seam is not drawn) refuse the case with
// one line naming domain.periodic, from the application and as sphFoam's function objects
// (before the run computes anything).
TEST(Periodic, ProbesAcrossTheSeamWaveFrontAndSurfaceExtractRefuse) {
  Case c("poiseuille2D", "runControl_periodic");
  c.runUntil(0.05, 0.025);
  ASSERT_EQ(c.run("preProcess").exitCode, 0);
  for (const std::string type : {"waveFront", "surfaceExtract"}) {
    Case f(c, "runControl_periodic_" + type + "FunctionObject");
    f.set("system/controlDict", "functions", "{" + type + ": {type: " + type + "}}");
    const RunResult r = f.run("sphFoam");
    EXPECT_EQ(r.exitCode, 1) << type;
    EXPECT_NE(r.errors.find("domain.periodic"), std::string::npos) << r.errors;
    EXPECT_EQ(std::count(r.errors.begin(), r.errors.end(), '\n'), 1) << r.errors;
    EXPECT_EQ(joined(timeNames(f)), "0") << "sphFoam ran with " << type;
    EXPECT_FALSE(fs::exists(f.dir() / "postProcessing" / type));
  }
  const RunResult solve = c.run("sphFoam");
  ASSERT_EQ(solve.exitCode, 0) << solve.errors;

  for (const std::string type : {"waveFront", "surfaceExtract"}) {
    const RunResult r = c.run(type);
    EXPECT_EQ(r.exitCode, 1) << type;
    EXPECT_NE(r.errors.find("domain.periodic"), std::string::npos) << r.errors;
    EXPECT_NE(r.errors.find("periodic axis x"), std::string::npos) << r.errors;
    EXPECT_EQ(std::count(r.errors.begin(), r.errors.end(), '\n'), 1) << r.errors;
    EXPECT_FALSE(fs::exists(c.dir() / "postProcessing" / type)) << type << " wrote output";
  }

  writeText(c.dir() / "system" / "probesDict",
            "probeLocations: [[0, 0, 5.0e-4], [1.0e-3, 0, 5.0e-4], [5.0e-4, 0, 5.0e-4]]\n"
            "gauges: [[0, 0], [1.0e-3, 0], [5.0e-4, 0]]\n");
  const RunResult r = c.run("probes", 1, "-latestTime");
  ASSERT_EQ(r.exitCode, 0) << r.errors;
  const fs::path dir = c.dir() / "postProcessing" / "probes" / "0.05";
  const auto p = readDataTable(dir / "p").rows.at(0);
  const auto h = readDataTable(dir / "height").rows.at(0);
  ASSERT_EQ(p.size(), 4u);
  ASSERT_EQ(h.size(), 4u);
  for (int k = 1; k <= 2; ++k) {
    EXPECT_NEAR(std::stod(p[k]), std::stod(p[3]), 1e-9 * std::abs(std::stod(p[3])) + 1e-12)
        << "pressure at probe " << k - 1 << " against mid-channel";
    EXPECT_NEAR(std::stod(h[k]), std::stod(h[3]), 1e-9) << "height at gauge " << k - 1;
  }
  // 19 rows of water between the plates, 1 mm apart: a height of 19 dx = 0.95 mm.
  EXPECT_NEAR(std::stod(h[3]), 0.95e-3, 0.05e-3);
  // U: "(ux uy uz)" per probe; ux at the seam as mid-channel.
  std::string u;  // the data row (the header names the points in parentheses too)
  std::istringstream uLines(readText(dir / "U"));
  for (std::string line; std::getline(uLines, line);) {
    if (!line.empty() && line[0] != '#') u += line;
  }
  const std::regex vector("\\(([-0-9.e+]+) [-0-9.e+]+ [-0-9.e+]+\\)");
  std::vector<double> ux;
  for (auto m = std::sregex_iterator(u.begin(), u.end(), vector); m != std::sregex_iterator(); ++m) {
    ux.push_back(std::stod((*m)[1].str()));
  }
  ASSERT_EQ(ux.size(), 3u) << u;
  EXPECT_GT(ux[2], 0.0) << "the body force drives the flow along +x";
  EXPECT_NEAR(ux[0], ux[2], 1e-9 * ux[2]);
  EXPECT_NEAR(ux[1], ux[2], 1e-9 * ux[2]);
}

}  // namespace sph::test
