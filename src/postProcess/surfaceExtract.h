#pragma once
// surfaceExtract: the free surface of the water at each time, as ParaView shows it best: a
// polyline in the x-z plane (2D) or a closed triangulated surface (3D), written to
// postProcessing/<name>/<time>/surface.vtp with a surface.pvd collection beside the time
// folders (one folder per time, as OpenFOAM's surfaces function object does).
//
// The surface is the isoline/isosurface of the SPH fluid indicator
//   c(x) = sum_j (m_j / rho_j) W(|x - x_j|, h),
// about 1 inside the water and 0 away from it, sampled on a regular grid and contoured by VTK's
// flying edges. Optionally the free-surface particles are marked too (position divergence,
// Lee et al. 2008, Marrone et al. 2010) and written to <time>/freeSurface.vtp.
//
// The computations are exposed as plain functions on plain data so that tests can check them
// without VTK.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/particleFile.h"
#include "kernels/kernels.h"
#include "postProcess/functionObject.h"
#include "postProcess/sphInterpolation.h"

namespace sph::postProcess {

struct IndicatorSettings {
  KernelType kernel = KernelType::cubicSpline;
  double h = 0;                           // smoothing length (m)
  double cellSize = 0;                    // grid spacing (m)
  bool includeBoundary = false;           // false: fluid particles (kind 0) only
  std::string cellSizeName = "cellSize";  // how an error names the grid spacing
};

// The indicator sampled on a regular grid: node (i, j, k) sits at origin + spacing (i, j, k)
// and its value is values[i + nodes[0] (j + nodes[1] k)] (VTK's point order). A 2D grid is one
// node thick in y, at y = 0.
struct IndicatorGrid {
  std::array<int, 3> nodes{};
  io::Vec3 origin{};
  double spacing = 0;
  std::vector<double> values;

  double value(int i, int j, int k) const {
    return values[static_cast<std::size_t>(i) +
                  static_cast<std::size_t>(nodes[0]) *
                      (static_cast<std::size_t>(j) + static_cast<std::size_t>(nodes[1]) * k)];
  }
  std::size_t nodeCount() const { return values.size(); }
};

// The most grid nodes computeIndicator accepts (1.6 GB of values).
inline constexpr std::size_t maxIndicatorNodes = 200'000'000;

// Samples c(x) on a grid that covers the bounding box of the summed particles plus a margin of
// two kernel supports and one cell, so that c = 0 on the grid's border and every contour is
// closed. Each node sums its particles in particle order, so the values are bitwise the same
// for any thread count. No summed particle: a grid of no nodes. Throws InputError if the grid
// would exceed maxIndicatorNodes or a summed particle has no positive density.
IndicatorGrid computeIndicator(const io::ParticleFileData& particles,
                               const IndicatorSettings& settings);

// A contour as plain data.
struct SurfaceMesh {
  std::vector<io::Vec3> points;
  // 2D: point indices along each polyline; a closed one ends with its first index again.
  std::vector<std::vector<std::int64_t>> polylines;
  // 3D: triangles, consistently oriented.
  std::vector<std::array<std::int64_t, 3>> triangles;
};

// The isoline (dimension 2) or isosurface (dimension 3) c = isoValue of the grid, contoured
// with VTK (the same pipeline the function object writes).
SurfaceMesh contourIndicator(const IndicatorGrid& grid, int dimension, double isoValue);

// Position divergence div r_i = -sum_j V_j (x_i - x_j) . grad_i W_ij of every fluid particle,
// summed over fluid and boundary neighbours (a wall is not a free surface); about `dimension`
// inside the water, less where the kernel support is truncated by the free surface.
struct FreeSurfaceMarks {
  std::vector<std::size_t> particle;  // the fluid particles, as indices into the particle arrays
  std::vector<double> divergence;
  std::vector<std::uint8_t> onSurface;  // 1: divergence < threshold
};

FreeSurfaceMarks markFreeSurface(const io::ParticleFileData& particles, KernelType kernel, double h,
                                 double threshold);

// 1.5 in 2D, 2.4 in 3D (Marrone et al. 2010).
double defaultFreeSurfaceThreshold(int dimension);

struct SurfaceExtractSettings {
  std::optional<double> cellSize;  // m; unset: half the particle spacing
  double isoValue = 0.5;
  bool includeBoundary = false;
  bool freeSurface = false;
  std::optional<double> freeSurfaceThreshold;  // unset: by dimension
  SphInterpolation interpolation;              // kernel and hdx from system/sphSchemes
};

class SurfaceExtract : public FunctionObject {
 public:
  // Reads and checks the dictionary and system/sphSchemes of the case (if present).
  SurfaceExtract(const Dictionary& dict, const FunctionObjectContext& context);

  // A case with a periodic axis is refused: the contour does not wrap, so the water across the
  // seam would show a surface there.
  void check(const io::ParticleFileData& particles) const override;
  // Writes postProcessing/<name>/<time>/surface.vtp (and freeSurface.vtp) and rewrites the
  // collections.
  void execute(const io::ParticleFileData& particles) override;

  const SurfaceExtractSettings& settings() const { return settings_; }

 private:
  SurfaceExtractSettings settings_;
  std::string cellSizeLocation_;  // "<file>:<line>: <key>", for errors found at execute
  std::string where_;             // "<file>:<line>" of the settings
  bool described_ = false;
};

}  // namespace sph::postProcess
