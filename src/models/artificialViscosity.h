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

  // Pi_ij for an approaching pair; callers only call it when vDotX < 0.
  double pi(double vDotX, double r2, double cMean, double rhoMean) const {
    return piInverseDensity(vDotX, r2, cMean, 1.0 / rhoMean);
  }
  // The same with 1/rhobar, which the pair loop has already.
  double piInverseDensity(double vDotX, double r2, double cMean, double inverseRhoMean) const {
    const double m = mu(vDotX, r2);
    return (-alpha * cMean * m + beta * m * m) * inverseRhoMean;
  }
};

}  // namespace sph
