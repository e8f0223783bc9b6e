#pragma once
// What the breakdown diagnosis (breakdownDiagnosis.h, doc/design.md section 8.3) reads from the
// broken state to name a likely cause, gathered in one place so that a parallel run can merge
// it over its ranks (each rank its own particles: sums add, maxima take the largest, the
// particle that limits the step is the one with the smallest limit, ties to the smallest id)
// and print the serial run's line.
#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "solver/runTime.h"
#include "solver/simulation.h"

namespace sph {

struct BreakdownEvidence {
  // The particle that limits the time step at the last evaluation.
  double limit = std::numeric_limits<double>::infinity();  // its sqrt(h/|a|) or h/(c + mu)
  bool byForce = false;                                     // the first, else the second
  bool fluid = false;
  std::int64_t id = std::numeric_limits<std::int64_t>::max();
  std::array<double, 3> position{};
  double acceleration = 0.0;  // |a| (m/s^2)
  // Over the state.
  long fluidParticles = 0;
  long closePairs = 0;  // pairs of fluid particles closer than dx/10
  double maxFluidSpeed = 0.0, maxBoundarySpeed = 0.0;
};

// Of the particles that sim counts (in parallel: this rank's own).
template <int Dim>
BreakdownEvidence evidenceOf(const Simulation<Dim>& sim) {
  BreakdownEvidence e;
  const auto& p = sim.particles();
  const StepLimiter worst = sim.stepLimiter();
  if (worst.limit < e.limit) {
    e.limit = worst.limit;
    e.byForce = worst.byForce;
    e.fluid = p.kind[worst.index] == Kind::fluid;
    e.id = p.id[worst.index];
    e.position = toXyz<Dim>(p.position[worst.index]);
    e.acceleration = sim.acceleration(worst.index);
  }
  for (std::size_t i = 0; i < p.size(); ++i) e.fluidParticles += p.kind[i] == Kind::fluid && sim.counts(i);
  e.closePairs = sim.fluidPairsCloserThan(0.1 * sim.setup().dx);
  e.maxFluidSpeed = sim.maxFluidSpeed();
  e.maxBoundarySpeed = sim.maxBoundarySpeed();
  return e;
}

// Why no step could be taken (the stable step fell below the floor).
inline std::string collapsedStep(const BreakdownEvidence& e, const RunTime& runTime, double h) {
  const std::string why =
      e.byForce ? fmt::format("its acceleration {:.4g} m/s^2", e.acceleration)
                : fmt::format("sound speed plus approach speed term {:.4g} m/s", h / e.limit);
  return fmt::format(
      "the stable time step {:.4g} s fell below the floor {:.4g} s (minDeltaT in "
      "system/controlDict), set by {} particle id {} at ({:.4g}, {:.4g}, {:.4g}) m through {}",
      runTime.stableDeltaT(), runTime.deltaTFloor(), e.fluid ? "fluid" : "boundary", e.id,
      e.position[0], e.position[1], e.position[2], why);
}

// Clumped particles: more than one pair of fluid particles within dx/10 per thousand fluid
// particles. There two kernels all but coincide and the pressure gradient no longer pushes
// them apart; a clump that meets the flow breaks a run with speeds no wave explains.
inline std::string clumping(const BreakdownEvidence& e, const ModelSettings& models) {
  if (e.closePairs * 1000 <= e.fluidParticles) return "";
  const double alpha = models.artificialViscosity() ? models.alpha : 0.0;
  const std::string remedy =
      models.xsph != XsphMode::off
          ? fmt::format("XSPH with artificial viscosity alpha = {} moves close particles "
                        "together (doc/design.md section 4.3; system/sphSchemes: xsph.active "
                        "false, or alpha 0.08)",
                        alpha)
          : fmt::format("artificial viscosity alpha = {} is too small to keep them apart "
                        "(system/sphSchemes viscosity.alpha; doc/design.md section 4.3)",
                        alpha);
  return fmt::format("the particles have clumped: {} pairs of fluid particles closer than dx/10 "
                     "among {}; {}",
                     e.closePairs, e.fluidParticles, remedy);
}

// The settings that most often break a weakly-compressible run, checked in that order.
inline std::string likelyCause(const BreakdownEvidence& e, const RunTime& runTime,
                               const ModelSettings& models, double c0) {
  const RunControl& c = runTime.control();
  const double dt = runTime.deltaT(), stable = runTime.stableDeltaT();
  if (!c.adjustTimeStep && stable > 0.0 && dt > 1.5 * stable) {
    return fmt::format(
        "the time step {:.3g} s is {:.1f} times the stable step {:.3g} s (system/controlDict: "
        "adjustTimeStep true, or a smaller deltaT)",
        dt, dt / stable, stable);
  }
  if (!models.artificialViscosity() && models.densityDiffusion == DensityDiffusion::none) {
    return "no artificial viscosity and no density diffusion (system/sphSchemes): the scheme "
           "needs some dissipation, artificial viscosity (alpha 0.01 to 0.1) or "
           "densityDiffusion (delta 0.1)";
  }
  if (c.cflNumber > 0.3) {
    return fmt::format("cflNumber {} is large (system/controlDict; 0.2 is safe)", c.cflNumber);
  }
  if (const std::string clumps = clumping(e, models); !clumps.empty()) return clumps;
  if (e.maxBoundarySpeed > 0.1 * c0) {
    return fmt::format(
        "a prescribed motion moves a boundary at {:.3g} m/s, more than a tenth of the speed of "
        "sound c0 = {:.3g} m/s (constant/motionProperties)",
        e.maxBoundarySpeed, c0);
  }
  if (e.maxFluidSpeed > 0.1 * c0) {
    return fmt::format(
        "the flow reaches {:.3g} m/s, more than a tenth of the speed of sound c0 = {:.3g} m/s "
        "(constant/fluidProperties: a larger c0 or c0Coefficient)",
        e.maxFluidSpeed, c0);
  }
  return "the resolution is too coarse for this flow (system/preProcessDict dx), or the "
         "geometry traps particles (check walls and the gate's motion)";
}

// The one line on stderr.
inline std::string breakdownLine(const TimeState& time, const std::string& what,
                                 const std::string& goodName, const std::string& failedName,
                                 const std::string& cause) {
  return fmt::format("sphFoam: numerical breakdown at t = {:.12g} (step {}): {}; last good state "
                     "in {}, broken state in {}; likely cause: {}\n",
                     time.value, time.index, what, goodName, failedName, cause);
}

}  // namespace sph
