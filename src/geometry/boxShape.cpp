#include "geometry/boxShape.h"

#include <algorithm>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include "geometry/preProcessDict.h"

namespace sph::geometry {

BoxShape::BoxShape(const Point& min, const Point& max, int dimension,
                   const std::array<bool, 6>& open)
    : min_(min), max_(max), dimension_(dimension), open_(open) {
  if (dimension_ == 2) {
    min_[1] = max_[1] = 0.0;
    open_[2] = open_[3] = true;  // no y faces in the x-z plane
  }
}

bool BoxShape::contains(const Point& p) const {
  for (int a = 0; a < 3; ++a) {
    if (active(a) && (p[a] < min_[a] || p[a] > max_[a])) return false;
  }
  return true;
}

// The nearest point over the closed faces, each a rectangle: clamp p into the face.
Point BoxShape::closestPoint(const Point& p) const {
  Point best = p;
  double best2 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (!active(a)) continue;
    for (int side = 0; side < 2; ++side) {
      if (open_[2 * a + side]) continue;
      Point q;
      for (int b = 0; b < 3; ++b) q[b] = std::clamp(p[b], min_[b], max_[b]);
      q[a] = side == 0 ? min_[a] : max_[a];
      const double d2 = (q - p).squaredNorm();
      if (d2 < best2) {
        best2 = d2;
        best = q;
      }
    }
  }
  return best;
}

double BoxShape::volume() const {
  double v = 1.0;
  for (int a = 0; a < 3; ++a)
    if (active(a)) v *= max_[a] - min_[a];
  return v;
}

bool BoxShape::beyondOpening(const Point& p) const {
  for (int a = 0; a < 3; ++a) {
    if (!active(a)) continue;
    if (open_[2 * a] && p[a] < min_[a]) return true;
    if (open_[2 * a + 1] && p[a] > max_[a]) return true;
  }
  return false;
}

vtkSmartPointer<vtkPolyData> BoxShape::surface() const {
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  // Corner c has x = max if bit 0 is set, y = max for bit 1, z = max for bit 2.
  for (int c = 0; c < 8; ++c) {
    points->InsertNextPoint(c & 1 ? max_[0] : min_[0], c & 2 ? max_[1] : min_[1],
                            c & 4 ? max_[2] : min_[2]);
  }
  if (dimension_ == 2) {
    // The four sides in the x-z plane (corners with y = min), counter-clockwise seen from +y.
    const std::array<std::array<vtkIdType, 2>, 4> sides{{{0, 1}, {1, 5}, {5, 4}, {4, 0}}};
    const std::array<int, 4> face{4, 1, 5, 0};  // zMin, xMax, zMax, xMin
    for (int s = 0; s < 4; ++s) {
      if (open_[face[s]]) continue;
      cells->InsertNextCell(2, sides[s].data());
    }
    polyData->SetPoints(points);
    polyData->SetLines(cells);
    return polyData;
  }
  // Faces xMin, xMax, yMin, yMax, zMin, zMax, each wound outwards.
  const std::array<std::array<vtkIdType, 4>, 6> quads{
      {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}}};
  for (int f = 0; f < 6; ++f) {
    if (!open_[f]) cells->InsertNextCell(4, quads[f].data());
  }
  polyData->SetPoints(points);
  polyData->SetPolys(cells);
  return polyData;
}

namespace {

std::shared_ptr<const Shape> readBoxShape(const Dictionary& d, const ShapeEntry& entry) {
  const int dimension = entry.dimension;
  Point min, max;
  readBox(d, dimension, min, max);
  std::array<bool, 6> open{};
  if (d.found("open")) {
    const std::vector<std::string> all{"xMin", "xMax", "yMin", "yMax", "zMin", "zMax"};
    for (const std::string& face : d.wordList("open", sideNames(dimension)))
      open[static_cast<std::size_t>(std::find(all.begin(), all.end(), face) - all.begin())] = true;
  }
  return std::make_shared<BoxShape>(min, max, dimension, open);
}

}  // namespace

ShapeType boxShapeType() {
  return {.keys = {"min", "max"}, .wallKeys = {"open"}, .placingKey = "max", .read = readBoxShape};
}

}  // namespace sph::geometry
