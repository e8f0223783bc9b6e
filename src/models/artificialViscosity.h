#pragma once
// Monaghan (1992) artificial viscosity:
//   Pi_ij = (-alpha cbar_ij mu_ij + beta mu_ij^2) / rhobar_ij   when v_ij . x_ij < 0, else 0,
//   mu_ij = h v_ij . x_ij / (r_ij^2 + eta^2),  eta^2 = 0.01 h^2.
namespace sph {

struct ArtificialViscosity {
  double alpha, beta, h, eta2;

  ArtificialViscosity(double alpha_, double beta_, double smoothingLength)
      : alpha(alpha_),
        beta(beta_),
        h(smoothingLength),
        eta2(0.01 * smoothingLength * smoothingLength) {}

  double mu(double vDotX, double r2) const { return h * vDotX / (r2 + eta2); }

  // Pi_ij from mu_ij, c_i + c_j and 1/rhobar_ij, as the pair loop has them (models/pairTerms.h
  // applies it to approaching pairs only).
  double term(double mu, double soundSpeedSum, double inverseRhoMean) const {
    return (-alpha * 0.5 * soundSpeedSum * mu + beta * mu * mu) * inverseRhoMean;
  }

  // Pi_ij for an approaching pair; callers only call it when vDotX < 0.
  double pi(double vDotX, double r2, double cMean, double rhoMean) const {
    return term(mu(vDotX, r2), 2.0 * cMean, 1.0 / rhoMean);
  }
};

}  // namespace sph
