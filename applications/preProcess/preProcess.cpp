// preProcess: turns the geometry of system/preProcessDict into particles in 0/ (see
// sph::preProcessMain).
#include "geometry/preProcessRun.h"

int main(int argc, char** argv) {
  return sph::preProcessMain(argc, argv);
}
