#include "geometry/polygonShape.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "core/errors.h"

namespace sph::geometry {

namespace {

// 2D cross product of (b - a) and (c - a) in the x-z plane: > 0 when c is left of a -> b.
double orientation(const Point& a, const Point& b, const Point& c) {
  return (b[0] - a[0]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[0] - a[0]);
}

// Whether c, collinear with a and b, lies within the box spanned by a and b.
bool onSegment(const Point& a, const Point& b, const Point& c) {
  return c[0] >= std::min(a[0], b[0]) && c[0] <= std::max(a[0], b[0]) &&
         c[2] >= std::min(a[2], b[2]) && c[2] <= std::max(a[2], b[2]);
}

// Whether the closed segments ab and cd share a point (touching and overlapping included).
bool segmentsMeet(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const double o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) ||
         (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
}

Point closestOnSegment(const Point& a, const Point& b, const Point& p) {
  const Point ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return a + t * ab;
}

std::string shown(const Point& p) {
  return fmt::format("({}, {}, {})", p[0], p[1], p[2]);
}

}  // namespace

PolygonShape::PolygonShape(std::vector<Point> vertices) : vertices_(std::move(vertices)) {}

std::string PolygonShape::problem(const std::vector<Point>& v) {
  const std::size_t n = v.size();
  if (n < 3) return fmt::format("a polygon needs at least 3 vertices, got {}", n);
  for (std::size_t i = 0; i < n; ++i) {
    if (v[i] == v[(i + 1) % n])
      return fmt::format("vertices {} and {} coincide at {}", i, (i + 1) % n, shown(v[i]));
  }
  // Edge i runs from vertex i to vertex i + 1. Neighbouring edges share a vertex and may meet
  // nowhere else (no spike folding back); other edges may not meet at all.
  for (std::size_t i = 0; i < n; ++i) {
    const Point &a = v[i], &b = v[(i + 1) % n], &c = v[(i + 2) % n];
    if (orientation(a, b, c) == 0.0 && (b - a).dot(c - b) < 0.0) {
      return fmt::format("edges {} and {} fold back onto each other at vertex {} {}", i,
                         (i + 1) % n, (i + 1) % n, shown(b));
    }
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // the closing edge neighbours edge 0
      if (segmentsMeet(a, b, v[j], v[(j + 1) % n])) {
        return fmt::format(
            "edges {} ({} to {}) and {} ({} to {}) cross: the polygon must not "
            "intersect itself",
            i, shown(a), shown(b), j, shown(v[j]), shown(v[(j + 1) % n]));
      }
    }
  }
  double twiceArea = 0.0;
  for (std::size_t i = 0; i < n; ++i) twiceArea += orientation(Point::Zero(), v[i], v[(i + 1) % n]);
  if (twiceArea == 0.0) return "the polygon has no area (all vertices on one line)";
  return "";
}

// Even-odd rule on a ray towards +x, half-open in z so that a vertex is crossed once.
bool PolygonShape::contains(const Point& p) const {
  bool inside = false;
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point &a = vertices_[i], &b = vertices_[j];
    if ((a[2] > p[2]) != (b[2] > p[2])) {
      const double x = a[0] + (p[2] - a[2]) * (b[0] - a[0]) / (b[2] - a[2]);
      if (p[0] < x) inside = !inside;
    }
  }
  return inside;
}

Point PolygonShape::closestPoint(const Point& p) const {
  Point best = vertices_[0];
  double best2 = std::numeric_limits<double>::infinity();
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point q = closestOnSegment(vertices_[i], vertices_[(i + 1) % n], p);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      best = q;
    }
  }
  return best;
}

double PolygonShape::volume() const {
  double twiceArea = 0.0;
  const std::size_t n = vertices_.size();
  for (std::size_t i = 0; i < n; ++i)
    twiceArea +=
        vertices_[i][0] * vertices_[(i + 1) % n][2] - vertices_[(i + 1) % n][0] * vertices_[i][2];
  return 0.5 * std::abs(twiceArea);
}

AxisBox PolygonShape::bounds() const {
  AxisBox box{vertices_[0], vertices_[0]};
  for (const Point& v : vertices_) {
    box.min = box.min.cwiseMin(v);
    box.max = box.max.cwiseMax(v);
  }
  return box;
}

vtkSmartPointer<vtkPolyData> PolygonShape::surface() const {
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  const auto n = static_cast<vtkIdType>(vertices_.size());
  lines->InsertNextCell(n + 1);
  for (vtkIdType i = 0; i < n; ++i) {
    const Point& v = vertices_[static_cast<std::size_t>(i)];
    points->InsertNextPoint(v[0], v[1], v[2]);
    lines->InsertCellPoint(i);
  }
  lines->InsertCellPoint(0);
  polyData->SetPoints(points);
  polyData->SetLines(lines);
  return polyData;
}

namespace {

std::shared_ptr<const Shape> readPolygonShape(const Dictionary& d, const ShapeEntry&) {
  const auto lists = d.scalarLists("vertices", {3});
  std::vector<Point> vertices;
  for (std::size_t i = 0; i < lists.size(); ++i) {
    const auto& v = lists[i];
    if (v[1] != 0.0) {
      throw InputError(fmt::format("{}: a polygon lies in the x-z plane, so y must be 0, got {}",
                                   d.whereElement("vertices", i), v[1]));
    }
    vertices.emplace_back(v[0], 0.0, v[2]);
  }
  const std::string problem = PolygonShape::problem(vertices);
  if (!problem.empty()) d.fail("vertices", problem);
  return std::make_shared<PolygonShape>(vertices);
}

}  // namespace

ShapeType polygonShapeType() {
  return {
      .keys = {"vertices"}, .placingKey = "vertices", .onlyDimension = 2, .read = readPolygonShape};
}

}  // namespace sph::geometry
