// waveFront: the leading edge of the water, the bore on a wet bed and water heights at gauges,
// over the time directories of a case (see sph::postProcess::WaveFront).
#include "postProcess/postProcessUtility.h"

int main(int argc, char** argv) {
  return sph::postProcess::postProcessUtilityMain(
      argc, argv, "waveFront",
      "Tracks the front of the main body of water, the bore on a wet bed and the water height at "
      "gauges; writes postProcessing/waveFront/<first time>/waveFront.dat and a PNG plot against "
      "the analytical reference (Stoker on a wet bed, Ritter on a dry one) and experimental data "
      "(constant/experiments/<name>.dat), and error.dat, the front's error against each. "
      "Settings: system/waveFrontDict.");
}
