#pragma once
// The time scheme of a run (system/sphSchemes timeScheme), chosen once: one dispatch per step,
// none inside the particle loops.
#include <variant>

#include "integrators/predictorCorrector.h"
#include "integrators/symplectic.h"
#include "models/modelSettings.h"

namespace sph {

template <int Dim>
class TimeIntegrator {
 public:
  // Both schemes evaluate the rates twice per step.
  static constexpr int evaluationsPerStep = 2;
  static_assert(PredictorCorrector<Dim>::evaluationsPerStep == evaluationsPerStep &&
                Symplectic<Dim>::evaluationsPerStep == evaluationsPerStep);

  explicit TimeIntegrator(TimeScheme scheme) {
    if (scheme == TimeScheme::symplectic) scheme_.template emplace<Symplectic<Dim>>();
  }

  // rates: those at the current state on entry, the half step's on return (one set of rates
  // for the run: the schemes read the current state's before they evaluate the half step's).
  template <typename Evaluate>
  void advance(ParticleSet<Dim>& p, Rates<Dim>& rates, double dt,
               const BoundaryStep<Dim>& boundaries, Evaluate&& evaluate) {
    std::visit([&](auto& scheme) { scheme.advance(p, rates, dt, boundaries, evaluate); },
               scheme_);
  }

 private:
  std::variant<PredictorCorrector<Dim>, Symplectic<Dim>> scheme_;
};

}  // namespace sph
