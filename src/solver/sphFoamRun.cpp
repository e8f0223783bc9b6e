#include "solver/sphFoamRun.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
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
#ifdef SPHFOAM_MPI
#include "parallel/communicator.h"
#endif
#include "solver/breakdownDiagnosis.h"
#include "solver/caseInput.h"
#include "solver/parallelRun.h"
#include "solver/caseState.h"
#include "solver/energyBookkeeping.h"
#include "solver/functionObjectList.h"
#include "solver/runControl.h"
#include "solver/runObserver.h"
#include "solver/runTime.h"
#include "solver/simulation.h"
#include "solver/threadGovernor.h"
#include "solver/timeWriter.h"

namespace fs = std::filesystem;

namespace sph {

namespace {

// The time loop of sphFoam: the clock (RunTime) steps the simulation; the observers (energy
// bookkeeping, breakdown diagnosis) and the function objects watch it; the state is written at
// the clock's write times (doc/design.md section 4.4).
template <int Dim>
class TimeLoop {
 public:
  explicit TimeLoop(CaseInput in)
      : in_(std::move(in)),
        sim_(makeSimulation(in_)),
        runTime_(in_.caseDir, in_.control, in_.controlDictStamp, sim_.time(), sim_.stepIndex(),
                 {sim_.smoothingLength(), sim_.equationOfState().c0, sim_.viscousStepLimit()},
                 [this] {
                   write();
                   runFunctionObjects(true);
                 }),
        writer_(in_.caseDir),
        energy_(EnergyBookkeeping<Dim>::of(sim_, in_.caseDir), runTime_, in_.caseDir, in_.startTime),
        diagnosis_(sim_, runTime_, in_.caseDir, in_.caseDir / in_.startName / "particles.vtp"),
        metadata_(in_.start) {  // keeps the field data; particle arrays are refilled at writes
    sim_.setOutflow({in_.startTime.outflowParticles, in_.startTime.outflowMass,
                     in_.startTime.outflowEnergy});
    sim_.setBoundaryWork(in_.startTime.boundaryWork);
  }

  int run() {
    logStart();
    in_.functions.executeStart(in_.start, runTime_.timeIndex());
    for (RunObserver<Dim>* o : observers_) o->begin(currentTimeState());

    sim_.phases() = PhaseClock();  // the wall time of the loop, phase by phase, from now
    const auto wallStart = std::chrono::steady_clock::now();
    const long firstStep = runTime_.timeIndex();
    lastStepsAtWrite_ = firstStep;
    int exitCode = exitCode::ok;
    ThreadGovernor governor(runTime_.control().followFreeCores ? omp_get_max_threads() : 1);
    const int maxThreads = omp_get_max_threads();
    while (runTime_.loop()) {
      governor.update();
      if (!evolve() || (runTime_.writeTime() && !checkAndWrite(wallStart))) {
        exitCode = exitCode::breakdown;  // reported; the last good state is on disk
        break;
      }
      const auto timed = sim_.phases().time(Phase::functionObjects);
      runFunctionObjects(runTime_.writeTime());
    }
    if (exitCode == exitCode::ok) exitCode = runTime_.exitStatus();
    {
      const auto timed = sim_.phases().time(Phase::writes);
      writer_.finish();
    }
    {
      const auto timed = sim_.phases().time(Phase::functionObjects);
      in_.functions.end();
    }

    sim_.phases().settle();
    const double wall = sim_.phases().total();
    const auto& p = sim_.particles();
    log::info("\nEnd of run: t = {:.12g}, {} steps, {} particles", runTime_.value(),
              runTime_.timeIndex() - firstStep, p.size());
    if (const OutflowCount& out = sim_.outflow(); out.particles > 0) {
      log::info("Outflow: {} fluid particles ({:.6g} kg{}) have left the domain since the start",
                out.particles, out.mass, Dim == 2 ? " per metre" : "");
    }
    if (const long putBack = sim_.particlesPutBack(); putBack > 0) {
      log::info("noPenetration: {} times a fluid particle was put back in front of a wall this run",
                putBack);
    }
    for (RunObserver<Dim>* o : observers_) o->end();
    log::info(
        "Wall time {:.3f} s, {:.4g} particle-steps per second ({} evaluations per step, "
        "{:.1f} ns per particle-step, {} threads{})",
        wall, wall > 0 ? particleSteps_ / wall : 0.0,
        Simulation<Dim>::Integrator::evaluationsPerStep,
        particleSteps_ > 0 ? wall / particleSteps_ * 1e9 : 0.0, maxThreads,
        governor.changes() > 0
            ? fmt::format(" at most, {} at the end: {} change{} to follow the free cores",
                          governor.threads(), governor.changes(), governor.changes() > 1 ? "s" : "")
            : std::string());
    log::info("{}", phaseTable(sim_.phases(), particleSteps_));
    return exitCode;
  }

 private:
  static Simulation<Dim> makeSimulation(const CaseInput& in) {
    SimulationSetup<Dim> setup = makeSimulationSetup<Dim>(
        in.start, in.models, in.fluid, in.motionDict ? &*in.motionDict : nullptr);
    if (in.motionDict) log::settings(in.motionDict->fileName(), in.motionDict->settings());
    ParticleSet<Dim> particles = io::toParticleSet<Dim>(in.start);
    if (in.start.referencePosition.empty() && in.startTime.index > 0 &&
        particles.count(Kind::movingBoundary) > 0) {
      // Written by an older sphFoam: the moving bodies' reference positions follow from where
      // the motion has taken them (to round-off).
      referenceFromPositions(particles, setup.boundaries.posesAt(in.startTime.value));
      log::info(
          "{} has no referencePosition: the moving bodies' start positions are taken back "
          "from their motion at t = {}",
          (in.caseDir / in.startName / "particles.vtp").string(), in.startTime.value);
    }
    return Simulation<Dim>(std::move(setup), std::move(particles), in.startTime.value,
                           in.startTime.index);
  }

  void logStart() const {
    const auto& p = sim_.particles();
    const RunControl& c = runTime_.control();
    log::info("Particles: {} ({} fluid, {} fixed boundary, {} moving boundary), {}D", p.size(),
              p.count(Kind::fluid), p.count(Kind::fixedBoundary), p.count(Kind::movingBoundary),
              Dim);
    log::settings("Active models:", in_.models.describe(in_.start.dx, in_.fluid.nu));
    log::info("Threads: {}{}", omp_get_max_threads(),
              c.followFreeCores && omp_get_max_threads() > 1
                  ? " (fewer while other programs take cores: followFreeCores)"
                  : "");
    if (c.adjustTimeStep) {
      log::info("Time step: cflNumber {}, at most {} s; below {:.4g} s it counts as a breakdown{}",
                c.cflNumber, c.maxDeltaT, runTime_.deltaTFloor(),
                c.minDeltaT > 0.0
                    ? ""
                    : " (minDeltaT default: a hundredth of the step at rest, cflNumber h / c0, "
                      "or 0.125 h^2 / nu with laminar viscosity if smaller)");
    }
    log::info("Starting time loop at t = {} (step {})\n", runTime_.value(), runTime_.timeIndex());
  }

  // One step, or none where the stable step has collapsed; false after a breakdown: the last
  // good state (before the step) becomes a normal time directory, the broken one goes to
  // .failed. (Particles removed at an outflow in the last step are gone from both states.)
  bool evolve() {
    const std::size_t particles = sim_.particles().size();  // of this step (outflow changes it)
    {
      const auto timed = sim_.phases().time(Phase::update);
      if (runTime_.advance(sim_)) particleSteps_ += static_cast<double>(particles);
    }
    const auto timed = sim_.phases().time(Phase::checks);
    for (RunObserver<Dim>* o : observers_) {
      const std::string broken = o->afterStep();
      if (broken.empty()) continue;
      const TimeState good =
          timeState(sim_.previousTime(), sim_.previousStepIndex(), sim_.previousBoundaryWork());
      if (runTime_.lastWrittenTime() != good.value) write(sim_.previousState(), good);
      stopAtBreakdown(broken, good.value);
      return false;
    }
    return true;
  }

  // Writes the state of a write time and logs the progress line, unless an observer finds the
  // state broken (then false, and the last written state is the last good one).
  bool checkAndWrite(std::chrono::steady_clock::time_point wallStart) {
    const TimeState now = currentTimeState();
    for (RunObserver<Dim>* o : observers_) {
      const auto timed = sim_.phases().time(Phase::checks);
      if (const std::string broken = o->beforeWrite(now); !broken.empty()) {
        stopAtBreakdown(broken, runTime_.lastWrittenTime());
        return false;
      }
    }
    const auto timed = sim_.phases().time(Phase::writes);
    write();
    reportProgress(wallStart);
    return true;
  }

  // The observers report the broken state now (diagnosis: <time>.failed and the message).
  void stopAtBreakdown(const std::string& what, double goodTime) {
    writer_.finish();
    fillState(sim_.particles(), runTime_.value());
    const TimeState now = currentTimeState();
    for (RunObserver<Dim>* o : observers_) o->atBreakdown(what, metadata_, now, goodTime);
  }

  TimeState currentTimeState() const {
    return timeState(runTime_.value(), runTime_.timeIndex(), sim_.boundaryWork());
  }

  TimeState timeState(double value, long index, double boundaryWork) const {
    const OutflowCount& out = sim_.outflow();
    TimeState t;
    t.value = value;
    t.index = index;
    t.deltaT = runTime_.deltaT();
    t.outflowParticles = out.particles;
    t.outflowMass = out.mass;
    t.outflowEnergy = out.energy;
    t.boundaryWork = boundaryWork;
    t.initialEnergy = energy_.initialEnergy();
    return t;
  }

  // The function objects due after this step, on the state as it is (or would be) written.
  // A function object that fails (a full disk, say) stops the run as bad input, with the
  // current state written first.
  void runFunctionObjects(bool writeStep) {
    if (in_.functions.empty()) return;
    bool filled = writeStep;  // write() has just filled metadata_
    try {
      in_.functions.execute(runTime_.value(), runTime_.timeIndex(), writeStep,
                            [&]() -> const io::ParticleFileData& {
                              if (!filled) fillState(sim_.particles(), runTime_.value());
                              filled = true;
                              return metadata_;
                            });
    } catch (const InputError&) {
      if (!writeStep && runTime_.lastWrittenTime() != runTime_.value()) write();
      writer_.finish();
      throw;
    }
  }

  void fillState(const ParticleSet<Dim>& particles, double time) {
    const Tait& eos = sim_.equationOfState();
    io::fillParticleData(
        particles, [&](double rho) { return eos.pressure(rho); }, metadata_);
    metadata_.time = time;
  }

  void write() { write(sim_.particles(), currentTimeState()); }
  // The observers see each time first (the energy row: a time directory on disk always has
  // its row); the directory is written in the background while the solver goes on.
  void write(const ParticleSet<Dim>& particles, const TimeState& time) {
    for (RunObserver<Dim>* o : observers_) o->atWrite(particles, time);
    fillState(particles, time.value);
    std::string name = runTime_.writeName(time.value);
    writer_.write(metadata_, time, std::move(name), runTime_.writeSettings(),
                  runTime_.control().purgeWrite);
  }

  void reportProgress(std::chrono::steady_clock::time_point wallStart) {
    const auto [rhoMin, rhoMax] = sim_.fluidDensityRange();
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    const EnergyRecord& energy = energy_.last();
    log::info(
        "Time = {:<8} deltaT = {:.4e}  steps = {:<7} particles = {}  max|U| = {:.4f} m/s  "
        "rho = [{:.2f}, {:.2f}]  E = {:.6g} {} (dissipated {:.3g})  elapsed = {:.2f} s",
        runTime_.timeName(), runTime_.deltaT(), runTime_.timeIndex() - lastStepsAtWrite_,
        sim_.particles().size(), sim_.maxFluidSpeed(), rhoMin, rhoMax, energy.fluid.mechanical(),
        Dim == 2 ? "J/m" : "J", energy.dissipated(), elapsed);
    lastStepsAtWrite_ = runTime_.timeIndex();
    std::fflush(stdout);
  }

  CaseInput in_;
  Simulation<Dim> sim_;
  RunTime runTime_;
  TimeWriter writer_;
  EnergyBookkeeping<Dim> energy_;
  BreakdownDiagnosis<Dim> diagnosis_;
  const std::array<RunObserver<Dim>*, 2> observers_{&diagnosis_, &energy_};
  io::ParticleFileData metadata_;
  double particleSteps_ = 0.0;  // of this run (the count changes with outflow)
  long lastStepsAtWrite_ = 0;
};

}  // namespace

int sphFoamMain(int argc, char** argv) {
  io::captureVtkErrors();
  // -parallel: MPI first, so that only rank 0 prints (the banner, the log), as OpenFOAM's master.
  const bool parallelRun = std::any_of(
      argv + 1, argv + argc, [](const char* a) { return std::strcmp(a, "-parallel") == 0; });
#ifdef SPHFOAM_MPI
  std::optional<parallel::Communicator> world;
  if (parallelRun) {
    world.emplace();
    if (world->rank() != 0 && !std::freopen("/dev/null", "w", stdout)) {
      fmt::print(stderr, "sphFoam: error: rank {}: cannot send its output to /dev/null\n", world->rank());
      return exitCode::badInput;
    }
  }
#endif
  return runApplication(
      argc, argv, "sphFoam",
      "Weakly-compressible SPH solver for free-surface flows: advances the particles of a case "
      "from its start time directory to endTime.",
      [&](const Arguments& args, const fs::path& caseDir) {
        if (args.found("logRanks") && !parallelRun)
          throw InputError("-logRanks: only with -parallel (the log of each rank of a parallel run)");
        if (parallelRun) {
#ifdef SPHFOAM_MPI
          return runParallel(caseDir, *world, args.found("logRanks"));
#else
          throw InputError(
              "-parallel: this sphFoam was built without MPI (install libopenmpi-dev and build "
              "again: doc/parallel.md)");
#endif
        }
        CaseInput in = readCase(caseDir, caseDir);
        if (in.finished) {
          log::info("The latest time {} is at or after endTime {}: nothing to do\nEnd",
                    in.startName, in.control.endTime);
          return exitCode::ok;
        }
        if (in.start.dimension == 2) return TimeLoop<2>(std::move(in)).run();
        return TimeLoop<3>(std::move(in)).run();
      },
      {{"parallel", "", "run a decomposed case (decomposePar) over the ranks of mpirun, each in "
                        "its processor directory (doc/parallel.md)"},
       {"logRanks", "", "with -parallel: each rank but 0 writes its log to "
                        "processor<rank>/log.sphFoam (rank 0's is the run's output)"}});
}

}  // namespace sph
