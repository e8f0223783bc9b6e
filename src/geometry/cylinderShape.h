#pragma once
// A solid circular cylinder (3D): the axis from start to end, closed by its two end discs.
#include "geometry/shape.h"
#include "geometry/shapeType.h"

namespace sph::geometry {

class CylinderShape : public Shape {
 public:
  CylinderShape(const Point& start, const Point& end, double radius);

  bool contains(const Point& p) const override;
  Point closestPoint(const Point& p) const override;
  double volume() const override;
  AxisBox bounds() const override;
  vtkSmartPointer<vtkPolyData> surface() const override;

 private:
  Point start_, axis_;  // axis_: unit vector from start to end
  double length_, radius_;
};

// A cylinder entry of `shapes`: start, end (the points of its axis), radius; 3D only.
ShapeType cylinderShapeType();

}  // namespace sph::geometry
