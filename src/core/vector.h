#pragma once
// Small fixed-size vectors. The code is written once for both dimensions: Vec<2> holds (x, z)
// of a 2D case in the x-z plane, Vec<3> holds (x, y, z); the vertical is always the last axis.
#include <array>

#include <Eigen/Core>

namespace sph {

template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

template <int Dim>
inline constexpr int verticalAxis = Dim - 1;

// Files and dictionaries always speak 3D (x, y, z); a 2D case drops y.
template <int Dim>
Vec<Dim> fromXyz(const std::array<double, 3>& p) {
  if constexpr (Dim == 2) {
    return Vec<2>(p[0], p[2]);
  } else {
    return Vec<3>(p[0], p[1], p[2]);
  }
}

template <int Dim>
std::array<double, 3> toXyz(const Vec<Dim>& v) {
  if constexpr (Dim == 2) {
    return {v[0], 0.0, v[1]};
  } else {
    return {v[0], v[1], v[2]};
  }
}

}  // namespace sph
