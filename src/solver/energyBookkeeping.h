#pragma once
// The mass and energy bookkeeping of a run (doc/design.md section 9.3), an observer of its time
// loop: the row of energy.dat (energyFile.h) of the start and of every time written, energy
// growth as a breakdown at every write time (energyGrowth.h), and the energy line of the end
// summary. The same for a parallel run (doc/parallel.md 2.4): each rank's own particles, their
// energies merged exactly over the ranks (the same bits on every rank, so every rank finds the
// same growth), rank 0 writing the file.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/log.h"
#include "io/timeDirectories.h"
#include "models/energy.h"
#include "solver/energyFile.h"
#include "solver/energyGrowth.h"
#include "solver/runObserver.h"
#include "solver/runTime.h"
#include "solver/simulation.h"

namespace sph {

// The lowest point along gravity of the fixed boundary particles (nullopt: none): with them
// the tank's floor, the same at every time of the run, so a restart measures energy growth as
// the run did.
template <int Dim>
std::optional<Vec<Dim>> lowestFixedBoundary(const ParticleSet<Dim>& p, const Vec<Dim>& gravity) {
  std::optional<Vec<Dim>> floor;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == Kind::fixedBoundary && (!floor || gravity.dot(p.position[i]) > gravity.dot(*floor)))
      floor = p.position[i];
  return floor;
}

// Where there are no fixed boundaries: the domain's side that gravity points to.
template <int Dim>
Vec<Dim> domainFloor(const Domain<Dim>& domain, const Vec<Dim>& gravity) {
  Vec<Dim> floor;
  for (int a = 0; a < Dim; ++a) floor[a] = gravity[a] > 0.0 ? domain.max[a] : domain.min[a];
  return floor;
}

template <int Dim>
class EnergyBookkeeping final : public RunObserver<Dim> {
 public:
  // The fluid's energy of a state: of its particles, or (parallel) merged over the ranks.
  using EnergyOf = std::function<FluidEnergy(const ParticleSet<Dim>&)>;
  struct Setup {
    EnergyOf energyOf;
    std::function<const ParticleSet<Dim>&()> now;  // the state now (a rank's own particles)
    Domain<Dim> domain;
    Vec<Dim> gravity;
    Vec<Dim> floor;  // the lowest point the water can reach
    // Where the case's times are: the case (and processor0 in parallel, whose case may hold
    // none); energy.dat goes to postProcessing/energy/<the first of them>.
    std::vector<std::filesystem::path> timesDirs;
    bool writesFile = true;  // false: a parallel run's rank other than 0
  };

  // The serial run's: the simulation's particles.
  static Setup of(const Simulation<Dim>& sim, const std::filesystem::path& caseDir) {
    const auto g = sim.setup().fluid.g;
    const Vec<Dim> gravity = fromXyz<Dim>({g[0], g[1], g[2]});
    const Tait eos = sim.equationOfState();
    return {[eos, gravity](const ParticleSet<Dim>& p) { return sph::fluidEnergy(p, eos, gravity); },
            [&sim]() -> const ParticleSet<Dim>& { return sim.particles(); },
            sim.setup().domain,
            gravity,
            lowestFixedBoundary(sim.particles(), gravity).value_or(domainFloor(sim.setup().domain, gravity)),
            {caseDir},
            true};
  }

  // start: the time state of the start time directory (on restart, the case's initial energy
  // and the mass gone through outflow sides).
  EnergyBookkeeping(Setup setup, const RunTime& runTime, std::filesystem::path caseDir,
                    const TimeState& start)
      : setup_(std::move(setup)),
        runTime_(runTime),
        caseDir_(std::move(caseDir)),
        startInitialEnergy_(start.initialEnergy),
        startOutflowMass_(start.outflowMass) {}

  // Mechanical energy of the fluid at the case's first time: the reference of the dissipated
  // column (restored on restart), written to every uniform/time.
  double initialEnergy() const { return initialEnergy_; }
  // The record of the last time written (the start's at first).
  const EnergyRecord& last() const { return lastEnergy_; }

  // The start state's row, and the reference of the dissipated column (restored on restart).
  void begin(const TimeState& now) override {
    const FluidEnergy start = setup_.energyOf(setup_.now());
    initialEnergy_ = startInitialEnergy_.value_or(start.mechanical());
    startEnergy_ = record(start, now);
    lastEnergy_ = startEnergy_;
    growthCheck_.emplace(start.mass + startOutflowMass_, initialEnergy_, setup_.floor,
                         setup_.domain, setup_.gravity);
    if (growthCheck_->active()) {
      log::info("Energy: gaining more than {} of the {:.6g} {} the flow can release, beyond the "
                "work done on it, counts as a breakdown (maxEnergyGrowth)",
                runTime_.control().maxEnergyGrowth, growthCheck_->releasable(),
                Dim == 2 ? "J/m" : "J");
    } else {
      log::info("Energy growth is not checked: {}", growthCheck_->reason());
    }
  }

  // The energy growth (EnergyGrowthCheck), or "". Energy grows slowly, over many steps: the
  // last good state is the last written one (which passed the check). The row of the time that
  // failed goes to energy.dat all the same, so that the growth can be seen there; a restart
  // from the good state drops it.
  std::string beforeWrite(const TimeState& now) override {
    const EnergyRecord energy = record(setup_.energyOf(setup_.now()), now);
    const std::string grew =
        growthCheck_->check(energy, runTime_.control().maxEnergyGrowth, Dim);
    if (!grew.empty()) {
      append(energy);
      return grew;
    }
    checked_ = energy;
    return "";
  }

  // The row first: a time directory on disk always has its row.
  void atWrite(const ParticleSet<Dim>& particles, const TimeState& time) override {
    const bool checked = checked_ && checked_->time == time.value;
    append(checked ? *checked_ : record(setup_.energyOf(particles), time));
    checked_.reset();
  }

  // The energy change from the start to the last written time, in the end summary.
  void end() override {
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
        energyFile_->path().lexically_relative(caseDir_).string());
  }

 private:
  void append(const EnergyRecord& energy) {
    lastEnergy_ = energy;
    if (setup_.writesFile) file().append(lastEnergy_);
  }

  // The file, opened (with the start row, unless a restart finds it there) when this run writes
  // its first time: a run stopped as bad input at its first step leaves it as it was.
  EnergyFile& file() {
    if (!energyFile_) {
      std::optional<io::TimeDirectory> first;
      for (const auto& dir : setup_.timesDirs)
        for (const io::TimeDirectory& t : io::listTimeDirectories(dir))
          if (!first || t.value < first->value) first = t;
      energyFile_.emplace(caseDir_ / "postProcessing" / "energy" / first->name / "energy.dat", Dim,
                          startEnergy_.time);
      if (!energyFile_->hasStartRow()) energyFile_->append(startEnergy_);
    }
    return *energyFile_;
  }

  EnergyRecord record(const FluidEnergy& fluid, const TimeState& time) const {
    EnergyRecord r;
    r.time = time.value;
    r.fluid = fluid;
    r.outflowMass = time.outflowMass;
    r.outflowEnergy = time.outflowEnergy;
    r.boundaryWork = time.boundaryWork;
    r.initialEnergy = initialEnergy_;
    return r;
  }

  Setup setup_;
  const RunTime& runTime_;
  std::filesystem::path caseDir_;
  std::optional<double> startInitialEnergy_;
  double startOutflowMass_ = 0.0;
  std::optional<EnergyFile> energyFile_;  // postProcessing/energy/<first time>/energy.dat
  double initialEnergy_ = 0.0;            // mechanical energy at the case's first time
  EnergyRecord startEnergy_, lastEnergy_;  // at the start and the last written time
  std::optional<EnergyRecord> checked_;    // of the write time beforeWrite checked
  std::optional<EnergyGrowthCheck> growthCheck_;  // energy growth as a breakdown
};

}  // namespace sph
