#pragma once
// Translation at constant velocity from startTime to endTime (the lifting gate); before and
// after, the body rests where it is.
#include <algorithm>
#include <limits>

#include "core/vector.h"
#include "motion/rigidPose.h"

namespace sph {

template <int Dim>
struct LinearMotion {
  Vec<Dim> velocity = Vec<Dim>::Zero();  // m/s
  double startTime = 0.0;                // s
  double endTime = std::numeric_limits<double>::infinity();

  // Displacement since startTime, evaluated exactly at t (no accumulation of round-off).
  Vec<Dim> displacement(double t) const {
    return velocity * (std::clamp(t, startTime, endTime) - startTime);
  }
  Vec<Dim> velocityAt(double t) const {
    return (t >= startTime && t < endTime) ? velocity : Vec<Dim>::Zero();
  }
  RigidPose<Dim> pose(double t) const {
    return RigidPose<Dim>::translation(displacement(t), velocityAt(t));
  }
};

}  // namespace sph
