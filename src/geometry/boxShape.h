#pragma once
// An axis-aligned box (a rectangle in the x-z plane in 2D). As a wall, faces listed as open
// (`open: [zMax]`) carry no particles: an open-topped tank.
#include <array>

#include "geometry/shape.h"
#include "geometry/shapeType.h"

namespace sph::geometry {

class BoxShape : public Shape {
 public:
  // open: faces xMin, xMax, yMin, yMax, zMin, zMax left out of the surface. In 2D the y extent
  // is ignored (min and max are set to y = 0).
  BoxShape(const Point& min, const Point& max, int dimension, const std::array<bool, 6>& open = {});

  bool contains(const Point& p) const override;
  Point closestPoint(const Point& p) const override;
  double volume() const override;
  AxisBox bounds() const override { return {min_, max_}; }
  vtkSmartPointer<vtkPolyData> surface() const override;
  bool beyondOpening(const Point& p) const override;

 private:
  bool active(int axis) const { return dimension_ == 3 || axis != 1; }
  Point min_, max_;
  int dimension_;
  std::array<bool, 6> open_;
};

// A box entry of `shapes`: min, max; as a wall also open (faces left out, as walls.box).
ShapeType boxShapeType();

}  // namespace sph::geometry
