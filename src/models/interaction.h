#pragma once
// The particle interaction loop: continuity, momentum with the pressure gradient and
// (optionally) Monaghan's artificial viscosity, XSPH, and the pair quantity that limits the
// time step. It gathers: each particle sums over its own neighbours and writes only its own
// rates, so threads never write to the same particle and the sum order is fixed.
//
// The loop is a template over dimension, kernel and the on/off models; selectRates() picks
// the instantiation once per run, so an inactive model is not even compiled into the loop.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/vector.h"
#include "kernels/kernels.h"
#include "models/artificialViscosity.h"
#include "models/modelSettings.h"
#include "models/tait.h"
#include "neighbours/cellList.h"
#include "particles/particleSet.h"

namespace sph {

// What one evaluation reads: the state at which the rates are wanted (current or predicted).
template <int Dim>
struct InteractionInput {
  const Vec<Dim>* position;
  const Vec<Dim>* velocity;
  const double* density;
  const double* mass;
  const Kind* kind;
  const double* pressureOverRho2;  // P_i / rho_i^2
  const double* soundSpeed;        // c_i
  std::size_t size;
};

// What one evaluation produces, per particle.
template <int Dim>
struct Rates {
  std::vector<Vec<Dim>> acceleration;  // dv/dt (fluid; zero for boundaries)
  std::vector<Vec<Dim>> xsph;          // XSPH velocity correction (fluid)
  std::vector<double> densityRate;     // drho/dt
  std::vector<double> maxMu;           // max_j |h v_ij.x_ij / (r^2 + 0.01 h^2)|, for the time step

  void resize(std::size_t n) {
    acceleration.resize(n);
    xsph.resize(n);
    densityRate.resize(n);
    maxMu.resize(n);
  }
};

struct InteractionCoefficients {
  double h;
  double alpha, beta;  // artificial viscosity
  double xsphEpsilon;
};

template <int Dim>
using RatesFunction = void (*)(const InteractionInput<Dim>&, const CellList<Dim>&,
                               const InteractionCoefficients&, const Vec<Dim>& gravity,
                               Rates<Dim>&);

template <int Dim, typename Kernel, bool Viscosity, XsphMode Xsph>
void computeRates(const InteractionInput<Dim>& in, const CellList<Dim>& cells,
                  const InteractionCoefficients& coeff, const Vec<Dim>& gravity, Rates<Dim>& out) {
  const Kernel kernel(coeff.h);
  const ArtificialViscosity av(coeff.alpha, coeff.beta, coeff.h);
  const long n = static_cast<long>(in.size);

#pragma omp parallel for schedule(dynamic, 256)
  for (long ii = 0; ii < n; ++ii) {
    const std::size_t i = static_cast<std::size_t>(ii);
    const Vec<Dim> xi = in.position[i];
    const Vec<Dim> vi = in.velocity[i];
    const bool iFluid = in.kind[i] == Kind::fluid;
    double drho = 0.0, maxMu = 0.0;
    Vec<Dim> acc = Vec<Dim>::Zero();
    Vec<Dim> xs = Vec<Dim>::Zero();

    cells.forEachCandidate(i, [&](std::uint32_t j, const Vec<Dim>& shift) {
      const Vec<Dim> xij = xi - (in.position[j] + shift);
      const double r2 = xij.squaredNorm();
      if (r2 >= kernel.support2 || j == i) return;
      const bool jFluid = in.kind[j] == Kind::fluid;
      if (!iFluid && !jFluid) return;  // boundary-boundary pairs do not interact
      const double r = std::sqrt(r2);
      const double F = kernel.gradFactor(r);  // grad_i W_ij = x_ij F
      const Vec<Dim> vij = vi - in.velocity[j];
      const double vDotX = vij.dot(xij);
      const double mj = in.mass[j];
      drho += mj * vDotX * F;
      maxMu = std::max(maxMu, std::abs(av.mu(vDotX, r2)));
      if (!iFluid) return;
      double pressureTerm = in.pressureOverRho2[i] + in.pressureOverRho2[j];
      if constexpr (Viscosity) {
        if (vDotX < 0.0) {
          pressureTerm += av.pi(vDotX, r2, 0.5 * (in.soundSpeed[i] + in.soundSpeed[j]),
                                0.5 * (in.density[i] + in.density[j]));
        }
      }
      acc -= (mj * pressureTerm * F) * xij;
      if constexpr (Xsph != XsphMode::off) {
        if (Xsph == XsphMode::all || jFluid) {
          const double rhoMean = 0.5 * (in.density[i] + in.density[j]);
          xs -= (mj / rhoMean * kernel.W(r)) * vij;
        }
      }
    });

    out.densityRate[i] = drho;
    out.maxMu[i] = maxMu;
    if (iFluid) {
      out.acceleration[i] = acc + gravity;
      out.xsph[i] = coeff.xsphEpsilon * xs;
    } else {
      out.acceleration[i].setZero();
      out.xsph[i].setZero();
    }
  }
}

// The instantiation for a set of models, chosen once per run.
template <int Dim>
RatesFunction<Dim> selectRates(const ModelSettings& s) {
  auto byXsph = [&]<typename Kernel, bool Viscosity>() -> RatesFunction<Dim> {
    switch (s.xsph) {
      case XsphMode::off: return &computeRates<Dim, Kernel, Viscosity, XsphMode::off>;
      case XsphMode::fluid: return &computeRates<Dim, Kernel, Viscosity, XsphMode::fluid>;
      case XsphMode::all: return &computeRates<Dim, Kernel, Viscosity, XsphMode::all>;
    }
    return nullptr;
  };
  auto byViscosity = [&]<typename Kernel>() -> RatesFunction<Dim> {
    return s.artificialViscosity ? byXsph.template operator()<Kernel, true>()
                                 : byXsph.template operator()<Kernel, false>();
  };
  return s.kernel == KernelType::wendlandC2 ? byViscosity.template operator()<WendlandC2<Dim>>()
                                            : byViscosity.template operator()<CubicSpline<Dim>>();
}

}  // namespace sph
