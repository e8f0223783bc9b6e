#include "geometry/meshShape.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkCellLocator.h>
#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkFeatureEdges.h>
#include <vtkGenericCell.h>
#include <vtkMassProperties.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSTLReader.h>
#include <vtkSelectEnclosedPoints.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkTriangleFilter.h>

#include "core/errors.h"
#include "io/particleFile.h"

namespace sph::geometry {

namespace {

// vtkSelectEnclosedPoints' tolerance is a fraction of the mesh's bounding-box diagonal; its
// default (1e-4) would blur the surface by far more than the 1e-6 dx nudge of the fill test.
constexpr double enclosedPointsTolerance = 1e-10;

std::string lowerExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// The triangles of the file, points merged, without normals or texture coordinates (an OBJ
// vertex repeated with different normals is one point).
vtkSmartPointer<vtkPolyData> readTriangles(const std::filesystem::path& file,
                                           const std::string& where) {
  io::captureVtkErrors();  // reader complaints become our one-line error below, not stderr
  const std::string ext = lowerExtension(file);
  vtkSmartPointer<vtkPolyData> raw;
  if (ext == ".stl") {
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName(file.string().c_str());
    reader->Update();
    raw = reader->GetOutput();
  } else {
    vtkNew<vtkOBJReader> reader;
    reader->SetFileName(file.string().c_str());
    reader->Update();
    raw = reader->GetOutput();
  }
  if (!raw->GetPoints() || raw->GetNumberOfPolys() == 0) {
    throw InputError(fmt::format("{}: {}: no triangles read: not a valid {} file", where,
                                 file.string(), ext == ".stl" ? "STL (ASCII or binary)" : "OBJ"));
  }
  vtkNew<vtkPolyData> geometryOnly;
  geometryOnly->SetPoints(raw->GetPoints());
  geometryOnly->SetPolys(raw->GetPolys());
  vtkNew<vtkCleanPolyData> clean;  // merges the corners that STL stores once per triangle
  clean->SetInputData(geometryOnly);
  clean->ConvertLinesToPointsOff();
  clean->ConvertPolysToLinesOff();
  clean->ConvertStripsToPolysOff();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());
  triangles->PassLinesOff();
  triangles->PassVertsOff();
  triangles->Update();
  vtkSmartPointer<vtkPolyData> out = triangles->GetOutput();
  bool finite = true;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints() && finite; ++i) {
    double x[3];
    out->GetPoint(i, x);
    finite = std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
  }
  if (!finite) {
    throw InputError(
        fmt::format("{}: {}: vertex coordinates that are not finite numbers (a "
                    "damaged file?)",
                    where, file.string()));
  }
  if (out->GetNumberOfPolys() == 0) {
    throw InputError(
        fmt::format("{}: {}: no triangles left after merging its points (degenerate mesh)", where,
                    file.string()));
  }
  return out;
}

std::string shown(const double* x) {
  return fmt::format("({:.6g}, {:.6g}, {:.6g})", x[0], x[1], x[2]);
}

// Refuses a surface with boundary edges (holes) or non-manifold edges (more than two triangles
// on an edge): it encloses no well-defined inside.
void checkClosed(vtkPolyData* mesh, const std::filesystem::path& file, const std::string& where) {
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(mesh);
  edges->BoundaryEdgesOn();
  edges->NonManifoldEdgesOn();
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->Update();
  vtkPolyData* open = edges->GetOutput();
  const vtkIdType count = open->GetNumberOfCells();
  if (count == 0) return;
  std::vector<std::string> shownEdges;
  for (vtkIdType c = 0; c < std::min<vtkIdType>(count, 3); ++c) {
    double a[3], b[3];
    vtkCell* line = open->GetCell(c);
    open->GetPoint(line->GetPointId(0), a);
    open->GetPoint(line->GetPointId(1), b);
    shownEdges.push_back(shown(a) + "-" + shown(b));
  }
  throw InputError(fmt::format(
      "{}: {} is not a closed surface: {} open edge{} (boundary or non-manifold, in the file's "
      "coordinates), e.g. {}{}: close the mesh, or use it as a wall with fluidSide: both",
      where, file.string(), count, count == 1 ? "" : "s", fmt::join(shownEdges, ", "),
      count > 3 ? ", ..." : ""));
}

vtkSmartPointer<vtkPolyData> transformed(vtkPolyData* mesh, const MeshTransform& t) {
  vtkNew<vtkTransform> transform;
  transform->PostMultiply();  // each call applies after the previous ones
  transform->Scale(t.scale[0], t.scale[1], t.scale[2]);
  for (const auto& [axis, angle] : t.rotations)
    transform->RotateWXYZ(angle, axis[0], axis[1], axis[2]);
  transform->Translate(t.translate[0], t.translate[1], t.translate[2]);
  vtkNew<vtkTransformPolyDataFilter> filter;
  filter->SetInputData(mesh);
  filter->SetTransform(transform);
  // STL stores float; the surface as placed is double, so that points put on it stay on it.
  filter->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  filter->Update();
  return filter->GetOutput();
}

// Winds every triangle outwards (STL files do not always agree with themselves; a mirroring
// scale turns them all inside out), so that the volume is right and ParaView shades it well.
vtkSmartPointer<vtkPolyData> orientedOutwards(vtkPolyData* mesh) {
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(mesh);
  normals->ConsistencyOn();
  normals->AutoOrientNormalsOn();
  normals->SplittingOff();
  normals->ComputePointNormalsOff();
  normals->ComputeCellNormalsOn();
  normals->Update();
  return normals->GetOutput();
}

}  // namespace

MeshShape::MeshShape(const std::filesystem::path& file, const MeshTransform& transform,
                     bool mustBeClosed, const std::string& where) {
  const vtkSmartPointer<vtkPolyData> read = readTriangles(file, where);
  if (mustBeClosed) checkClosed(read, file, where);
  surface_ = transformed(read, transform);
  if (mustBeClosed) {
    surface_ = orientedOutwards(surface_);
    vtkNew<vtkMassProperties> mass;
    mass->SetInputData(surface_);
    mass->Update();
    volume_ = mass->GetVolume();
  }
  double b[6];
  surface_->GetBounds(b);
  bounds_ = {Point(b[0], b[2], b[4]), Point(b[1], b[3], b[5])};
  locator_ = vtkSmartPointer<vtkCellLocator>::New();
  locator_->SetDataSet(surface_);
  locator_->BuildLocator();
  cell_ = vtkSmartPointer<vtkGenericCell>::New();
}

MeshShape::~MeshShape() = default;

std::size_t MeshShape::triangles() const {
  return static_cast<std::size_t>(surface_->GetNumberOfPolys());
}

bool MeshShape::contains(const Point& p) const {
  return containsAll({p})[0] != 0;
}

// Ray casting with votes over several rays (vtkSelectEnclosedPoints); its random directions
// come from a pool with a fixed seed, indexed by point, so the answer is reproducible.
std::vector<char> MeshShape::containsAll(const std::vector<Point>& points) const {
  std::vector<char> inside(points.size(), 0);
  if (points.empty()) return inside;
  vtkNew<vtkPoints> vtkPts;
  vtkPts->SetDataTypeToDouble();
  vtkPts->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    vtkPts->SetPoint(static_cast<vtkIdType>(i), points[i].data());
  vtkNew<vtkPolyData> query;
  query->SetPoints(vtkPts);
  vtkNew<vtkSelectEnclosedPoints> select;
  select->SetInputData(query);
  select->SetSurfaceData(surface_);
  select->SetTolerance(enclosedPointsTolerance);
  select->Update();
  for (std::size_t i = 0; i < points.size(); ++i)
    inside[i] = select->IsInside(static_cast<vtkIdType>(i)) ? 1 : 0;
  return inside;
}

Point MeshShape::closestPoint(const Point& p) const {
  double x[3] = {p[0], p[1], p[2]}, closest[3];
  vtkIdType cellId = -1;
  int subId = 0;
  double distance2 = 0.0;
  locator_->FindClosestPoint(x, closest, cell_, cellId, subId, distance2);
  return {closest[0], closest[1], closest[2]};
}

namespace {

MeshTransform readTransform(const Dictionary& d) {
  MeshTransform t;
  if (d.found("scale")) {
    if (d.isList("scale")) {
      const auto s = d.scalarList("scale", {3}, Bounds::positive());
      t.scale = {s[0], s[1], s[2]};
    } else {
      t.scale = Point::Constant(d.scalar("scale", Bounds::positive()));
    }
  }
  if (d.found("rotate")) {
    const std::vector<Dictionary> rotations =
        d.isList("rotate") ? d.dictList("rotate") : std::vector<Dictionary>{d.subDict("rotate")};
    for (const Dictionary& r : rotations) {
      r.allowOnly({"axis", "angle"});
      const auto a = r.scalarList("axis", {3});
      const Point axis(a[0], a[1], a[2]);
      if (!(axis.norm() > 0.0)) r.fail("axis", "the rotation axis must not be the zero vector");
      t.rotations.push_back({axis, r.scalar("angle", Bounds::any())});
    }
  }
  if (d.found("translate")) {
    const auto v = d.scalarList("translate", {3});
    t.translate = {v[0], v[1], v[2]};
  }
  return t;
}

std::shared_ptr<const Shape> readMeshShape(const Dictionary& d, const ShapeEntry& entry) {
  const std::string file = d.text("file");
  const std::filesystem::path geometryDir = entry.caseDir / "constant" / "geometry";
  const std::filesystem::path path = geometryDir / file;
  const std::string ext = lowerExtension(path);
  if (ext != ".stl" && ext != ".obj") {
    d.fail("file", fmt::format("'{}' is neither an .stl nor an .obj file", file));
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    d.fail("file", fmt::format("{} not found (mesh files live in constant/geometry/ of the case)",
                               path.string()));
  }
  const MeshTransform transform = readTransform(d);
  const std::string where = fmt::format("{}: {}.file", d.where("file"), d.scope());
  return std::make_shared<MeshShape>(path, transform, entry.mustBeClosed, where);
}

std::string describeMesh(const Dictionary& d) {
  return fmt::format("mesh {}", d.text("file"));
}

}  // namespace

ShapeType meshShapeType() {
  return {.keys = {"file", "scale", "rotate", "translate"},
          .placingKey = "file",
          .onlyDimension = 3,
          .read = readMeshShape,
          .describe = describeMesh};
}

}  // namespace sph::geometry
