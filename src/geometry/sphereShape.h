#pragma once
// A sphere; in a 2D case its section by the x-z plane, a circle (the centre has y = 0).
#include "geometry/shape.h"
#include "geometry/shapeType.h"

namespace sph::geometry {

class SphereShape : public Shape {
 public:
  SphereShape(const Point& centre, double radius, int dimension);

  bool contains(const Point& p) const override;
  Point closestPoint(const Point& p) const override;
  double volume() const override;
  AxisBox bounds() const override;
  vtkSmartPointer<vtkPolyData> surface() const override;

 private:
  Point centre_;
  double radius_;
  int dimension_;
};

// A sphere entry of `shapes`: centre, radius (in 2D the circle in the x-z plane).
ShapeType sphereShapeType();

}  // namespace sph::geometry
