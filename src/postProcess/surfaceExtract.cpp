// The surfaceExtract function object (see surfaceExtract.h).
#include "postProcess/surfaceExtract.h"

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFlyingEdges2D.h>
#include <vtkFlyingEdges3D.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStripper.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string_view>

#include "core/domain.h"
#include "core/errors.h"
#include "core/log.h"
#include "core/vector.h"
#include "io/polyDataWriter.h"
#include "io/timeDirectories.h"
#include "io/vtkMessages.h"
#include "kernels/withKernel.h"
#include "models/modelSettings.h"
#include "neighbours/cellList.h"
#include "postProcess/sphInterpolation.h"

namespace fs = std::filesystem;

namespace sph::postProcess {

namespace {

constexpr double defaultCellSizeInDx = 0.5;

bool summed(const io::ParticleFileData& particles, std::size_t i, bool includeBoundary) {
  return includeBoundary || particles.kind[i] == 0;
}

// m / rho of particle i; the volume a particle stands for.
double volumeOf(const io::ParticleFileData& particles, std::size_t i) {
  if (!(particles.density[i] > 0))
    throw InputError(fmt::format("particle id {} has density {}: expected a positive density",
                                 particles.id[i], particles.density[i]));
  return particles.mass[i] / particles.density[i];
}

// Adds every particle's kernel contribution to the nodes of its support. The grid is cut into
// slabs of nodes along its longest axis; a slab takes the particles that reach it in particle
// order and only writes its own nodes, so slabs run in parallel and every node sums its
// particles in the same order whatever the thread count.
template <class Kernel>
void scatterIndicator(const Kernel& kernel, const std::vector<io::Vec3>& position,
                      const std::vector<double>& volume, IndicatorGrid& grid) {
  const std::array<long, 3> nodes = {grid.nodes[0], grid.nodes[1], grid.nodes[2]};
  const double spacing = grid.spacing;
  const auto nodeRange = [&](const io::Vec3& p, int axis) {
    const double below = (p[axis] - kernel.support - grid.origin[axis]) / spacing;
    const double above = (p[axis] + kernel.support - grid.origin[axis]) / spacing;
    return std::array<long, 2>{std::max(0L, static_cast<long>(std::ceil(below))),
                               std::min(nodes[axis] - 1, static_cast<long>(std::floor(above)))};
  };

  const int slabAxis =
      static_cast<int>(std::max_element(nodes.begin(), nodes.end()) - nodes.begin());
  // About one support thick: a particle reaches at most three slabs.
  const long slabThickness = std::max(1L, static_cast<long>(std::ceil(kernel.support / spacing)));
  const long slabCount = (nodes[slabAxis] + slabThickness - 1) / slabThickness;

  // The particles of each slab, in particle order (compressed rows).
  std::vector<std::size_t> slabStart(slabCount + 1, 0);
  for (const io::Vec3& p : position) {
    const auto [lo, hi] = nodeRange(p, slabAxis);
    for (long slab = lo / slabThickness; lo <= hi && slab <= hi / slabThickness; ++slab)
      ++slabStart[slab + 1];
  }
  for (long slab = 0; slab < slabCount; ++slab) slabStart[slab + 1] += slabStart[slab];
  std::vector<std::size_t> slabParticles(slabStart.back());
  std::vector<std::size_t> fill(slabStart.begin(), slabStart.end() - 1);
  for (std::size_t i = 0; i < position.size(); ++i) {
    const auto [lo, hi] = nodeRange(position[i], slabAxis);
    for (long slab = lo / slabThickness; lo <= hi && slab <= hi / slabThickness; ++slab)
      slabParticles[fill[slab]++] = i;
  }

  double* values = grid.values.data();
#pragma omp parallel for schedule(dynamic, 1)
  for (long slab = 0; slab < slabCount; ++slab) {
    const long slabFirst = slab * slabThickness;
    const long slabLast = std::min(nodes[slabAxis], slabFirst + slabThickness) - 1;
    for (std::size_t k = slabStart[slab]; k < slabStart[slab + 1]; ++k) {
      const std::size_t i = slabParticles[k];
      const io::Vec3& p = position[i];
      std::array<std::array<long, 2>, 3> range = {nodeRange(p, 0), nodeRange(p, 1),
                                                  nodeRange(p, 2)};
      range[slabAxis][0] = std::max(range[slabAxis][0], slabFirst);
      range[slabAxis][1] = std::min(range[slabAxis][1], slabLast);
      for (long iz = range[2][0]; iz <= range[2][1]; ++iz) {
        const double dz = grid.origin[2] + spacing * iz - p[2];
        for (long iy = range[1][0]; iy <= range[1][1]; ++iy) {
          const double dy = grid.origin[1] + spacing * iy - p[1];
          const double dyz2 = dy * dy + dz * dz;
          if (dyz2 >= kernel.support2) continue;
          // Only the nodes of this row inside the support (W is exactly 0 from 2h on).
          const double halfChord = std::sqrt(kernel.support2 - dyz2);
          const long first =
              std::max(range[0][0],
                       static_cast<long>(std::ceil((p[0] - halfChord - grid.origin[0]) / spacing)));
          const long last = std::min(
              range[0][1],
              static_cast<long>(std::floor((p[0] + halfChord - grid.origin[0]) / spacing)));
          double* row = values + nodes[0] * (iy + nodes[1] * iz);
          for (long ix = first; ix <= last; ++ix) {
            const double dx = grid.origin[0] + spacing * ix - p[0];
            row[ix] += volume[i] * kernel.W(std::sqrt(dx * dx + dyz2));
          }
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// VTK

// The grid as VTK image data. A 2D grid goes in as an x-y image (x, z): vtkFlyingEdges2D
// places the points of an x-z image off the plane (VTK 9.1).
vtkSmartPointer<vtkImageData> toImage(const IndicatorGrid& grid, int dimension) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  if (dimension == 2) {
    image->SetDimensions(grid.nodes[0], grid.nodes[2], 1);
    image->SetOrigin(grid.origin[0], grid.origin[2], 0);
  } else {
    image->SetDimensions(grid.nodes[0], grid.nodes[1], grid.nodes[2]);
    image->SetOrigin(grid.origin[0], grid.origin[1], grid.origin[2]);
  }
  image->SetSpacing(grid.spacing, grid.spacing, grid.spacing);
  vtkNew<vtkDoubleArray> values;
  values->SetName("indicator");
  values->SetNumberOfValues(static_cast<vtkIdType>(grid.values.size()));
  std::memcpy(values->GetPointer(0), grid.values.data(), grid.values.size() * sizeof(double));
  image->GetPointData()->SetScalars(values);
  return image;
}

// Points (x, z, 0) of a contour made in the x-y plane, moved to (x, 0, z).
void moveToXzPlane(vtkPolyData* surface) {
  vtkPoints* planar = surface->GetPoints();
  if (planar == nullptr) return;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(planar->GetNumberOfPoints());
  for (vtkIdType p = 0; p < planar->GetNumberOfPoints(); ++p) {
    double xy[3];
    planar->GetPoint(p, xy);
    points->SetPoint(p, xy[0], 0.0, xy[1]);
  }
  surface->SetPoints(points);
}

// Flying edges, then in 2D the segments joined into polylines.
vtkSmartPointer<vtkPolyData> contour(const IndicatorGrid& grid, int dimension, double isoValue) {
  if (grid.nodeCount() == 0) return vtkSmartPointer<vtkPolyData>::New();
  const auto image = toImage(grid, dimension);
  vtkSmartPointer<vtkPolyDataAlgorithm> last;
  vtkNew<vtkFlyingEdges2D> lines;
  vtkNew<vtkStripper> stripper;
  vtkNew<vtkFlyingEdges3D> triangles;
  if (dimension == 2) {
    lines->SetInputData(image);
    lines->SetValue(0, isoValue);
    lines->ComputeScalarsOff();
    stripper->SetInputConnection(lines->GetOutputPort());
    stripper->SetMaximumLength(100000);  // its limit; the default 1000 would cut long shores
    stripper->JoinContiguousSegmentsOn();
    last = stripper.Get();
  } else {
    triangles->SetInputData(image);
    triangles->SetValue(0, isoValue);
    triangles->ComputeScalarsOff();
    triangles->ComputeGradientsOff();
    triangles->ComputeNormalsOn();  // smooth shading in ParaView
    last = triangles.Get();
  }
  io::VtkMessageScope messages;  // VTK's complaints (and the executive's notes) off stderr
  last->Update();
  if (messages.hasErrors())
    throw std::runtime_error("contouring the fluid indicator failed: " + messages.reason(""));
  vtkSmartPointer<vtkPolyData> surface = last->GetOutput();
  if (dimension == 2) moveToXzPlane(surface);
  return surface;
}

void addTimeValue(vtkPolyData* data, double time) {
  vtkNew<vtkDoubleArray> timeValue;
  timeValue->SetName("TimeValue");
  timeValue->SetNumberOfValues(1);
  timeValue->SetValue(0, time);
  data->GetFieldData()->AddArray(timeValue);
}

vtkSmartPointer<vtkPolyData> freeSurfacePolyData(const io::ParticleFileData& particles,
                                                 const FreeSurfaceMarks& marks) {
  const auto n = static_cast<vtkIdType>(marks.particle.size());
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkUnsignedCharArray> onSurface;
  vtkNew<vtkTypeInt64Array> id;
  vtkNew<vtkDoubleArray> divergence;
  onSurface->SetName("freeSurface");
  id->SetName("id");
  divergence->SetName("divergence");
  onSurface->SetNumberOfValues(n);
  id->SetNumberOfValues(n);
  divergence->SetNumberOfValues(n);
  vtkNew<vtkIdTypeArray> offsets, connectivity;  // one vertex cell per particle
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType k = 0; k < n; ++k) {
    const std::size_t i = marks.particle[k];
    points->SetPoint(k, particles.position[i].data());
    onSurface->SetValue(k, marks.onSurface[k]);
    id->SetValue(k, particles.id[i]);
    divergence->SetValue(k, marks.divergence[k]);
    offsets->SetValue(k, k);
    connectivity->SetValue(k, k);
  }
  offsets->SetValue(n, n);
  vtkNew<vtkCellArray> vertices;
  vertices->SetData(offsets, connectivity);
  data->SetPoints(points);
  data->SetVerts(vertices);
  data->GetPointData()->AddArray(onSurface);
  data->GetPointData()->AddArray(id);
  data->GetPointData()->AddArray(divergence);
  return data;
}

void createDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw InputError(
        fmt::format("cannot create the directory '{}': {}", dir.string(), ec.message()));
}

template <int Dim, class Kernel>
FreeSurfaceMarks markFreeSurfaceWith(const io::ParticleFileData& particles, const Kernel& kernel,
                                     double threshold) {
  const std::size_t n = particles.size();
  FreeSurfaceMarks marks;
  std::vector<Vec<Dim>> position(n);
  std::vector<double> volume(n);
  for (std::size_t i = 0; i < n; ++i) {
    position[i] = fromXyz<Dim>(particles.position[i]);
    volume[i] = volumeOf(particles, i);
    if (particles.kind[i] == 0) marks.particle.push_back(i);
  }
  marks.divergence.assign(marks.particle.size(), 0.0);
  marks.onSurface.assign(marks.particle.size(), 0);
  if (marks.particle.empty()) return marks;

  // Cells of one support over the particles' box, by id: the sums' order (cell by cell) is the
  // same for any memory order.
  CellList<Dim> cells(CellList<Dim>::boxAround(position), kernel.support);
  cells.build(position, particles.id);
  const auto fluidCount = static_cast<long>(marks.particle.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < fluidCount; ++k) {
    const std::size_t i = marks.particle[k];
    double divergence = 0;
    cells.forEachNeighbour(position, i, kernel.support, [&](std::uint32_t j, double r2) {
      divergence -= volume[j] * r2 * kernel.gradFactor(std::sqrt(r2));
    });
    marks.divergence[k] = divergence;
    marks.onSurface[k] = divergence < threshold ? 1 : 0;
  }
  return marks;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

IndicatorGrid computeIndicator(const io::ParticleFileData& particles,
                               const IndicatorSettings& settings) {
  const bool twoD = particles.dimension == 2;
  std::vector<io::Vec3> position;
  std::vector<double> volume;
  io::Vec3 low, high;
  low.fill(std::numeric_limits<double>::infinity());
  high.fill(-std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (!summed(particles, i, settings.includeBoundary)) continue;
    io::Vec3 p = particles.position[i];
    if (twoD) p[1] = 0;  // the x-z plane
    position.push_back(p);
    volume.push_back(volumeOf(particles, i));
    for (int a = 0; a < 3; ++a) {
      low[a] = std::min(low[a], p[a]);
      high[a] = std::max(high[a], p[a]);
    }
  }
  IndicatorGrid grid;
  grid.spacing = settings.cellSize;
  if (position.empty()) return grid;

  const double support = 2.0 * settings.h;
  const double margin = 2.0 * support + settings.cellSize;
  // Counted in floating point first: a tiny cellSize must not overflow the integers.
  double count = 1;
  std::array<double, 3> nodes = {1, 1, 1};
  for (int a = 0; a < 3; ++a) {
    if (twoD && a == 1) continue;  // one node at y = 0
    grid.origin[a] = low[a] - margin;
    nodes[a] = std::ceil((high[a] - low[a] + 2.0 * margin) / settings.cellSize) + 1;
    count *= nodes[a];
  }
  if (!(count <= static_cast<double>(maxIndicatorNodes))) {
    std::string extent;
    for (int a = 0; a < 3; ++a)
      if (!(twoD && a == 1))
        extent += fmt::format("{}{:.4g}", extent.empty() ? "" : " x ", high[a] - low[a]);
    throw InputError(fmt::format(
        "{}: {:.6g} m gives {:.3g} grid nodes over the {} m extent of the particles (at most "
        "{:.3g}): expected a larger grid spacing",
        settings.cellSizeName, settings.cellSize, count, extent,
        static_cast<double>(maxIndicatorNodes)));
  }
  for (int a = 0; a < 3; ++a) grid.nodes[a] = static_cast<int>(nodes[a]);
  grid.values.assign(static_cast<std::size_t>(count), 0.0);
  withKernel(settings.kernel, particles.dimension, settings.h,
             [&](const auto& kernel) { scatterIndicator(kernel, position, volume, grid); });
  return grid;
}

SurfaceMesh contourIndicator(const IndicatorGrid& grid, int dimension, double isoValue) {
  const auto surface = contour(grid, dimension, isoValue);
  SurfaceMesh mesh;
  mesh.points.resize(static_cast<std::size_t>(surface->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
    surface->GetPoint(p, mesh.points[p].data());
  vtkIdType count;
  const vtkIdType* ids;
  vtkCellArray* lines = surface->GetLines();
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c) {
    lines->GetCellAtId(c, count, ids);
    mesh.polylines.emplace_back(ids, ids + count);
  }
  vtkCellArray* polygons = surface->GetPolys();
  for (vtkIdType c = 0; c < polygons->GetNumberOfCells(); ++c) {
    polygons->GetCellAtId(c, count, ids);
    for (vtkIdType k = 1; k + 1 < count; ++k)  // flying edges makes triangles only
      mesh.triangles.push_back({ids[0], ids[k], ids[k + 1]});
  }
  return mesh;
}

FreeSurfaceMarks markFreeSurface(const io::ParticleFileData& particles, KernelType kernel, double h,
                                 double threshold) {
  return withKernel(kernel, particles.dimension, h, [&](const auto& w) {
    return markFreeSurfaceWith<std::decay_t<decltype(w)>::dimension>(particles, w, threshold);
  });
}

double defaultFreeSurfaceThreshold(int dimension) {
  return dimension == 2 ? 1.5 : 2.4;
}

// ---------------------------------------------------------------------------------------------

SurfaceExtract::SurfaceExtract(const Dictionary& dict, const FunctionObjectContext& context)
    : FunctionObject(context) {
  std::vector<std::string> allowed = {"cellSize", "isoValue", "includeBoundary", "freeSurface",
                                      "freeSurfaceThreshold"};
  allowed.insert(allowed.end(), commonFunctionKeys.begin(), commonFunctionKeys.end());
  dict.allowOnly(allowed);
  // cellSize and freeSurfaceThreshold default to values known only with the particles.
  if (dict.found("cellSize")) settings_.cellSize = dict.scalar("cellSize", Bounds::positive());
  settings_.isoValue = dict.scalar("isoValue", 0.5, Bounds{0.0, 1.0, true, true});
  settings_.includeBoundary = dict.boolean("includeBoundary", false);
  settings_.freeSurface = dict.boolean("freeSurface", false);
  if (dict.found("freeSurfaceThreshold"))
    settings_.freeSurfaceThreshold =
        dict.scalar("freeSurfaceThreshold", Bounds{0.0, 3.0, true, false});
  where_ = dict.where();
  cellSizeLocation_ =
      fmt::format("{}: {}{}", dict.where("cellSize"),
                  dict.scope().empty() ? std::string("cellSize") : dict.scope() + ".cellSize",
                  settings_.cellSize ? "" : " (default 0.5 dx)");

  // The run's kernel and h, so that the indicator is the solver's own interpolation.
  settings_.interpolation = readInterpolation(context.caseDir);
}

void SurfaceExtract::check(const io::ParticleFileData& particles) const {
  for (int a = 0; a < 3; ++a) {
    if (!particles.periodic[a]) continue;
    throw InputError(fmt::format(
        "{}: surfaceExtract does not handle the periodic axis {} of the case (domain.periodic of "
        "system/preProcessDict): the water across its seam would show a surface there",
        where_, "xyz"[a]));
  }
}

void SurfaceExtract::execute(const io::ParticleFileData& particles) {
  if (!described_) check(particles);  // the first time, before anything is written
  if (particles.dimension != 2 && particles.dimension != 3)
    throw InputError(
        fmt::format("{}: particles of dimension {}: expected 2 or 3", name(), particles.dimension));
  if (!(particles.dx > 0))
    throw InputError(fmt::format("{}: the particles' spacing dx is {}: expected a positive value",
                                 name(), particles.dx));
  IndicatorSettings indicator;
  indicator.kernel = settings_.interpolation.kernel;
  indicator.h = settings_.interpolation.hdx * particles.dx;
  indicator.cellSize = settings_.cellSize.value_or(defaultCellSizeInDx * particles.dx);
  indicator.includeBoundary = settings_.includeBoundary;
  const double threshold =
      settings_.freeSurfaceThreshold.value_or(defaultFreeSurfaceThreshold(particles.dimension));
  if (!described_) {
    log::info(
        "{}: {} kernel, h = {:.6g} m ({} dx); cellSize {:.6g} m{}; isoValue {}{}", name(),
        kernelNames()[static_cast<int>(indicator.kernel)], indicator.h,
        settings_.interpolation.hdx, indicator.cellSize,
        settings_.cellSize ? "" : " (default: 0.5 dx)", settings_.isoValue,
        settings_.freeSurface ? fmt::format("; free surface where div r < {}", threshold) : "");
    described_ = true;
  }

  indicator.cellSizeName = cellSizeLocation_;
  const IndicatorGrid grid = computeIndicator(particles, indicator);
  const auto surface = contour(grid, particles.dimension, settings_.isoValue);
  addTimeValue(surface, particles.time);

  const fs::path outputDir = context().caseDir / "postProcessing" / name();
  const fs::path timeDir = outputDir / io::timeName(particles.time, context().timePrecision);
  createDirectory(timeDir);
  io::writePolyData(timeDir / "surface.vtp", surface);

  std::string freeSurfaceSummary;
  if (settings_.freeSurface) {
    const FreeSurfaceMarks marks =
        markFreeSurface(particles, indicator.kernel, indicator.h, threshold);
    const auto marked = std::count(marks.onSurface.begin(), marks.onSurface.end(), 1);
    const auto data = freeSurfacePolyData(particles, marks);
    addTimeValue(data, particles.time);
    io::writePolyData(timeDir / "freeSurface.vtp", data);
    freeSurfaceSummary = fmt::format("; {} of {} fluid particles on the free surface", marked,
                                     marks.particle.size());
  }

  io::writeCollection(outputDir, "surface.vtp", "surface.pvd");
  if (settings_.freeSurface) io::writeCollection(outputDir, "freeSurface.vtp", "freeSurface.pvd");

  const vtkIdType pieces =
      particles.dimension == 2 ? surface->GetNumberOfLines() : surface->GetNumberOfPolys();
  log::info("{}: {} points, {} {}{}", name(), surface->GetNumberOfPoints(), pieces,
            particles.dimension == 2 ? "polylines" : "triangles", freeSurfaceSummary);
}

std::unique_ptr<FunctionObject> makeSurfaceExtract(const Dictionary& dict,
                                                   const FunctionObjectContext& context) {
  return std::make_unique<SurfaceExtract>(dict, context);
}

}  // namespace sph::postProcess
