// probes: pressure and velocity interpolated at points, and water heights at gauges (see
// sph::postProcess::Probes).
#include "postProcess/postProcessUtility.h"

int main(int argc, char** argv) {
  return sph::postProcess::postProcessUtilityMain(
      argc, argv, "probes",
      "Interpolates pressure and velocity at probe points (Shepard-normalised SPH sums with the "
      "kernel of the run) and water heights at gauges; writes OpenFOAM-format "
      "postProcessing/probes/<first time>/p, U and height. Settings: system/probesDict.");
}
