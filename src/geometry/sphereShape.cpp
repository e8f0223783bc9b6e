#include "geometry/sphereShape.h"

#include <cmath>
#include <memory>
#include <numbers>

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSphereSource.h>

#include "geometry/preProcessDict.h"

namespace sph::geometry {

SphereShape::SphereShape(const Point& centre, double radius, int dimension)
    : centre_(centre), radius_(radius), dimension_(dimension) {}

bool SphereShape::contains(const Point& p) const {
  return (p - centre_).squaredNorm() <= radius_ * radius_;
}

Point SphereShape::closestPoint(const Point& p) const {
  const Point d = p - centre_;
  const double r = d.norm();
  // The centre is equally far from every surface point: any one will do.
  if (r == 0.0) return centre_ + Point(radius_, 0.0, 0.0);
  return centre_ + d * (radius_ / r);
}

double SphereShape::volume() const {
  return dimension_ == 2 ? std::numbers::pi * radius_ * radius_
                         : 4.0 / 3.0 * std::numbers::pi * radius_ * radius_ * radius_;
}

AxisBox SphereShape::bounds() const {
  Point extent = Point::Constant(radius_);
  if (dimension_ == 2) extent[1] = 0.0;
  return {centre_ - extent, centre_ + extent};
}

vtkSmartPointer<vtkPolyData> SphereShape::surface() const {
  if (dimension_ == 3) {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(centre_[0], centre_[1], centre_[2]);
    sphere->SetRadius(radius_);
    sphere->SetThetaResolution(96);
    sphere->SetPhiResolution(48);
    sphere->Update();
    return sphere->GetOutput();
  }
  // The circle as a closed poly-line in the x-z plane.
  constexpr int segments = 192;
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(segments + 1);
  for (int k = 0; k < segments; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / segments;
    points->InsertNextPoint(centre_[0] + radius_ * std::cos(angle), 0.0,
                            centre_[2] + radius_ * std::sin(angle));
    lines->InsertCellPoint(k);
  }
  lines->InsertCellPoint(0);
  polyData->SetPoints(points);
  polyData->SetLines(lines);
  return polyData;
}

namespace {

std::shared_ptr<const Shape> readSphereShape(const Dictionary& d, const ShapeEntry& entry) {
  const Point centre = readPoint(d, "centre", entry.dimension);
  return std::make_shared<SphereShape>(centre, d.scalar("radius", Bounds::positive()),
                                       entry.dimension);
}

}  // namespace

ShapeType sphereShapeType() {
  return {.keys = {"centre", "radius"}, .placingKey = "radius", .read = readSphereShape};
}

}  // namespace sph::geometry
