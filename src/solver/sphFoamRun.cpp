#include "solver/sphFoamRun.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <optional>

#include <omp.h>

#include <fmt/format.h>

#include "core/arguments.h"
#include "core/dictionary.h"
#include "core/errors.h"
#include "core/log.h"
#include "io/particleConversion.h"
#include "io/particleFile.h"
#include "io/timeDirectories.h"
#include "models/fluidProperties.h"
#include "models/modelSettings.h"
#include "models/motion.h"
#include "solver/caseState.h"
#include "solver/runControl.h"
#include "solver/simulation.h"

namespace fs = std::filesystem;

namespace sph {

namespace {

std::atomic<int> pendingSignal{0};

extern "C" void onSignal(int signal) { pendingSignal = signal; }

// Everything read from the case before the time loop starts.
struct CaseInput {
  fs::path caseDir;
  RunControl control;
  fs::file_time_type controlDictStamp;
  io::ParticleFileData start;
  TimeState startTime;
  FluidProperties fluid;
  ModelSettings models;
  std::optional<Dictionary> motionDict;
};

// Picks the start time directory as controlDict's startFrom says.
io::TimeDirectory startDirectory(const fs::path& caseDir, const RunControl& control,
                                 const std::string& controlFile) {
  const auto times = io::listTimeDirectories(caseDir);
  if (times.empty()) {
    throw InputError(fmt::format("{}: startFrom: no time directory in '{}' (run preProcess first)",
                                 controlFile, caseDir.string()));
  }
  switch (control.startFrom) {
    case RunControl::StartFrom::firstTime: return times.front();
    case RunControl::StartFrom::latestTime: return times.back();
    case RunControl::StartFrom::startTime: break;
  }
  for (const auto& t : times) {
    if (std::abs(t.value - control.startTime) <= 1e-12 * std::max(1.0, control.startTime)) return t;
  }
  throw InputError(fmt::format("{}: startTime: no time directory {} in '{}'", controlFile,
                               io::timeName(control.startTime, control.timePrecision),
                               caseDir.string()));
}

CaseInput readCase(const fs::path& caseDir) {
  CaseInput in;
  in.caseDir = caseDir;
  const fs::path controlFile = caseDir / "system" / "controlDict";
  const Dictionary controlDict = Dictionary::read(controlFile);
  in.control = readRunControl(controlDict);
  in.controlDictStamp = fs::last_write_time(controlFile);

  const io::TimeDirectory start = startDirectory(caseDir, in.control, controlFile.string());
  const fs::path startDir = caseDir / start.name;
  in.start = io::readParticles(startDir / "particles.vtp");
  in.startTime = readTimeState(startDir, start.value);
  if (in.control.endTime <= in.startTime.value) {
    controlDict.fail("endTime", fmt::format("must be after the start time {} ({}), got {}",
                                            start.name, in.startTime.value, in.control.endTime));
  }

  const Dictionary fluidDict = Dictionary::read(caseDir / "constant" / "fluidProperties");
  in.fluid = readFluidProperties(fluidDict, in.start.referenceDepth);
  const Dictionary schemesDict = Dictionary::read(caseDir / "system" / "sphSchemes");
  in.models = readModelSettings(schemesDict);
  const fs::path motionFile = caseDir / "constant" / "motionProperties";
  if (fs::exists(motionFile)) in.motionDict = Dictionary::read(motionFile);

  log::settings(controlFile.string(), controlDict.settings());
  log::settings(fluidDict.fileName(), fluidDict.settings());
  log::settings(schemesDict.fileName(), schemesDict.settings());
  return in;
}

template <int Dim>
class TimeLoop {
 public:
  explicit TimeLoop(CaseInput in) : in_(std::move(in)) {
    SimulationSetup<Dim> setup;
    setup.models = in_.models;
    setup.fluid = in_.fluid;
    setup.dx = in_.start.dx;
    setup.domain.min = fromXyz<Dim>(in_.start.domainMin);
    setup.domain.max = fromXyz<Dim>(in_.start.domainMax);
    ParticleSet<Dim> particles = io::toParticleSet<Dim>(in_.start);

    std::vector<bool> bodyMoves(in_.start.bodyNames.size(), false);
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const auto b = static_cast<std::size_t>(particles.body[i]);
      if (particles.kind[i] == Kind::movingBoundary && b < bodyMoves.size()) bodyMoves[b] = true;
    }
    if (in_.motionDict) {
      setup.boundaries.motions = readMotions<Dim>(*in_.motionDict, in_.start.bodyNames, bodyMoves);
      log::settings(in_.motionDict->fileName(), in_.motionDict->settings());
    } else if (std::find(bodyMoves.begin(), bodyMoves.end(), true) != bodyMoves.end()) {
      log::warning("no constant/motionProperties: moving bodies stay put");
    }

    metadata_ = in_.start;  // keeps the field data; particle arrays are refilled at each write
    sim_.emplace(std::move(setup), std::move(particles), in_.startTime.value, in_.startTime.index);
    writeSettings_ = {{in_.control.binary, in_.control.compression}, in_.control.timePrecision};
  }

  int run() {
    const auto& p = sim_->particles();
    log::info("Particles: {} ({} fluid, {} fixed boundary, {} moving boundary), {}D", p.size(),
              p.count(Kind::fluid), p.count(Kind::fixedBoundary), p.count(Kind::movingBoundary), Dim);
    log::settings("Active models:", in_.models.describe(in_.start.dx));
    log::info("Threads: {}", omp_get_max_threads());
    log::info("Starting time loop at t = {} (step {})\n", sim_->time(), sim_->stepIndex());

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const auto wallStart = std::chrono::steady_clock::now();
    const long firstStep = sim_->stepIndex();
    const double particleCount = static_cast<double>(p.size());
    nextWriteTime_ = nextWriteAfter(sim_->time());
    lastStepsAtWrite_ = firstStep;
    int exitCode = exitCode::ok;

    while (true) {
      if (const int signal = pendingSignal.load()) {
        write();
        log::info("\nStopped by signal {} at t = {}: state written to {}", signal, sim_->time(),
                  io::timeName(sim_->time(), in_.control.timePrecision));
        exitCode = signal == SIGINT ? exitCode::interrupted : exitCode::terminated;
        break;
      }
      if (sim_->time() >= in_.control.endTime * (1.0 - 1e-14)) {
        if (lastWrittenTime_ != sim_->time()) write();
        break;
      }
      step();
      if (const std::string broken = sim_->breakdown(); !broken.empty()) {
        handleBreakdown(broken);
        exitCode = exitCode::breakdown;
        break;
      }
      if (isWriteStep()) {
        write();
        reportProgress(wallStart);
        if (checkControlDict()) break;
      }
    }

    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    const long steps = sim_->stepIndex() - firstStep;
    const double particleSteps = particleCount * static_cast<double>(steps);
    log::info("\nEnd of run: t = {}, {} steps, {} particles", sim_->time(), steps, p.size());
    log::info("Wall time {:.3f} s, {:.4g} particle-steps per second ({} evaluations per step, "
              "{:.1f} ns per particle-step, {} threads)",
              wall, wall > 0 ? particleSteps / wall : 0.0, Simulation<Dim>::Integrator::evaluationsPerStep,
              particleSteps > 0 ? wall / particleSteps * 1e9 : 0.0, omp_get_max_threads());
    return exitCode;
  }

 private:
  // The next write time after t for run-time write control (a multiple of writeInterval).
  double nextWriteAfter(double t) const {
    const double wi = in_.control.writeInterval;
    return (std::floor(t / wi + 1e-9) + 1.0) * wi;
  }

  void step() {
    const RunControl& c = in_.control;
    const TimeStepLimits limits = sim_->evaluate();
    double dt = c.adjustTimeStep ? std::min(limits.stable(c.cflNumber), c.maxDeltaT) : c.deltaT;
    if (!(dt > 0.0) || !std::isfinite(dt)) {
      dt = c.deltaT;  // no constraint yet (nothing moves): take the initial step
    }
    // Land exactly on the next write time (adjustableRunTime) and on endTime: spread the
    // remaining interval evenly over the steps it needs, so no tiny last step appears.
    double target = in_.control.endTime;
    if (c.writeControl == RunControl::WriteControl::adjustableRunTime) {
      target = std::min(target, nextWriteTime_);
    }
    const double remaining = target - sim_->time();
    const double stepsLeft = std::ceil(remaining / dt * (1.0 - 1e-12));
    bool lands = false;
    if (stepsLeft <= 1.0) {
      dt = remaining;
      lands = true;
    } else if (c.adjustTimeStep) {
      dt = remaining / stepsLeft;
    }
    sim_->advance(dt);
    lastDeltaT_ = dt;
    if (lands) sim_->setTime(target);
  }

  bool isWriteStep() {
    const RunControl& c = in_.control;
    if (c.writeControl == RunControl::WriteControl::timeStep) {
      return sim_->stepIndex() % static_cast<long>(c.writeInterval) == 0;
    }
    if (sim_->time() >= nextWriteTime_ * (1.0 - 1e-12)) {
      nextWriteTime_ = nextWriteAfter(sim_->time());
      return true;
    }
    return false;
  }

  void write() {
    fillAndWrite(sim_->particles(), {sim_->time(), sim_->stepIndex(), lastDeltaT_});
  }

  void fillAndWrite(const ParticleSet<Dim>& particles, const TimeState& time) {
    const Tait& eos = sim_->equationOfState();
    io::fillParticleData(particles, [&](double rho) { return eos.pressure(rho); }, metadata_);
    metadata_.time = time.value;
    const std::string name = writeTimeDirectory(in_.caseDir, metadata_, time, writeSettings_);
    lastWrittenTime_ = time.value;
    purge(name);
  }

  // purgeWrite N keeps only the N latest time directories written by this run.
  void purge(const std::string& name) {
    if (in_.control.purgeWrite <= 0) return;
    written_.push_back(name);
    bool removed = false;
    while (static_cast<int>(written_.size()) > in_.control.purgeWrite) {
      fs::remove_all(in_.caseDir / written_.front());
      written_.erase(written_.begin());
      removed = true;
    }
    if (removed) io::writePvd(in_.caseDir);
  }

  void handleBreakdown(const std::string& what) {
    // The last good state becomes a normal time directory; the broken one goes to .failed.
    const TimeState good{sim_->previousTime(), sim_->previousStepIndex(), lastDeltaT_};
    if (lastWrittenTime_ != good.value) fillAndWrite(sim_->previousState(), good);
    const Tait& eos = sim_->equationOfState();
    io::fillParticleData(sim_->particles(), [&](double rho) { return eos.pressure(rho); }, metadata_);
    metadata_.time = sim_->time();
    const fs::path failed =
        writeFailedState(in_.caseDir, metadata_, {sim_->time(), sim_->stepIndex(), lastDeltaT_},
                         writeSettings_);
    fmt::print(stderr,
               "sphFoam: numerical breakdown at t = {} (step {}): {}; last good state in {}, "
               "broken state in {}\n",
               sim_->time(), sim_->stepIndex(), what,
               io::timeName(good.value, in_.control.timePrecision), failed.filename().string());
  }

  void reportProgress(std::chrono::steady_clock::time_point wallStart) {
    const auto [rhoMin, rhoMax] = sim_->fluidDensityRange();
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    log::info("Time = {:<8} deltaT = {:.4e}  steps = {:<7} particles = {}  max|U| = {:.4f} m/s  "
              "rho = [{:.2f}, {:.2f}]  elapsed = {:.2f} s",
              io::timeName(sim_->time(), in_.control.timePrecision), lastDeltaT_,
              sim_->stepIndex() - lastStepsAtWrite_, sim_->particles().size(),
              sim_->maxFluidSpeed(), rhoMin, rhoMax, elapsed);
    lastStepsAtWrite_ = sim_->stepIndex();
    std::fflush(stdout);
  }

  // runTimeModifiable: re-reads controlDict when it changed. A bad edit keeps the old settings
  // and warns, as OpenFOAM does. Returns true when the run should stop now (stopAt writeNow).
  bool checkControlDict() {
    if (!in_.control.runTimeModifiable) return false;
    const fs::path file = in_.caseDir / "system" / "controlDict";
    std::error_code ec;
    const auto stamp = fs::last_write_time(file, ec);
    if (ec || stamp == in_.controlDictStamp) return false;
    in_.controlDictStamp = stamp;
    try {
      RunControl updated = readRunControl(Dictionary::read(file));
      in_.control.endTime = updated.endTime;
      in_.control.stopAt = updated.stopAt;
      in_.control.deltaT = updated.deltaT;
      in_.control.adjustTimeStep = updated.adjustTimeStep;
      in_.control.cflNumber = updated.cflNumber;
      in_.control.maxDeltaT = updated.maxDeltaT;
      in_.control.writeInterval = updated.writeInterval;
      in_.control.writeControl = updated.writeControl;
      in_.control.purgeWrite = updated.purgeWrite;
      nextWriteTime_ = nextWriteAfter(sim_->time());
      log::info("Re-read {}: endTime = {}, writeInterval = {}", file.string(), updated.endTime,
                updated.writeInterval);
    } catch (const InputError& e) {
      log::warning("{} (keeping the previous settings)", e.what());
      return false;
    }
    if (in_.control.stopAt == RunControl::StopAt::writeNow ||
        in_.control.stopAt == RunControl::StopAt::noWriteNow) {
      return true;  // the state of this time was just written
    }
    if (in_.control.stopAt == RunControl::StopAt::nextWrite) in_.control.endTime = nextWriteTime_;
    return false;
  }

  CaseInput in_;
  std::optional<Simulation<Dim>> sim_;
  io::ParticleFileData metadata_;
  WriteSettings writeSettings_;
  double nextWriteTime_ = 0.0;
  double lastDeltaT_ = 0.0;
  double lastWrittenTime_ = -1.0;
  long lastStepsAtWrite_ = 0;
  std::vector<std::string> written_;
};

}  // namespace

int sphFoamMain(int argc, char** argv) {
  try {
    io::captureVtkErrors();
    const Arguments args(argc, argv, "sphFoam",
                         "Weakly-compressible SPH solver for free-surface flows: advances the "
                         "particles of a case from its start time directory to endTime.");
    if (args.helpRequested()) {
      fmt::print("{}", args.usage());
      return exitCode::ok;
    }
    const fs::path caseDir = args.caseDir();
    log::banner("sphFoam", args.commandLine(), fs::absolute(caseDir).lexically_normal().string());
    CaseInput in = readCase(caseDir);
    if (in.start.dimension == 2) return TimeLoop<2>(std::move(in)).run();
    return TimeLoop<3>(std::move(in)).run();
  } catch (const InputError& e) {
    fmt::print(stderr, "sphFoam: error: {}\n", e.what());
    return exitCode::badInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "sphFoam: error: {}\n", e.what());
    return exitCode::badInput;
  }
}

}  // namespace sph
