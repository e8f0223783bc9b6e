#include "solver/sphFoamRun.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <future>
#include <map>
#include <optional>

#include <omp.h>

#include <fmt/format.h>

#include "core/application.h"
#include "core/dictionary.h"
#include "core/errors.h"
#include "core/log.h"
#include "io/particleConversion.h"
#include "io/particleFile.h"
#include "io/timeDirectories.h"
#include "models/fluidProperties.h"
#include "models/modelSettings.h"
#include "motion/motion.h"
#include "solver/caseState.h"
#include "solver/energyFile.h"
#include "solver/energyGrowth.h"
#include "solver/functionObjectList.h"
#include "solver/runControl.h"
#include "solver/simulation.h"

namespace fs = std::filesystem;

namespace sph {

namespace {

std::atomic<int> pendingSignal{0};

// The first signal asks for a clean stop after the current step; a second one kills.
extern "C" void onSignal(int signal) {
  pendingSignal = signal;
  std::signal(signal, SIG_DFL);
}

// Everything read from the case before the time loop starts.
struct CaseInput {
  fs::path caseDir;
  RunControl control;
  std::optional<FileStamp> controlDictStamp;
  io::ParticleFileData start;
  TimeState startTime;
  std::string startName;
  bool finished = false;  // the latest time is at endTime already
  FluidProperties fluid;
  ModelSettings models;
  std::optional<Dictionary> motionDict;
  FunctionObjectList functions;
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
  // A run that could not write its results is stopped before it computes them.
  if (access(caseDir.c_str(), W_OK) != 0) {
    throw InputError(fmt::format(
        "{}: the case directory is not writable ({}); sphFoam writes its time directories there",
        caseDir.string(), std::strerror(errno)));
  }
  CaseInput in;
  in.caseDir = caseDir;
  const fs::path controlFile = caseDir / "system" / "controlDict";
  const Dictionary controlDict = Dictionary::read(controlFile);
  in.control = readRunControl(controlDict);
  in.controlDictStamp = fileStamp(controlFile);
  in.functions = FunctionObjectList(controlDict, caseDir, in.control.timePrecision);

  const io::TimeDirectory start = startDirectory(caseDir, in.control, controlFile.string());
  const fs::path startDir = caseDir / start.name;
  in.start = io::readParticles(startDir / "particles.vtp");
  in.startTime = readTimeState(startDir, start.value);
  in.startName = start.name;
  // Restarting a finished case from its latest time has nothing left to do (as in OpenFOAM);
  // an explicit start at or after endTime is a mistake.
  in.finished = in.control.startFrom == RunControl::StartFrom::latestTime &&
                in.control.endTime <= in.startTime.value;
  if (!in.finished && in.control.endTime <= in.startTime.value) {
    controlDict.fail("endTime", fmt::format("must be after the start time {} ({}), got {}",
                                            start.name, in.startTime.value, in.control.endTime));
  }

  const Dictionary fluidDict = Dictionary::read(caseDir / "constant" / "fluidProperties");
  in.fluid = readFluidProperties(fluidDict, in.start.referenceDepth, in.start.dimension);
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
    SimulationSetup<Dim> setup = makeSimulationSetup<Dim>(
        in_.start, in_.models, in_.fluid, in_.motionDict ? &*in_.motionDict : nullptr);
    if (in_.motionDict) log::settings(in_.motionDict->fileName(), in_.motionDict->settings());
    ParticleSet<Dim> particles = io::toParticleSet<Dim>(in_.start);
    if (in_.start.referencePosition.empty() && in_.startTime.index > 0 &&
        particles.count(Kind::movingBoundary) > 0) {
      // Written by an older sphFoam: the moving bodies' reference positions follow from where
      // the motion has taken them (to round-off).
      referenceFromPositions(particles, setup.boundaries.posesAt(in_.startTime.value));
      log::info(
          "{} has no referencePosition: the moving bodies' start positions are taken back "
          "from their motion at t = {}",
          (in_.caseDir / in_.startName / "particles.vtp").string(), in_.startTime.value);
    }

    metadata_ = in_.start;  // keeps the field data; particle arrays are refilled at each write
    lastWrittenTime_ = in_.startTime.value;
    sim_.emplace(std::move(setup), std::move(particles), in_.startTime.value, in_.startTime.index);
    sim_->setOutflow({in_.startTime.outflowParticles, in_.startTime.outflowMass,
                      in_.startTime.outflowEnergy});
    sim_->setBoundaryWork(in_.startTime.boundaryWork);
    // A start state that is already broken is bad input, not a breakdown of this run.
    if (const std::string broken = sim_->breakdown(); !broken.empty()) {
      throw InputError(fmt::format("{}: the start state is not sound: {}",
                                   (in_.caseDir / in_.startName / "particles.vtp").string(),
                                   broken));
    }
    writeSettings_ = {{in_.control.binary, in_.control.compression}, in_.control.timePrecision};
  }

  int run() {
    const auto& p = sim_->particles();
    log::info("Particles: {} ({} fluid, {} fixed boundary, {} moving boundary), {}D", p.size(),
              p.count(Kind::fluid), p.count(Kind::fixedBoundary), p.count(Kind::movingBoundary),
              Dim);
    log::settings("Active models:", in_.models.describe(in_.start.dx, in_.fluid.nu));
    log::info("Threads: {}", omp_get_max_threads());
    if (in_.control.adjustTimeStep) {
      log::info("Time step: cflNumber {}, at most {} s; below {:.4g} s it counts as a breakdown{}",
                in_.control.cflNumber, in_.control.maxDeltaT, deltaTFloor(),
                in_.control.minDeltaT > 0.0
                    ? ""
                    : " (minDeltaT default: a hundredth of the step at rest, cflNumber h / c0, "
                      "or 0.125 h^2 / nu with laminar viscosity if smaller)");
    }
    log::info("Starting time loop at t = {} (step {})\n", sim_->time(), sim_->stepIndex());
    in_.functions.executeStart(in_.start, sim_->stepIndex());
    startEnergyBookkeeping();

    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    const auto wallStart = std::chrono::steady_clock::now();
    const long firstStep = sim_->stepIndex();
    nextWriteTime_ = nextMultipleAfter(sim_->time(), in_.control.writeInterval);
    lastStepsAtWrite_ = firstStep;
    int exitCode = exitCode::ok;

    while (true) {
      if (const int signal = pendingSignal.load()) {
        writeIfNew();
        log::info("\nStopped by signal {} at t = {}: state in {}", signal, sim_->time(),
                  io::timeName(sim_->time(), in_.control.timePrecision));
        exitCode = signal == SIGINT ? exitCode::interrupted : exitCode::terminated;
        break;
      }
      checkControlDict();
      if (in_.control.stopAt == RunControl::StopAt::writeNow) {
        writeIfNew();
        log::info("\nstopAt writeNow: stopped at t = {}", sim_->time());
        break;
      }
      if (in_.control.stopAt == RunControl::StopAt::noWriteNow) {
        log::info("\nstopAt noWriteNow: stopped at t = {} without writing", sim_->time());
        break;
      }
      if (sim_->time() >= in_.control.endTime * (1.0 - 1e-14)) {
        writeIfNew();
        break;
      }
      std::string broken = step();
      if (!broken.empty() && sim_->stepIndex() == firstStep) {
        throw InputError(fmt::format("{}: the start state is not sound: {}",
                                     (in_.caseDir / in_.startName / "particles.vtp").string(),
                                     broken));
      }
      if (broken.empty()) broken = sim_->breakdown();
      if (!broken.empty()) {
        handleBreakdown(broken);
        exitCode = exitCode::breakdown;
        break;
      }
      const bool writeStep = isWriteStep();
      if (writeStep) {
        const EnergyRecord energy = currentEnergy();
        if (const std::string grew = energyGrowth(energy); !grew.empty()) {
          handleEnergyGrowth(grew, energy);
          exitCode = exitCode::breakdown;
          break;
        }
        write(energy);
        reportProgress(wallStart);
      }
      runFunctionObjects(writeStep);
      if (writeStep && in_.control.stopAt == RunControl::StopAt::nextWrite) {
        log::info("\nstopAt nextWrite: stopped at t = {}", sim_->time());
        break;
      }
    }
    finishWriting();
    in_.functions.end();

    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    const long steps = sim_->stepIndex() - firstStep;
    const double particleSteps = particleSteps_;
    log::info("\nEnd of run: t = {:.12g}, {} steps, {} particles", sim_->time(), steps, p.size());
    if (const OutflowCount& out = sim_->outflow(); out.particles > 0) {
      log::info("Outflow: {} fluid particles ({:.6g} kg{}) have left the domain since the start",
                out.particles, out.mass, Dim == 2 ? " per metre" : "");
    }
    reportEnergy();
    log::info(
        "Wall time {:.3f} s, {:.4g} particle-steps per second ({} evaluations per step, "
        "{:.1f} ns per particle-step, {} threads)",
        wall, wall > 0 ? particleSteps / wall : 0.0,
        Simulation<Dim>::Integrator::evaluationsPerStep,
        particleSteps > 0 ? wall / particleSteps * 1e9 : 0.0, omp_get_max_threads());
    return exitCode;
  }

 private:
  // One time step; or, when the stable step has collapsed below the floor, no step and what
  // collapsed.
  std::string step() {
    const RunControl& c = in_.control;
    const TimeStepLimits limits = sim_->evaluate();
    lastStableDeltaT_ = limits.stable(c.cflNumber);
    if (c.adjustTimeStep && lastStableDeltaT_ < deltaTFloor()) return collapsedStep();
    double dt = c.adjustTimeStep ? std::min(limits.stable(c.cflNumber), c.maxDeltaT) : c.deltaT;
    if (!(dt > 0.0) || !std::isfinite(dt)) {
      dt = c.deltaT;  // no constraint yet (nothing moves): take the initial step
    }
    // adjustableRunTime lands exactly on every write time: the interval left is spread evenly
    // over the steps it needs, so no tiny last step appears. endTime is landed on the same way
    // but only over the last two steps, so that the trajectory does not depend on endTime.
    const bool toWrite = c.writeControl == RunControl::WriteControl::adjustableRunTime &&
                         nextWriteTime_ <= c.endTime;
    const double target = toWrite ? nextWriteTime_ : c.endTime;
    const double remaining = target - sim_->time();
    const double stepsLeft = std::ceil(remaining / dt * (1.0 - 1e-12));
    bool lands = false;
    if (stepsLeft <= 1.0) {
      dt = remaining;
      lands = true;
    } else if (c.adjustTimeStep && (toWrite || stepsLeft <= 2.0)) {
      dt = remaining / stepsLeft;
    }
    particleSteps_ += static_cast<double>(sim_->particles().size());
    sim_->advance(dt, lands ? std::optional<double>(target) : std::nullopt);
    lastDeltaT_ = dt;
    return "";
  }

  // minDeltaT, or a hundredth of the stable step of water at rest (cflNumber h / c0, or the
  // viscous limit 0.125 h^2 / nu of laminar viscosity where that is smaller: a fine viscous
  // flow is limited by it alone): a healthy run never comes near it, a run whose particles
  // collide or whose pressure blows up does.
  double deltaTFloor() const {
    const RunControl& c = in_.control;
    if (c.minDeltaT > 0.0) return c.minDeltaT;
    const double acoustic = c.cflNumber * sim_->smoothingLength() / sim_->equationOfState().c0;
    return 0.01 * std::min(acoustic, sim_->viscousStepLimit());
  }

  std::string collapsedStep() const {
    const StepLimiter worst = sim_->stepLimiter();
    const auto& p = sim_->particles();
    const auto x = toXyz<Dim>(p.position[worst.index]);
    const std::string why =
        worst.byForce
            ? fmt::format("its acceleration {:.4g} m/s^2", sim_->acceleration(worst.index))
            : fmt::format("sound speed plus approach speed term {:.4g} m/s",
                          sim_->smoothingLength() / worst.limit);
    return fmt::format(
        "the stable time step {:.4g} s fell below the floor {:.4g} s (minDeltaT in "
        "system/controlDict), set by {} particle id {} at ({:.4g}, {:.4g}, {:.4g}) m through {}",
        lastStableDeltaT_, deltaTFloor(), p.kind[worst.index] == Kind::fluid ? "fluid" : "boundary",
        p.id[worst.index], x[0], x[1], x[2], why);
  }

  bool isWriteStep() {
    const RunControl& c = in_.control;
    if (c.writeControl == RunControl::WriteControl::timeStep) {
      return sim_->stepIndex() % static_cast<long>(c.writeInterval) == 0;
    }
    if (sim_->time() >= nextWriteTime_ * (1.0 - 1e-12)) {
      nextWriteTime_ = nextMultipleAfter(sim_->time(), in_.control.writeInterval);
      return true;
    }
    return false;
  }

  void write() { write(currentEnergy()); }
  void write(const EnergyRecord& energy) {
    fillAndWrite(sim_->particles(), currentTimeState(), energy);
  }

  TimeState currentTimeState() const {
    return timeState(sim_->time(), sim_->stepIndex(), sim_->boundaryWork());
  }

  TimeState timeState(double value, long index, double boundaryWork) const {
    const OutflowCount& out = sim_->outflow();
    TimeState t;
    t.value = value;
    t.index = index;
    t.deltaT = lastDeltaT_;
    t.outflowParticles = out.particles;
    t.outflowMass = out.mass;
    t.outflowEnergy = out.energy;
    t.boundaryWork = boundaryWork;
    t.initialEnergy = initialEnergy_;
    return t;
  }

  // Mass and energy bookkeeping (postProcessing/energy/<first time>/energy.dat): the start
  // state's row, and the reference of the dissipated column (restored on restart).
  void startEnergyBookkeeping() {
    const FluidEnergy start = fluidEnergy(sim_->particles());
    initialEnergy_ = in_.startTime.initialEnergy.value_or(start.mechanical());
    startEnergy_ = energyRecord(start, currentTimeState());
    lastEnergy_ = startEnergy_;
    growthCheck_.emplace(start.mass + in_.startTime.outflowMass, initialEnergy_, floorPoint(),
                         sim_->setup().domain, gravity());
    if (growthCheck_->active()) {
      log::info("Energy: gaining more than {} of the {:.6g} {} the flow can release, beyond the "
                "work done on it, counts as a breakdown (maxEnergyGrowth)",
                in_.control.maxEnergyGrowth, growthCheck_->releasable(), Dim == 2 ? "J/m" : "J");
    } else {
      log::info("Energy growth is not checked: {}", growthCheck_->reason());
    }
  }

  // The lowest point along gravity of the fixed boundaries (the domain's, if there are none):
  // the same at every time of the run, so a restart measures energy growth as the run did.
  Vec<Dim> floorPoint() const {
    const Domain<Dim>& domain = sim_->setup().domain;
    const Vec<Dim> g = gravity();
    const auto& p = sim_->particles();
    Vec<Dim> floor;
    for (int a = 0; a < Dim; ++a) floor[a] = g[a] > 0.0 ? domain.max[a] : domain.min[a];
    bool found = false;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != Kind::fixedBoundary) continue;
      if (!found || g.dot(p.position[i]) > g.dot(floor)) floor = p.position[i];
      found = true;
    }
    return floor;
  }

  EnergyRecord currentEnergy() const {
    return energyRecord(fluidEnergy(sim_->particles()), currentTimeState());
  }

  // The breakdown energy growth is (EnergyGrowthCheck), or "".
  std::string energyGrowth(const EnergyRecord& energy) const {
    return growthCheck_->check(energy, in_.control.maxEnergyGrowth, Dim);
  }

  // The file, opened (with the start row, unless a restart finds it there) when this run writes
  // its first time: a run stopped as bad input at its first step leaves it as it was.
  EnergyFile& energyFile() {
    if (!energyFile_) {
      const std::string first = io::listTimeDirectories(in_.caseDir).front().name;
      energyFile_.emplace(in_.caseDir / "postProcessing" / "energy" / first / "energy.dat", Dim,
                          startEnergy_.time);
      if (!energyFile_->hasStartRow()) energyFile_->append(startEnergy_);
    }
    return *energyFile_;
  }

  Vec<Dim> gravity() const {
    const auto g = sim_->setup().fluid.g;
    return fromXyz<Dim>({g[0], g[1], g[2]});
  }

  FluidEnergy fluidEnergy(const ParticleSet<Dim>& particles) const {
    return sph::fluidEnergy(particles, sim_->equationOfState(), gravity());
  }

  EnergyRecord energyRecord(const FluidEnergy& fluid, const TimeState& time) const {
    EnergyRecord r;
    r.time = time.value;
    r.fluid = fluid;
    r.outflowMass = time.outflowMass;
    r.outflowEnergy = time.outflowEnergy;
    r.boundaryWork = time.boundaryWork;
    r.initialEnergy = initialEnergy_;
    return r;
  }

  // The energy change from the start to the last written time, in the end summary.
  void reportEnergy() const {
    const EnergyRecord &a = startEnergy_, &b = lastEnergy_;
    if (!energyFile_ || b.time == a.time) return;
    const char* unit = Dim == 2 ? "J/m" : "J";
    log::info(
        "Energy from t = {:.12g} to {:.12g}: kinetic {:.6g} -> {:.6g}, potential {:.6g} -> {:.6g}, "
        "internal {:.6g} -> {:.6g} {}; work of moving boundaries {:.6g} {}; dissipated {:.6g} {} "
        "({})",
        a.time, b.time, a.fluid.kinetic, b.fluid.kinetic, a.fluid.potential, b.fluid.potential,
        a.fluid.internal, b.fluid.internal, unit, b.boundaryWork - a.boundaryWork, unit,
        b.dissipated() - a.dissipated(), unit,
        energyFile_->path().lexically_relative(in_.caseDir).string());
  }

  // The function objects due after this step, on the state as it is (or would be) written.
  // A function object that fails (a full disk, say) stops the run as bad input, with the
  // current state written first.
  void runFunctionObjects(bool writeStep) {
    if (in_.functions.empty()) return;
    bool filled = writeStep;  // write() has just filled metadata_
    try {
      in_.functions.execute(sim_->time(), sim_->stepIndex(), writeStep,
                            [&]() -> const io::ParticleFileData& {
                              if (!filled) fillState(sim_->particles(), sim_->time());
                              filled = true;
                              return metadata_;
                            });
    } catch (const InputError&) {
      if (!writeStep) writeIfNew(false);
      finishWriting();
      throw;
    }
  }

  void fillState(const ParticleSet<Dim>& particles, double time) {
    const Tait& eos = sim_->equationOfState();
    io::fillParticleData(
        particles, [&](double rho) { return eos.pressure(rho); }, metadata_);
    metadata_.time = time;
  }

  // The current state, unless it is on disk already (just written, or the start state).
  // (A time written here is shown to the function objects too, as every written time is.)
  void writeIfNew(bool runFunctions = true) {
    if (lastWrittenTime_ == sim_->time()) return;
    write();
    if (runFunctions) runFunctionObjects(true);
  }

  void fillAndWrite(const ParticleSet<Dim>& particles, const TimeState& time) {
    fillAndWrite(particles, time, energyRecord(fluidEnergy(particles), time));
  }

  void fillAndWrite(const ParticleSet<Dim>& particles, const TimeState& time,
                    const EnergyRecord& energy) {
    // The energy row first: a time directory on disk always has its row.
    lastEnergy_ = energy;
    energyFile().append(lastEnergy_);
    fillState(particles, time.value);
    // A name already taken by another time of this run (too few digits for the step) gets
    // more digits rather than overwriting it, as OpenFOAM does.
    while (true) {
      const std::string name = io::timeName(time.value, writeSettings_.timePrecision);
      const auto taken = writtenValues_.find(name);
      if (taken == writtenValues_.end() || taken->second == time.value) break;
      ++writeSettings_.timePrecision;
      log::warning("time {} needs more than {} digits: timePrecision raised to {}", time.value,
                   writeSettings_.timePrecision - 1, writeSettings_.timePrecision);
    }
    const std::string name = io::timeName(time.value, writeSettings_.timePrecision);
    writtenValues_[name] = time.value;
    lastWrittenTime_ = time.value;
    // The directory is written in the background while the solver goes on: most of a write
    // is waiting for fsync. One write at a time, so directories appear in time order.
    finishWriting();
    pendingWrite_ = std::async(std::launch::async, [this, data = metadata_, time, name,
                                                    settings = writeSettings_,
                                                    keep = in_.control.purgeWrite] {
      writeTimeDirectory(in_.caseDir, data, time, settings);
      purge(name, keep);
    });
  }

  // Waits for the write in flight; its error, if any, surfaces here.
  void finishWriting() {
    if (pendingWrite_.valid()) pendingWrite_.get();
  }

  // purgeWrite N keeps only the N latest time directories written by this run.
  // Runs on the writer thread (one write at a time), so written_ is its own.
  void purge(const std::string& name, int keep) {
    if (keep <= 0) return;
    std::erase(written_, name);  // rewritten: it is the newest again, not a second entry
    written_.push_back(name);
    bool removed = false;
    while (static_cast<int>(written_.size()) > keep) {
      // Renamed first, so that a crash never leaves a half-removed time directory behind.
      const fs::path dir = in_.caseDir / written_.front(), doomed = dir.string() + ".purge";
      fs::remove_all(doomed);
      fs::rename(dir, doomed);
      fs::remove_all(doomed);
      written_.erase(written_.begin());
      removed = true;
    }
    if (removed) io::writePvd(in_.caseDir);
  }

  void handleBreakdown(const std::string& what) {
    // The last good state becomes a normal time directory; the broken one goes to .failed.
    // (Particles removed at an outflow in the last step are gone from both states.)
    const TimeState good =
        timeState(sim_->previousTime(), sim_->previousStepIndex(), sim_->previousBoundaryWork());
    if (lastWrittenTime_ != good.value) fillAndWrite(sim_->previousState(), good);
    reportBreakdown(what, good.value);
  }

  // Energy grows slowly, over many steps: the last good state is the last written one (which
  // passed the check). The row of the time that failed goes to energy.dat all the same, so that
  // the growth can be seen there; a restart from the good state drops it.
  void handleEnergyGrowth(const std::string& what, const EnergyRecord& energy) {
    lastEnergy_ = energy;
    energyFile().append(energy);
    reportBreakdown(what, lastWrittenTime_);
  }

  // The current (broken) state to <time>.failed, and the one-line diagnosis.
  void reportBreakdown(const std::string& what, double goodTime) {
    finishWriting();
    fillState(sim_->particles(), sim_->time());
    const fs::path failed =
        writeFailedState(in_.caseDir, metadata_, currentTimeState(), writeSettings_);
    fmt::print(stderr,
               "sphFoam: numerical breakdown at t = {:.12g} (step {}): {}; last good state in {}, "
               "broken state in {}; likely cause: {}\n",
               sim_->time(), sim_->stepIndex(), what,
               io::timeName(goodTime, in_.control.timePrecision), failed.filename().string(),
               likelyCause());
  }

  // The settings that most often break a weakly-compressible run, checked in that order.
  std::string likelyCause() const {
    const RunControl& c = in_.control;
    if (!c.adjustTimeStep && lastStableDeltaT_ > 0.0 && lastDeltaT_ > 1.5 * lastStableDeltaT_) {
      return fmt::format(
          "the time step {:.3g} s is {:.1f} times the stable step {:.3g} s (system/controlDict: "
          "adjustTimeStep true, or a smaller deltaT)",
          lastDeltaT_, lastDeltaT_ / lastStableDeltaT_, lastStableDeltaT_);
    }
    if (!in_.models.artificialViscosity() &&
        in_.models.densityDiffusion == DensityDiffusion::none) {
      return "no artificial viscosity and no density diffusion (system/sphSchemes): the scheme "
             "needs some dissipation, artificial viscosity (alpha 0.01 to 0.1) or "
             "densityDiffusion (delta 0.1)";
    }
    if (c.cflNumber > 0.3) {
      return fmt::format("cflNumber {} is large (system/controlDict; 0.2 is safe)", c.cflNumber);
    }
    const double speed = sim_->maxFluidSpeed(), c0 = sim_->equationOfState().c0;
    if (const double wall = sim_->maxBoundarySpeed(); wall > 0.1 * c0) {
      return fmt::format(
          "a prescribed motion moves a boundary at {:.3g} m/s, more than a tenth of the speed of "
          "sound c0 = {:.3g} m/s (constant/motionProperties)",
          wall, c0);
    }
    if (speed > 0.1 * c0) {
      return fmt::format(
          "the flow reaches {:.3g} m/s, more than a tenth of the speed of sound c0 = {:.3g} m/s "
          "(constant/fluidProperties: a larger c0 or c0Coefficient)",
          speed, c0);
    }
    return "the resolution is too coarse for this flow (system/preProcessDict dx), or the "
           "geometry traps particles (check walls and the gate's motion)";
  }

  void reportProgress(std::chrono::steady_clock::time_point wallStart) {
    const auto [rhoMin, rhoMax] = sim_->fluidDensityRange();
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    log::info(
        "Time = {:<8} deltaT = {:.4e}  steps = {:<7} particles = {}  max|U| = {:.4f} m/s  "
        "rho = [{:.2f}, {:.2f}]  E = {:.6g} {} (dissipated {:.3g})  elapsed = {:.2f} s",
        io::timeName(sim_->time(), in_.control.timePrecision), lastDeltaT_,
        sim_->stepIndex() - lastStepsAtWrite_, sim_->particles().size(), sim_->maxFluidSpeed(),
        rhoMin, rhoMax, lastEnergy_.fluid.mechanical(), Dim == 2 ? "J/m" : "J",
        lastEnergy_.dissipated(), elapsed);
    lastStepsAtWrite_ = sim_->stepIndex();
    std::fflush(stdout);
  }

  // runTimeModifiable: re-reads controlDict when it changed (its time or size; a stat per
  // step). A bad edit keeps the old settings and warns, as OpenFOAM does. What is read takes
  // effect at once; startFrom and startTime (of the start only) and functions (read at the
  // start) excepted.
  void checkControlDict() {
    if (!in_.control.runTimeModifiable) return;
    const fs::path file = in_.caseDir / "system" / "controlDict";
    const std::optional<FileStamp> stamp = fileStamp(file);
    if (!stamp || stamp == in_.controlDictStamp) return;
    in_.controlDictStamp = stamp;
    try {
      RunControl updated = readRunControl(Dictionary::read(file));
      RunControl& c = in_.control;
      c.endTime = updated.endTime;
      c.stopAt = updated.stopAt;
      c.deltaT = updated.deltaT;
      c.adjustTimeStep = updated.adjustTimeStep;
      c.cflNumber = updated.cflNumber;
      c.maxDeltaT = updated.maxDeltaT;
      c.minDeltaT = updated.minDeltaT;
      c.maxEnergyGrowth = updated.maxEnergyGrowth;
      c.writeInterval = updated.writeInterval;
      c.writeControl = updated.writeControl;
      c.purgeWrite = updated.purgeWrite;
      c.runTimeModifiable = updated.runTimeModifiable;
      c.binary = updated.binary;
      c.compression = updated.compression;
      writeSettings_.file = {c.binary, c.compression};
      // (A precision raised for a name collision stays unless the edit sets another.)
      if (updated.timePrecision != c.timePrecision) {
        writeSettings_.timePrecision = updated.timePrecision;
      }
      c.timePrecision = updated.timePrecision;
      nextWriteTime_ = nextMultipleAfter(sim_->time(), in_.control.writeInterval);
      log::info("Re-read {}: endTime = {}, writeInterval = {}, stopAt = {}", file.string(),
                c.endTime, c.writeInterval, stopAtName(c.stopAt));
    } catch (const InputError& e) {
      log::warning("{} (keeping the previous settings)", e.what());
    }
  }

  static const char* stopAtName(RunControl::StopAt s) {
    switch (s) {
      case RunControl::StopAt::endTime: return "endTime";
      case RunControl::StopAt::writeNow: return "writeNow";
      case RunControl::StopAt::noWriteNow: return "noWriteNow";
      case RunControl::StopAt::nextWrite: return "nextWrite";
    }
    return "";
  }

  CaseInput in_;
  std::optional<Simulation<Dim>> sim_;
  io::ParticleFileData metadata_;
  WriteSettings writeSettings_;
  double nextWriteTime_ = 0.0;
  double lastDeltaT_ = 0.0;
  double particleSteps_ = 0.0;  // of this run (the count changes with outflow)
  double lastStableDeltaT_ = 0.0;  // what the CFL condition allowed at the last step
  double lastWrittenTime_ = 0.0;  // the start state is on disk already
  long lastStepsAtWrite_ = 0;
  std::vector<std::string> written_;             // by this run, oldest first (for purgeWrite)
  std::map<std::string, double> writtenValues_;  // name -> time, to catch name collisions
  std::future<void> pendingWrite_;                // the time directory being written
  std::optional<EnergyFile> energyFile_;          // postProcessing/energy/<first time>/energy.dat
  double initialEnergy_ = 0.0;                    // mechanical energy at the case's first time
  EnergyRecord startEnergy_, lastEnergy_;         // at the start and the last written time
  std::optional<EnergyGrowthCheck> growthCheck_;  // energy growth as a breakdown
};

}  // namespace

int sphFoamMain(int argc, char** argv) {
  io::captureVtkErrors();
  return runApplication(
      argc, argv, "sphFoam",
      "Weakly-compressible SPH solver for free-surface flows: advances the particles of a case "
      "from its start time directory to endTime.",
      [](const Arguments&, const fs::path& caseDir) {
        CaseInput in = readCase(caseDir);
        if (in.finished) {
          log::info("The latest time {} is at or after endTime {}: nothing to do\nEnd",
                    in.startName, in.control.endTime);
          return exitCode::ok;
        }
        if (in.start.dimension == 2) return TimeLoop<2>(std::move(in)).run();
        return TimeLoop<3>(std::move(in)).run();
      });
}

}  // namespace sph
