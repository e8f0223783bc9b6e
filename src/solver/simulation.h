#pragma once
// The physics of one run: the particle state, the selected models and the time scheme. The
// time loop (run control, writing, signals) drives it through evaluate() and advance().
#include <algorithm>
#include <functional>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/dictionary.h"
#include "core/domain.h"
#include "core/log.h"
#include "core/phaseClock.h"
#include "integrators/timeIntegrator.h"
#include "integrators/timeStep.h"
#include "io/particleFile.h"
#include "models/boundaryPower.h"
#include "models/energy.h"
#include "models/fluidProperties.h"
#include "models/interaction.h"
#include "models/mdbc.h"
#include "models/modelSettings.h"
#include "models/particleShifting.h"
#include "models/shepard.h"
#include "models/spsTurbulence.h"
#include "models/tait.h"
#include "motion/motion.h"
#include "motion/readMotions.h"
#include "neighbours/neighbourList.h"
#include "particles/particleSet.h"

namespace sph {

template <int Dim>
struct SimulationSetup {
  ModelSettings models;
  FluidProperties fluid;
  Domain<Dim> domain;
  double dx = 0.0;
  BoundaryKinematics<Dim> boundaries;
};

// Which bodies of the file have moving particles (index: body id).
inline std::vector<bool> movingBodies(const io::ParticleFileData& particles) {
  std::vector<bool> moves(particles.bodyNames.size(), false);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const auto b = static_cast<std::size_t>(particles.body[i]);
    if (particles.kind[i] == static_cast<std::uint8_t>(Kind::movingBoundary) && b < moves.size())
      moves[b] = true;
  }
  return moves;
}

// The setup of a run from its particles (domain, bodies) and the dictionaries read; the motion
// dictionary may be absent (then moving bodies stay put, with a warning). bodyMoves: which
// bodies move (movingBodies(particles) unless given: a parallel run's subdomain holds only some
// of them).
template <int Dim>
SimulationSetup<Dim> makeSimulationSetup(const io::ParticleFileData& particles,
                                         const ModelSettings& models, const FluidProperties& fluid,
                                         const Dictionary* motionDict,
                                         std::optional<std::vector<bool>> bodyMoves = std::nullopt) {
  SimulationSetup<Dim> setup;
  setup.models = models;
  setup.fluid = fluid;
  setup.dx = particles.dx;
  setup.domain.min = fromXyz<Dim>(particles.domainMin);
  setup.domain.max = fromXyz<Dim>(particles.domainMax);
  for (int a = 0; a < Dim; ++a) {
    const int xyz = Dim == 2 && a == 1 ? 2 : a;  // 2D lives in the x-z plane
    setup.domain.periodic[a] = particles.periodic[xyz];
    setup.domain.outflow[2 * a] = particles.outflow[2 * xyz];
    setup.domain.outflow[2 * a + 1] = particles.outflow[2 * xyz + 1];
  }
  const std::vector<bool> moves = bodyMoves ? *bodyMoves : movingBodies(particles);
  if (motionDict) {
    setup.boundaries.motions = readMotions<Dim>(*motionDict, particles.bodyNames, moves);
  } else if (std::find(moves.begin(), moves.end(), true) != moves.end()) {
    log::warning("no constant/motionProperties: moving bodies stay put");
  }
  return setup;
}

struct OutflowCount {
  long particles = 0;
  double mass = 0.0;  // kg (per metre of width in 2D)
  double energy = 0.0;  // their mechanical energy as they left (J; per metre of width in 2D)
};

// What left through outflow sides in one step, exactly summed so that a parallel run merges the
// ranks' into the serial run's bits (doc/parallel.md section 2.4).
struct OutflowStep {
  long particles = 0;
  ExactSum mass, energy;
};

template <int Dim>
class Simulation {
 public:
  using Integrator = TimeIntegrator<Dim>;
  // Verlet skin of the neighbour list, as a fraction of the support: lists are rebuilt (and
  // memory reordered by cell) when a particle has moved half of it, every 10 steps or so.
  static constexpr double skinFraction = 0.2;

  Simulation(SimulationSetup<Dim> setup, ParticleSet<Dim> particles, double time, long stepIndex)
      : setup_(std::move(setup)),
        particles_(std::move(particles)),
        eos_(setup_.fluid.equationOfState()),
        h_(setup_.models.hdx * setup_.dx),
        neighbours_(setup_.domain, 2.0 * h_, skinFraction * 2.0 * h_),
        rates_(selectRates<Dim>(setup_.models)),
        shepard_(selectShepard<Dim>(setup_.models)),
        integrator_(setup_.models.timeScheme),
        time_(time),
        stepIndex_(stepIndex) {
    const auto g = setup_.fluid.g;
    gravity_ = fromXyz<Dim>({g[0], g[1], g[2]});
    const FluidProperties& fluid = setup_.fluid;
    coefficients_ = {h_,
                     setup_.models.alpha,
                     setup_.models.beta,
                     setup_.models.xsphEpsilon,
                     fluid.nu,
                     setup_.models.diffusionDelta * h_ * fluid.c0,
                     fluid.rho0 / (fluid.c0 * fluid.c0),
                     setup_.models.penetrationBeta,
                     setup_.models.riemannEta};
    setup_.boundaries.rho0 = setup_.fluid.rho0;
    // A set without reference positions (preProcess's) holds every particle at its reference:
    // the moving bodies are placed where their motions have them at the current time. A state
    // written by sphFoam carries them, and its positions stay as written (bitwise).
    const BodyPoses<Dim> now = setup_.boundaries.posesAt(time_);
    if (particles_.referencePosition.size() != particles_.size()) {
      particles_.referencePosition = particles_.position;
      placeBoundaries(particles_, now);
    }
    setBoundaryVelocities(particles_, now);
    if (setup_.models.boundary == BoundaryModel::mDBC) mdbc_.emplace(setup_.models, h_, particles_);
    if (setup_.models.turbulence == TurbulenceModel::sps) {
      sps_.emplace(setup_.models.kernel, h_,
                   SpsCoefficients{setup_.models.smagorinsky, setup_.models.spsIsotropic, setup_.dx});
    }
    if (setup_.models.shifting == ShiftingModel::fickian) {
      const double threshold = setup_.models.shiftingFreeSurface > 0.0 ? setup_.models.shiftingFreeSurface
                               : Dim == 2                               ? 1.5
                                                                        : 2.75;
      shifting_.emplace(setup_.models.kernel, h_,
                        ShiftingCoefficients{setup_.models.shiftingCoefficient, threshold});
    }
  }

  // First half of a step: the rates at the current state; returns the stable time step.
  TimeStepLimits evaluate() {
    {
      const auto timed = phases_.time(Phase::neighbourSearch);
      if (neighbours_.stale(particles_.position)) reorderAndRebuild();
    }
    if (mdbc_) setup_.boundaries.posesAt(time_, nowPoses_);
    evaluateAt(particles_.position, particles_.velocity, particles_.density, nowPoses_, lastRates_);
    if (shifting_) {
      const auto timed = phases_.time(Phase::forces);
      shifting_->measure(state_, particles_.kind, neighbours_);
    }
    if (mdbc_) {
      // The boundary densities mDBC gave are the state's: the integrator keeps them through the
      // step (their rates are zero) and the time directories write them.
      for (std::size_t i = 0; i < particles_.size(); ++i)
        if (isBoundary(particles_.kind[i])) particles_.density[i] = state_[i].density;
    }
    TimeStepLimits limits = timeStepLimits(lastRates_, state_, particles_.kind.data(), h_, counted());
    limits.viscous = viscousStepLimit();
    return limits;
  }

  // The step limit of laminar viscosity, 0.125 h^2 / nu (Morris et al. 1997), with the SPS
  // model's largest eddy viscosity added to nu; infinite without either.
  double viscousStepLimit() const {
    double nu = setup_.models.viscosity == ViscosityModel::laminar ? setup_.fluid.nu : 0.0;
    if (sps_) nu += sps_->maxEddyViscosity();
    return nu > 0.0 ? 0.125 * h_ * h_ / nu : std::numeric_limits<double>::infinity();
  }

  // Second half: advances by dt with the rates of evaluate(), to the time endTime if given (a
  // write time the step lands on: the moving bodies are placed exactly there), else t + dt. The
  // state before the step is kept (previousState) so that a breakdown can still write the last
  // good state.
  void advance(double dt, std::optional<double> endTime = std::nullopt) {
    const double end = endTime.value_or(time_ + dt);
    previous_.position = particles_.position;  // copy-assignment reuses the storage
    previous_.velocity = particles_.velocity;
    previous_.density = particles_.density;
    previous_.time = time_;
    previous_.stepIndex = stepIndex_;
    previous_.boundaryWork = boundaryWork_;
    if (setup_.domain.hasPeriodicAxis()) previous_.referencePosition = particles_.referencePosition;  // may wrap
    // The bodies' poses once per step; the particle loops only apply them.
    setup_.boundaries.posesAt(time_ + 0.5 * dt, halfPoses_);
    setup_.boundaries.posesAt(end, endPoses_);
    integrator_.advance(particles_, lastRates_, dt, {halfPoses_, endPoses_, setup_.boundaries.rho0},
                        [this](auto& x, auto& v, auto& rho, Rates<Dim>& rates) {
                          if (beforeMidStep_) beforeMidStep_(x, v, rho);  // once a step: no cost
                          evaluateAt(x, v, rho, halfPoses_, rates);
                        });
    // Work of the moving boundaries over the step: their power at the half-step state (the last
    // evaluation, whose rates made the step) times dt.
    if (boundaryPower_.active()) {
      const auto timed = phases_.time(Phase::forces);
      lastPower_ = boundaryPower_.sum(state_, particles_.kind, neighbours_, coefficients_, counted());
      boundaryWork_ += dt * lastPower_.value();
    }
    if (shifting_) shifting_->shift(particles_.kind, dt, particles_.position);
    if (setup_.models.noPenetration) {
      if (const auto timed = phases_.time(Phase::neighbourSearch); neighbours_.stale(particles_.position))
        neighbours_.build(particles_.position, particles_.id, particles_.kind);
      putBack_ += keepFluidInFrontOfWalls(particles_, neighbours_, endPoses_, setup_.dx);
    }
    if (setup_.domain.hasPeriodicAxis()) wrapIntoPeriod();
    if (setup_.domain.hasOutflow()) removeOutflow();
    time_ = end;
    ++stepIndex_;
    if constexpr (compiled::shepard) {
      if (setup_.models.shepard && stepIndex_ % setup_.models.shepardInterval == 0) {
        // Rebuilt without reordering: previous_ must keep the memory order of particles_.
        if (const auto timed = phases_.time(Phase::neighbourSearch);
            neighbours_.stale(particles_.position))
          neighbours_.build(particles_.position, particles_.id, particles_.kind);
        shepard_(particles_, neighbours_, h_, filtered_);
        particles_.density.swap(filtered_);
      }
    }
  }

  // "" if the state is sound, else what broke: non-finite values, density outside the limits,
  // a fluid particle outside the domain. The particle reported is the broken one with the
  // smallest id, so the message depends on neither memory order nor threads (nor ranks).
  std::string breakdown() const { return breakdownOf(firstBrokenId()); }

  // The smallest id among the broken particles this set counts; the largest id value if none.
  std::int64_t firstBrokenId() const {
    std::int64_t first = std::numeric_limits<std::int64_t>::max();
    const long n = static_cast<long>(particles_.size());
#pragma omp parallel for reduction(min : first) schedule(static)  // it runs every step
    for (long i = 0; i < n; ++i) {
      if (brokenCause(static_cast<std::size_t>(i)) != 0) first = std::min(first, particles_.id[i]);
    }
    return first;
  }

  // What broke at the particle of that id ("" if it is not here or sound).
  std::string breakdownOf(std::int64_t id) const {
    const auto at = std::find(particles_.id.begin(), particles_.id.end(), id);
    if (at == particles_.id.end()) return "";
    const auto i = static_cast<std::size_t>(at - particles_.id.begin());
    switch (brokenCause(i)) {
      case 0: return "";
      case 1: return fmt::format("non-finite state of particle id {}", id);
      case 2:
        return fmt::format(
            "density {:.6g} of particle id {} outside [{:.6g}, {:.6g}] kg/m^3 "
            "(densityLimits in system/sphSchemes)",
            particles_.density[i], id, setup_.models.densityMin * eos_.rho0,
            setup_.models.densityMax * eos_.rho0);
      default: return fmt::format("fluid particle id {} left the domain", id);
    }
  }

  // The particle that limits the time step at the last evaluate() (before the step it chose).
  StepLimiter stepLimiter() const {
    return sph::stepLimiter(lastRates_, state_, particles_.kind.data(), particles_.id.data(), h_,
                            counted());
  }
  double acceleration(std::size_t i) const { return lastRates_.acceleration[i].norm(); }

  double maxFluidSpeed() const { return maxSpeed(false); }
  double maxBoundarySpeed() const { return maxSpeed(true); }

  std::pair<double, double> fluidDensityRange() const {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      if (particles_.kind[i] != Kind::fluid || !counts(i)) continue;
      lo = std::min(lo, particles_.density[i]);
      hi = std::max(hi, particles_.density[i]);
    }
    return {lo, hi};
  }

  const ParticleSet<Dim>& particles() const { return particles_; }
  const NeighbourList<Dim>& neighbourList() const { return neighbours_; }
  // Where the wall time goes: the simulation times its neighbour search and forces; the time
  // loop around it the rest (sphFoamRun.cpp).
  PhaseClock& phases() { return phases_; }
  const PhaseClock& phases() const { return phases_; }

  // Interacting pairs (within the support) per particle at the current positions, counting
  // each pair from both sides, as the loop visits them.
  double neighboursPerParticle() const {
    const double support2 = 4.0 * h_ * h_;
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      for (const std::uint32_t* e = neighbours_.begin(i); e != neighbours_.end(i); ++e) {
        const std::uint32_t j = NeighbourList<Dim>::index(*e);
        const Vec<Dim> xij = particles_.position[i] - (particles_.position[j] + neighbours_.shift(*e));
        if (xij.squaredNorm() < support2) ++pairs;
      }
    }
    return particles_.size() ? static_cast<double>(pairs) / static_cast<double>(particles_.size()) : 0.0;
  }
  // Pairs of fluid particles closer than `distance` (below the support), each counted once,
  // from the side of the smaller id (in parallel: by the rank that owns it): a continuum has
  // none, many mean clumped particles (doc/design.md section 4.3).
  long fluidPairsCloserThan(double distance) const {
    long pairs = 0;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      if (particles_.kind[i] != Kind::fluid || !counts(i)) continue;
      for (const std::uint32_t* e = neighbours_.begin(i); e != neighbours_.end(i); ++e) {
        const std::uint32_t j = NeighbourList<Dim>::index(*e);
        if (particles_.id[j] <= particles_.id[i] || particles_.kind[j] != Kind::fluid) continue;
        const Vec<Dim> xij = particles_.position[i] - (particles_.position[j] + neighbours_.shift(*e));
        if (xij.squaredNorm() < distance * distance) ++pairs;
      }
    }
    return pairs;
  }
  // The state before the last step, with the rest of the particle data of now.
  ParticleSet<Dim> previousState() const {
    ParticleSet<Dim> p = particles_;
    p.position = previous_.position;
    if (setup_.domain.hasPeriodicAxis()) p.referencePosition = previous_.referencePosition;
    p.velocity = previous_.velocity;
    p.density = previous_.density;
    return p;
  }
  double previousTime() const { return previous_.time; }
  long previousStepIndex() const { return previous_.stepIndex; }

  double time() const { return time_; }
  long stepIndex() const { return stepIndex_; }
  // Fluid that left through an outflow side since the start of the case (restored on restart),
  // and in the last step (counted particles only).
  const OutflowCount& outflow() const { return outflow_; }
  const OutflowStep& lastOutflow() const { return lastOutflow_; }
  // Fluid particles put back in front of a wall since the run started (boundary.noPenetration).
  long particlesPutBack() const { return putBack_; }
  void setOutflow(const OutflowCount& count) { outflow_ = count; }
  // Work done on the fluid by the moving boundaries since the start of the case (restored on
  // restart), now and before the last step.
  double boundaryWork() const { return boundaryWork_; }
  // The power of the moving boundaries over the last step, as an exact sum (over the counted
  // particles): a parallel run merges the ranks' (doc/parallel.md section 2).
  const ExactSum& lastBoundaryPower() const { return lastPower_; }
  double previousBoundaryWork() const { return previous_.boundaryWork; }
  void setBoundaryWork(double work) { boundaryWork_ = work; }
  double smoothingLength() const { return h_; }
  const Tait& equationOfState() const { return eos_; }
  const SimulationSetup<Dim>& setup() const { return setup_; }

  // A parallel run's local set holds its own particles and a halo of other ranks' (doc/
  // parallel.md section 2): counted[i] (in the order of the particles as given) says which are
  // its own; only those enter the time step limits, the breakdown check, the density range, the
  // speeds and the boundary power. Before the first evaluate().
  void countOnly(std::vector<std::uint8_t> counted) { counted_ = std::move(counted); }
  // Called with the predicted state (in the particles' memory order) before the step's second
  // evaluation: a parallel run refreshes its halo's entries there (doc/parallel.md 2.4).
  using MidStepHook = std::function<void(std::vector<Vec<Dim>>& x, std::vector<Vec<Dim>>& v, std::vector<double>& rho)>;
  void beforeMidStepEvaluation(MidStepHook hook) { beforeMidStep_ = std::move(hook); }
  bool counts(std::size_t i) const { return counted_.empty() || counted_[i] != 0; }
  // A halo particle's state of now, from the rank that owns it (between steps).
  void overwriteState(std::size_t i, const Vec<Dim>& x, const Vec<Dim>& reference, const Vec<Dim>& v,
                      double rho) {
    particles_.position[i] = x;
    particles_.referencePosition[i] = reference;
    particles_.velocity[i] = v;
    particles_.density[i] = rho;
  }

 private:
  struct SavedState {
    std::vector<Vec<Dim>> position, velocity;
    std::vector<Vec<Dim>> referencePosition;  // only with periodic axes (the only change to it)
    std::vector<double> density;
    double time = 0.0;
    long stepIndex = 0;
    double boundaryWork = 0.0;
  };

  const std::uint8_t* counted() const { return counted_.empty() ? nullptr : counted_.data(); }

  // 0: sound; 1: non-finite; 2: density outside the limits; 3: fluid outside the domain.
  int brokenCause(std::size_t i) const {
    if (!counts(i)) return 0;  // a parallel run's halo: its own rank checks it
    const double rho = particles_.density[i];
    if (!particles_.position[i].allFinite() || !particles_.velocity[i].allFinite() ||
        !std::isfinite(rho)) {
      return 1;
    }
    // Under mDBC a boundary particle's density is the water's, extrapolated: the water's own
    // densities are the state, and the limits apply to them.
    const double lo = setup_.models.densityMin * eos_.rho0, hi = setup_.models.densityMax * eos_.rho0;
    if ((rho < lo || rho > hi) && !(mdbc_ && isBoundary(particles_.kind[i]))) return 2;
    if (particles_.kind[i] == Kind::fluid && !setup_.domain.contains(particles_.position[i])) return 3;
    return 0;
  }

  // counted_ and the saved state before the step follow the particles when they are reordered
  // or some dropped (order: the old index of each one kept). Without the saved state's, a
  // breakdown after a reordering evaluation wrote the last good state's values to other ids.
  void followReorder(const std::vector<std::uint32_t>& order) {
    const auto select = [&](auto& values) {
      if (values.empty()) return;  // counted_ in a serial run; previous_ before the first step
      std::remove_reference_t<decltype(values)> kept(order.size());
      for (std::size_t k = 0; k < order.size(); ++k) kept[k] = values[order[k]];
      values.swap(kept);
    };
    select(counted_);
    select(previous_.position);
    select(previous_.velocity);
    select(previous_.density);
    select(previous_.referencePosition);
  }

  // Particles leaving at a periodic axis's max re-enter at its min. A moving particle's
  // reference position takes the same shift, so that its body's motion places it on this side
  // of the seam from now on (a wall sliding along a periodic axis, as in Couette flow; a body
  // that rotates must not cross a seam).
  void wrapIntoPeriod() {
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      const Vec<Dim> before = particles_.position[i];
      setup_.domain.wrap(particles_.position[i]);
      if (particles_.kind[i] == Kind::movingBoundary)
        particles_.referencePosition[i] += particles_.position[i] - before;
    }
  }

  double maxSpeed(bool boundaries) const {
    double v2 = 0.0;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      if (isBoundary(particles_.kind[i]) == boundaries && counts(i))
        v2 = std::max(v2, particles_.velocity[i].squaredNorm());
    }
    return std::sqrt(v2);
  }

  // Fluid particles beyond an outflow side leave the run, here and in the saved previous state
  // (same memory order), and are counted; the neighbour lists are rebuilt for what remains.
  void removeOutflow() {
    const std::size_t n = particles_.size();
    std::vector<std::uint32_t> keep;
    keep.reserve(n);
    lastOutflow_ = {};  // exact sums: what is carried out does not depend on the memory order
    for (std::size_t i = 0; i < n; ++i) {
      if (particles_.kind[i] == Kind::fluid && setup_.domain.leftThroughOutflow(particles_.position[i])) {
        if (!counts(i)) continue;  // a parallel run's halo: gone here too, counted by its rank
        ++lastOutflow_.particles;
        lastOutflow_.mass.add(particles_.mass[i]);
        lastOutflow_.energy.add(mechanicalEnergy<Dim>(particles_.mass[i], particles_.position[i],
                                                      particles_.velocity[i], particles_.density[i],
                                                      eos_, gravity_));
      } else {
        keep.push_back(static_cast<std::uint32_t>(i));
      }
    }
    if (keep.size() == n) return;
    outflow_.particles += lastOutflow_.particles;
    outflow_.mass += lastOutflow_.mass.value();
    outflow_.energy += lastOutflow_.energy.value();
    particles_.reorder(keep);
    followReorder(keep);
    neighbours_.build(particles_.position, particles_.id, particles_.kind);
  }

  // Memory in cell order (neighbours close in memory), then fresh lists. Results do not
  // depend on when this happens: sums run in neighbour-id order.
  void reorderAndRebuild() {
    const std::vector<std::uint32_t> order = neighbours_.cellOrder(particles_.position, particles_.id);
    particles_.reorder(order);
    followReorder(order);
    neighbours_.build(particles_.position, particles_.id, particles_.kind);
  }

  // The rates at state (x, v, rho), the bodies at poses.
  void evaluateAt(const std::vector<Vec<Dim>>& x, const std::vector<Vec<Dim>>& v,
                  const std::vector<double>& rho, const BodyPoses<Dim>& poses, Rates<Dim>& rates) {
    // The predicted half-step positions may have moved past the skin: rebuild (no reorder).
    if (const auto timed = phases_.time(Phase::neighbourSearch); neighbours_.stale(x))
      neighbours_.build(x, particles_.id, particles_.kind);
    const auto timed = phases_.time(Phase::forces);
    packState(x, v, rho, particles_, eos_, state_);
    if (mdbc_) (*mdbc_)(state_, particles_, poses, neighbours_, setup_.domain, eos_);
    rates_(state_, neighbours_, coefficients_, gravity_, rates);
    if (sps_) (*sps_)(state_, particles_.kind, neighbours_, rates, counted());
    if (mdbc_) {
      for (std::size_t i = 0; i < particles_.size(); ++i)
        if (isBoundary(particles_.kind[i])) rates.densityRate[i] = 0.0;
    }
  }

  SimulationSetup<Dim> setup_;
  ParticleSet<Dim> particles_;
  Tait eos_;
  double h_;
  NeighbourList<Dim> neighbours_;
  RatesFunction<Dim> rates_;
  ShepardFunction<Dim> shepard_;
  Integrator integrator_;
  InteractionCoefficients coefficients_{};
  Vec<Dim> gravity_ = Vec<Dim>::Zero();
  // The rates of the last evaluation: the current state's after evaluate(), the half step's
  // after advance() (one set for both: the schemes read the first before they evaluate the
  // second, and nothing reads them between a step and the next evaluate()).
  Rates<Dim> lastRates_;
  BodyPoses<Dim> halfPoses_, endPoses_;  // of the step being taken
  BodyPoses<Dim> nowPoses_;              // at the evaluated time (mDBC's ghost nodes)
  std::optional<MdbcBoundary<Dim>> mdbc_;  // the mDBC boundary model, if selected
  std::optional<SpsTurbulence<Dim>> sps_;  // the SPS turbulence model, if selected
  std::optional<ParticleShifting<Dim>> shifting_;  // particle shifting, if selected
  std::vector<PairState<Dim>> state_;
  std::vector<double> filtered_;
  SavedState previous_;
  OutflowCount outflow_;
  OutflowStep lastOutflow_;
  long putBack_ = 0;
  BoundaryPower<Dim> boundaryPower_{setup_.models, particles_.kind};  // inactive: no moving ones
  double boundaryWork_ = 0.0;
  ExactSum lastPower_;  // the moving boundaries' power over the last step (counted ones)
  std::vector<std::uint8_t> counted_;  // empty: every particle counts (see countOnly)
  MidStepHook beforeMidStep_;          // unset in a serial run
  PhaseClock phases_;
  double time_;
  long stepIndex_;
};

}  // namespace sph
