#pragma once
// Rigid rotation about a fixed axis through a point (a flap on its hinge, a rotating paddle) at a
// constant angular velocity from startTime until endTime or until it has turned endAngle; before
// and after, the body rests where it is. Positions follow from the angle turned since startTime
// (x = c + R(angle) (xRef - c)), so a full turn brings every particle back to round-off.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "core/vector.h"
#include "motion/rigidPose.h"

namespace sph {

template <int Dim>
struct RotationMotion {
  Vec<Dim> centre = Vec<Dim>::Zero();  // a point on the axis (m)
  // Unit axis (x, y, z); in 2D (the x-z plane) it is (0, +-1, 0).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();
  double angularVelocity = 0.0;                               // rad/s, right-handed about axis
  double startTime = 0.0;                                     // s
  double endTime = std::numeric_limits<double>::infinity();   // s
  double endAngle = std::numeric_limits<double>::infinity();  // rad, the angle turned at most

  // The signed angle turned by time t (rad, right-handed about axis).
  double angle(double t) const {
    const double turned =
        std::abs(angularVelocity) * (std::clamp(t, startTime, endTime) - startTime);
    return std::copysign(std::min(turned, endAngle), angularVelocity);
  }
  bool turning(double t) const { return t >= startTime && t < endTime; }

  // The rotation by angle about the axis, and the matrix of omega x r for the angular velocity
  // omega = angularVelocity axis.
  Mat<Dim> rotation(double angle) const {
    const double c = std::cos(angle), s = std::sin(angle);
    if constexpr (Dim == 2) {
      // About +y (axis[1] = 1): x' = c x + s z, z' = -s x + c z; about -y the sine flips.
      const double sy = axis[1] * s;
      Mat<2> r;
      r << c, sy, -sy, c;
      return r;
    } else {
      const Mat<3> k = cross();
      return Mat<3>::Identity() + s * k + (1.0 - c) * (k * k);  // Rodrigues
    }
  }
  Mat<Dim> spin(double omega) const {
    if constexpr (Dim == 2) {
      Mat<2> w;
      w << 0.0, omega * axis[1], -omega * axis[1], 0.0;  // omega y x (x, 0, z) = omega (z, -x)
      return w;
    } else {
      return omega * cross();
    }
  }

  RigidPose<Dim> pose(double t) const {
    return RigidPose<Dim>::rotationAbout(centre, rotation(angle(t)),
                                         turning(t) ? spin(angularVelocity) : Mat<Dim>::Zero());
  }

 private:
  // The matrix of axis x r.
  Mat<3> cross() const {
    Mat<3> k;
    k << 0.0, -axis[2], axis[1], axis[2], 0.0, -axis[0], -axis[1], axis[0], 0.0;
    return k;
  }
};

}  // namespace sph
