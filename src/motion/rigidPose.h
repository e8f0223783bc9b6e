#pragma once
// Where a rigid body is at one time, as a map from each particle's reference position (where
// preProcess put it, displacement zero) to its position, and from its position to its velocity:
//   x = rotation xRef + shift,   v = spin x + drift.
// A motion evaluates this once per body and step; the particle loops apply it without knowing
// the motion's type. Positions are always taken from the reference, never accumulated from step
// to step, so they carry no drift: a translation places x = xRef + d(t) exactly (the identity
// matrix multiplies exactly).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/vector.h"

namespace sph {

template <int Dim>
using Mat = Eigen::Matrix<double, Dim, Dim>;

template <int Dim>
struct RigidPose {
  Mat<Dim> rotation = Mat<Dim>::Identity();
  Vec<Dim> shift = Vec<Dim>::Zero();
  Mat<Dim> spin = Mat<Dim>::Zero();  // the angular velocity as a matrix: spin r = omega x r
  Vec<Dim> drift = Vec<Dim>::Zero();

  // A translation by displacement moving at velocity.
  static RigidPose translation(const Vec<Dim>& displacement, const Vec<Dim>& velocity) {
    RigidPose pose;
    pose.shift = displacement;
    pose.drift = velocity;
    return pose;
  }

  // A rotation by rotation about centre, turning at spin: x = c + R (xRef - c), v = spin (x - c).
  static RigidPose rotationAbout(const Vec<Dim>& centre, const Mat<Dim>& rotation,
                                 const Mat<Dim>& spin) {
    RigidPose pose;
    pose.rotation = rotation;
    pose.shift = centre - rotation * centre;
    pose.spin = spin;
    pose.drift = -(spin * centre);
    return pose;
  }

  Vec<Dim> position(const Vec<Dim>& reference) const { return rotation * reference + shift; }
  Vec<Dim> velocity(const Vec<Dim>& position) const { return spin * position + drift; }
  // The reference position of a particle at x (the inverse map; rotations are orthogonal).
  Vec<Dim> reference(const Vec<Dim>& x) const { return rotation.transpose() * (x - shift); }
};

// The pose of every body at one time, by body id; bodies that do not move (and ids beyond the
// table) stay at their reference position at rest.
template <int Dim>
class BodyPoses {
 public:
  std::vector<RigidPose<Dim>>& poses() { return poses_; }
  const std::vector<RigidPose<Dim>>& poses() const { return poses_; }

  const RigidPose<Dim>& of(std::int32_t body) const {
    const auto b = static_cast<std::uint32_t>(body);  // a negative id wraps past the end
    return b < poses_.size() ? poses_[b] : atRest_;
  }

  // Position and velocity of a particle of body with the given reference position.
  void place(std::int32_t body, const Vec<Dim>& reference, Vec<Dim>& x, Vec<Dim>& v) const {
    const RigidPose<Dim>& pose = of(body);
    x = pose.position(reference);
    v = pose.velocity(x);
  }

 private:
  std::vector<RigidPose<Dim>> poses_;
  RigidPose<Dim> atRest_;
};

}  // namespace sph
