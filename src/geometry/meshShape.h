#pragma once
// A triangle mesh read from an STL (ASCII or binary) or OBJ file: cleaned, triangulated,
// scaled, rotated and translated, checked to be closed where an inside is needed.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <vtkSmartPointer.h>

#include "geometry/shape.h"
#include "geometry/shapeType.h"

class vtkCellLocator;
class vtkGenericCell;

namespace sph::geometry {

// Applied in this order: scale, then each rotation in turn (about the origin), then translate.
struct MeshTransform {
  Point scale = Point::Ones();
  std::vector<std::pair<Point, double>> rotations;  // (axis, angle in degrees)
  Point translate = Point::Zero();
};

class MeshShape : public Shape {
 public:
  // Reads and prepares the mesh. mustBeClosed: refuse a mesh with boundary or non-manifold
  // edges (needed for an inside). Problems are InputErrors starting with `where` ("<dict
  // file>:<line>: shapes[2].file") and naming the file.
  MeshShape(const std::filesystem::path& file, const MeshTransform& transform, bool mustBeClosed,
            const std::string& where);
  ~MeshShape() override;

  bool contains(const Point& p) const override;
  std::vector<char> containsAll(const std::vector<Point>& points) const override;
  Point closestPoint(const Point& p) const override;
  double volume() const override { return volume_; }
  AxisBox bounds() const override { return bounds_; }
  vtkSmartPointer<vtkPolyData> surface() const override { return surface_; }
  std::size_t triangles() const;

 private:
  vtkSmartPointer<vtkPolyData> surface_;
  // Closest-point queries reuse the locator and a scratch cell (not thread safe).
  vtkSmartPointer<vtkCellLocator> locator_;
  vtkSmartPointer<vtkGenericCell> cell_;
  double volume_ = 0.0;
  AxisBox bounds_;
};

// A mesh entry of `shapes`: file (in constant/geometry/), scale, rotate, translate; 3D only.
ShapeType meshShapeType();

}  // namespace sph::geometry
