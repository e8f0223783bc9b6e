#pragma once
// Mass and energy of the fluid (doc/design.md section 9.3), fluid particles only:
//   kinetic    sum 1/2 m |v|^2
//   potential  sum -m g.x            (zero at x = 0; m g z for gravity along -z)
//   internal   sum m e(rho)          (elastic energy, e the integral of P/rho^2 from rho0:
//                                     Tait::internalEnergy)
// In 2D the sums are per metre of width (kg/m, J/m), as the particle masses are.
//
// Every sum is exact (ExactSum: the correctly rounded sum of its terms), so it does not depend
// on the thread count, on how the particles are split into blocks, or on their memory order
// (which differs between a restarted and an uninterrupted run: the lists are rebuilt, and memory
// reordered, at other steps); the total mass of n particles of mass m is exactly n m rounded
// once. Blocks of a fixed size are summed in parallel and merged; a run split over ranks merges
// its ranks' FluidEnergySums the same way.
#include <algorithm>
#include <vector>

#include "core/exactSum.h"
#include "core/vector.h"
#include "models/tait.h"
#include "particles/particleSet.h"

namespace sph {

struct FluidEnergy {
  long particles = 0;
  double mass = 0.0;
  double kinetic = 0.0, potential = 0.0, internal = 0.0;
  double mechanical() const { return kinetic + potential + internal; }
};

// Kinetic + potential + internal energy of one fluid particle.
template <int Dim>
double mechanicalEnergy(double m, const Vec<Dim>& x, const Vec<Dim>& v, double rho, const Tait& eos,
                        const Vec<Dim>& gravity) {
  return 0.5 * m * v.squaredNorm() - m * gravity.dot(x) + m * eos.internalEnergy(rho);
}

class FluidEnergySums {
 public:
  template <int Dim>
  void add(double m, const Vec<Dim>& x, const Vec<Dim>& v, double rho, const Tait& eos,
           const Vec<Dim>& gravity) {
    ++particles_;
    mass_.add(m);
    kinetic_.add(0.5 * m * v.squaredNorm());
    potential_.add(-m * gravity.dot(x));
    internal_.add(m * eos.internalEnergy(rho));
  }
  void merge(const FluidEnergySums& other) {
    particles_ += other.particles_;
    mass_.merge(other.mass_);
    kinetic_.merge(other.kinetic_);
    potential_.merge(other.potential_);
    internal_.merge(other.internal_);
  }
  FluidEnergy value() const {
    return {particles_, mass_.value(), kinetic_.value(), potential_.value(), internal_.value()};
  }
  // The same, each sum merged over a parallel run's ranks by sum(ExactSum) and count(long).
  template <typename Sum, typename Count>
  FluidEnergy value(Sum&& sum, Count&& count) const {
    return {count(particles_), sum(mass_), sum(kinetic_), sum(potential_), sum(internal_)};
  }

 private:
  long particles_ = 0;
  ExactSum mass_, kinetic_, potential_, internal_;
};

// The sums over the fluid particles of p (those counted only, where counted is given: a
// parallel run's own).
template <int Dim>
FluidEnergySums fluidEnergySums(const ParticleSet<Dim>& p, const Tait& eos, const Vec<Dim>& gravity,
                                const std::uint8_t* counted = nullptr) {
  constexpr long block = 4096;
  const long n = static_cast<long>(p.size());
  const long blocks = (n + block - 1) / block;
  FluidEnergySums total;
#pragma omp parallel
  {
    FluidEnergySums local;
#pragma omp for schedule(static)
    for (long b = 0; b < blocks; ++b) {
      for (long ii = b * block; ii < std::min(n, (b + 1) * block); ++ii) {
        const std::size_t i = static_cast<std::size_t>(ii);
        if (p.kind[i] != Kind::fluid || (counted && !counted[i])) continue;
        local.add<Dim>(p.mass[i], p.position[i], p.velocity[i], p.density[i], eos, gravity);
      }
    }
#pragma omp critical(sphFluidEnergySums)
    total.merge(local);  // exact: the order the threads arrive in does not matter
  }
  return total;
}

template <int Dim>
FluidEnergy fluidEnergy(const ParticleSet<Dim>& p, const Tait& eos, const Vec<Dim>& gravity) {
  return fluidEnergySums(p, eos, gravity).value();
}

}  // namespace sph
