// surfaceExtract: the free surface of each selected time as a VTK polyline (2D) or triangulated
// surface (3D) (see sph::postProcess::SurfaceExtract).
#include "postProcess/postProcessUtility.h"

int main(int argc, char** argv) {
  return sph::postProcess::postProcessUtilityMain(
      argc, argv, "surfaceExtract",
      "Extracts the free surface: an SPH-interpolated fluid indicator on a background grid, "
      "contoured by VTK; writes postProcessing/surfaceExtract/<time>/surface.vtp and "
      "postProcessing/surfaceExtract/surface.pvd (with freeSurface: true also the free-surface "
      "particles, freeSurface.vtp). Settings: system/surfaceExtractDict.");
}
