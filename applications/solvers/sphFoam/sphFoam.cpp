// sphFoam: the weakly-compressible SPH solver (see sph::sphFoamMain).
#include "solver/sphFoamRun.h"

int main(int argc, char** argv) {
  return sph::sphFoamMain(argc, argv);
}
