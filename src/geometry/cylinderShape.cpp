#include "geometry/cylinderShape.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include <vtkCylinderSource.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <Eigen/Geometry>

#include "geometry/preProcessDict.h"

namespace sph::geometry {

namespace {

// A unit vector perpendicular to a unit vector a.
Point perpendicular(const Point& a) {
  const Point helper = std::abs(a[0]) < 0.9 ? Point(1, 0, 0) : Point(0, 1, 0);
  return a.cross(helper).normalized();
}

}  // namespace

CylinderShape::CylinderShape(const Point& start, const Point& end, double radius)
    : start_(start),
      axis_((end - start).normalized()),
      length_((end - start).norm()),
      radius_(radius) {}

bool CylinderShape::contains(const Point& p) const {
  const Point d = p - start_;
  const double t = d.dot(axis_);
  if (t < 0.0 || t > length_) return false;
  return (d - t * axis_).squaredNorm() <= radius_ * radius_;
}

Point CylinderShape::closestPoint(const Point& p) const {
  const Point d = p - start_;
  const double t = d.dot(axis_);
  const Point radial = d - t * axis_;
  const double rho = radial.norm();
  const Point outward = rho > 0.0 ? Point(radial / rho) : perpendicular(axis_);
  if (t < 0.0 || t > length_ || rho > radius_) {
    // Outside: clamp onto the solid, which lands on the surface.
    return start_ + std::clamp(t, 0.0, length_) * axis_ + std::min(rho, radius_) * outward;
  }
  // Inside: the nearest of the mantle and the two discs.
  const double toMantle = radius_ - rho, toStart = t, toEnd = length_ - t;
  if (toMantle <= toStart && toMantle <= toEnd) return start_ + t * axis_ + radius_ * outward;
  if (toStart <= toEnd) return start_ + radial;
  return start_ + length_ * axis_ + radial;
}

double CylinderShape::volume() const {
  return std::numbers::pi * radius_ * radius_ * length_;
}

AxisBox CylinderShape::bounds() const {
  // Each end disc reaches r sqrt(1 - a_k^2) from its centre along axis k.
  Point reach;
  for (int k = 0; k < 3; ++k)
    reach[k] = radius_ * std::sqrt(std::max(0.0, 1.0 - axis_[k] * axis_[k]));
  const Point end = start_ + length_ * axis_;
  return {start_.cwiseMin(end) - reach, start_.cwiseMax(end) + reach};
}

vtkSmartPointer<vtkPolyData> CylinderShape::surface() const {
  // vtkCylinderSource makes it about the y axis, centred at the origin.
  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetRadius(radius_);
  cylinder->SetHeight(length_);
  cylinder->SetResolution(96);
  cylinder->CappingOn();
  const Eigen::AngleAxisd turn(Eigen::Quaterniond::FromTwoVectors(Point(0, 1, 0), axis_));
  const Point centre = start_ + 0.5 * length_ * axis_;
  vtkNew<vtkTransform> transform;
  transform->PostMultiply();
  transform->RotateWXYZ(turn.angle() * 180.0 / std::numbers::pi, turn.axis()[0], turn.axis()[1],
                        turn.axis()[2]);
  transform->Translate(centre[0], centre[1], centre[2]);
  vtkNew<vtkTransformPolyDataFilter> placed;
  placed->SetInputConnection(cylinder->GetOutputPort());
  placed->SetTransform(transform);
  placed->Update();
  return placed->GetOutput();
}

namespace {

std::shared_ptr<const Shape> readCylinderShape(const Dictionary& d, const ShapeEntry& entry) {
  const Point start = readPoint(d, "start", entry.dimension),
              end = readPoint(d, "end", entry.dimension);
  if (!((end - start).norm() > 0.0)) d.fail("end", "the axis end must differ from its start");
  return std::make_shared<CylinderShape>(start, end, d.scalar("radius", Bounds::positive()));
}

}  // namespace

ShapeType cylinderShapeType() {
  return {.keys = {"start", "end", "radius"},
          .placingKey = "radius",
          .onlyDimension = 3,
          .read = readCylinderShape};
}

}  // namespace sph::geometry
