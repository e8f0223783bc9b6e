#pragma once
// A simple polygon in the x-z plane (2D cases): vertices in order, closed implicitly (the last
// joins the first), either winding.
#include <string>
#include <vector>

#include "geometry/shape.h"
#include "geometry/shapeType.h"

namespace sph::geometry {

class PolygonShape : public Shape {
 public:
  // vertices: at least 3, y = 0, forming a simple polygon (see problem()).
  explicit PolygonShape(std::vector<Point> vertices);

  // Why vertices do not make a simple polygon ("edges 0 and 2 cross at (x, 0, z)", ...), or ""
  // when they do.
  static std::string problem(const std::vector<Point>& vertices);

  bool contains(const Point& p) const override;
  Point closestPoint(const Point& p) const override;
  double volume() const override;  // the area
  AxisBox bounds() const override;
  vtkSmartPointer<vtkPolyData> surface() const override;

 private:
  std::vector<Point> vertices_;
};

// A polygon entry of `shapes`: vertices [[x, 0, z], ...]; 2D only.
ShapeType polygonShapeType();

}  // namespace sph::geometry
