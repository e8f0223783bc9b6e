#include "models/modelSettings.h"

#include <fmt/format.h>

namespace sph {

ModelSettings readModelSettings(const Dictionary& dict) {
  dict.allowOnly({"kernel", "hdx", "timeScheme", "viscosity", "densityDiffusion", "xsph",
                  "densityFilter", "boundary", "densityLimits"});
  ModelSettings s;
  s.kernel = dict.word("kernel", "cubicSpline", kernelNames()) == "wendlandC2"
                 ? KernelType::wendlandC2
                 : KernelType::cubicSpline;
  s.hdx = dict.scalar("hdx", defaultHdx, Bounds::closed(0.5, 4.0));
  s.timeScheme = dict.word("timeScheme", "predictorCorrector", {"predictorCorrector", "symplectic"}) ==
                         "symplectic"
                     ? TimeScheme::symplectic
                     : TimeScheme::predictorCorrector;

  const Dictionary viscosity = dict.optionalSubDict("viscosity");
  viscosity.allowOnly({"model", "alpha", "beta"});
  const std::string viscosityModel =
      viscosity.word("model", "artificial", {"none", "artificial", "laminar"});
  s.viscosity = viscosityModel == "artificial" ? ViscosityModel::artificial
                : viscosityModel == "laminar"  ? ViscosityModel::laminar
                                               : ViscosityModel::none;
  if (s.viscosity == ViscosityModel::artificial) {
    s.alpha = viscosity.scalar("alpha", 0.08, Bounds::closed(0.0, 10.0));
    s.beta = viscosity.scalar("beta", 0.0, Bounds::closed(0.0, 10.0));
  }

  const Dictionary diffusion = dict.optionalSubDict("densityDiffusion");
  diffusion.allowOnly({"model", "delta"});
  const std::string diffusionModel =
      diffusion.word("model", "none", {"none", "molteniColagrossi", "fourtakas"});
  s.densityDiffusion = diffusionModel == "molteniColagrossi" ? DensityDiffusion::molteniColagrossi
                       : diffusionModel == "fourtakas"      ? DensityDiffusion::fourtakas
                                                            : DensityDiffusion::none;
  if (s.densityDiffusion != DensityDiffusion::none) {
    s.diffusionDelta = diffusion.scalar("delta", 0.1, Bounds::leftOpen(0.0, 1.0));
  }

  const Dictionary xsph = dict.optionalSubDict("xsph");
  xsph.allowOnly({"active", "epsilon", "includeBoundary"});
  if (xsph.boolean("active", true)) {
    s.xsphEpsilon = xsph.scalar("epsilon", 0.5, Bounds::closed(0.0, 1.0));
    s.xsph = xsph.boolean("includeBoundary", false) ? XsphMode::all : XsphMode::fluid;
  } else {
    s.xsph = XsphMode::off;
  }

  const Dictionary filter = dict.optionalSubDict("densityFilter");
  filter.allowOnly({"model", "interval"});
  s.shepard = filter.word("model", "none", {"none", "shepard"}) == "shepard";
  if (s.shepard) s.shepardInterval = static_cast<int>(filter.integer("interval", 30, 1, 1000000));

  const Dictionary boundary = dict.optionalSubDict("boundary");
  boundary.allowOnly({"model"});
  boundary.word("model", "dynamic", {"dynamic"});

  const auto limits =
      dict.scalarList("densityLimits", std::vector<double>{0.7, 1.3}, {2}, Bounds::positive());
  if (!(limits[0] < 1.0 && limits[1] > 1.0)) {
    dict.fail("densityLimits", fmt::format("expected [min, max] around 1 (relative to rho0), got "
                                           "[{}, {}]",
                                           limits[0], limits[1]));
  }
  s.densityMin = limits[0];
  s.densityMax = limits[1];
  return s;
}

std::vector<std::string> ModelSettings::describe(double dx, double nu) const {
  std::vector<std::string> lines;
  lines.push_back(fmt::format("kernel            {} (h = {} dx = {:.6g} m, support 2h)",
                              kernelNames()[static_cast<int>(kernel)], hdx, hdx * dx));
  lines.push_back(timeScheme == TimeScheme::symplectic
                      ? "time scheme       symplectic (2 evaluations per step)"
                      : "time scheme       predictorCorrector (2 evaluations per step)");
  lines.push_back("continuity        drho/dt = sum m_j v_ij . grad W_ij");
  lines.push_back("equation of state Tait");
  switch (viscosity) {
    case ViscosityModel::artificial:
      lines.push_back(fmt::format("viscosity         artificial (Monaghan), alpha = {}, beta = {}",
                                  alpha, beta));
      break;
    case ViscosityModel::laminar:
      lines.push_back(
          fmt::format("viscosity         laminar (Lo & Shao), nu = {} m^2/s (fluidProperties)", nu));
      break;
    case ViscosityModel::none: lines.push_back("viscosity         none"); break;
  }
  switch (densityDiffusion) {
    case DensityDiffusion::molteniColagrossi:
      lines.push_back(fmt::format(
          "density diffusion Molteni & Colagrossi, delta = {} (fluid neighbours)", diffusionDelta));
      break;
    case DensityDiffusion::fourtakas:
      lines.push_back(fmt::format(
          "density diffusion Fourtakas et al., delta = {} (hydrostatic part removed)",
          diffusionDelta));
      break;
    case DensityDiffusion::none: lines.push_back("density diffusion none"); break;
  }
  lines.push_back(xsph == XsphMode::off
                      ? std::string("XSPH              off")
                      : fmt::format("XSPH              epsilon = {}, neighbours: {}", xsphEpsilon,
                                    xsph == XsphMode::all ? "fluid and boundary" : "fluid"));
  lines.push_back(shepard ? fmt::format("density filter    Shepard every {} steps", shepardInterval)
                          : std::string("density filter    none"));
  lines.push_back("boundary          dynamic boundary particles");
  return lines;
}

}  // namespace sph
