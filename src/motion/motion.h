#pragma once
// Prescribed motion of boundary bodies (constant/motionProperties, read by readMotions.h): a
// motion per moving body, and the kinematics of all boundary particles that the time schemes
// apply. Each motion gives the body's rigid pose (rigidPose.h) at any time; the poses of all
// bodies are evaluated once per step, and every boundary particle is placed from its reference
// position (where preProcess put it), so positions never drift and a restart, which reads the
// reference positions from the time directory, continues bitwise.
#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include "core/vector.h"
#include "motion/linearMotion.h"
#include "motion/rigidPose.h"
#include "motion/rotationMotion.h"
#include "motion/tableMotion.h"
#include "particles/particleSet.h"

namespace sph {

template <int Dim>
using Motion = std::variant<LinearMotion<Dim>, RotationMotion<Dim>, TableMotion<Dim>>;

template <int Dim>
RigidPose<Dim> poseAt(const Motion<Dim>& motion, double t) {
  return std::visit([t](const auto& m) { return m.pose(t); }, motion);
}

// Motions indexed by body id; std::nullopt for bodies that do not move.
template <int Dim>
using BodyMotions = std::vector<std::optional<Motion<Dim>>>;

// Kinematics of every boundary particle: fixed ones stay, moving ones follow their body's
// motion; boundary densities never drop below rho0 (dynamic boundary condition).
template <int Dim>
struct BoundaryKinematics {
  BodyMotions<Dim> motions;  // by body id
  double rho0 = 1000.0;

  // The pose of every body at t (once per step, outside the particle loops).
  void posesAt(double t, BodyPoses<Dim>& out) const {
    auto& poses = out.poses();
    poses.assign(motions.size(), RigidPose<Dim>{});
    for (std::size_t b = 0; b < motions.size(); ++b)
      if (motions[b]) poses[b] = poseAt(*motions[b], t);
  }
  BodyPoses<Dim> posesAt(double t) const {
    BodyPoses<Dim> poses;
    posesAt(t, poses);
    return poses;
  }
};

// What a time scheme needs of the boundaries for one step: the poses of the bodies at the half
// step and at the end of the step, and the density floor.
template <int Dim>
struct BoundaryStep {
  const BodyPoses<Dim>& half;
  const BodyPoses<Dim>& end;
  double rho0;
};

// Boundary particles of p placed as poses say at one time (positions and velocities).
template <int Dim>
void placeBoundaries(ParticleSet<Dim>& p, const BodyPoses<Dim>& poses) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] != Kind::fluid)
      poses.place(p.body[i], p.referencePosition[i], p.position[i], p.velocity[i]);
}

// The velocities of the boundary particles of p where they are, as poses say.
template <int Dim>
void setBoundaryVelocities(ParticleSet<Dim>& p, const BodyPoses<Dim>& poses) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] != Kind::fluid) p.velocity[i] = poses.of(p.body[i]).velocity(p.position[i]);
}

// The reference positions of the moving particles of p from where they are at a time whose
// poses are given (for a state that carries none: written by an older sphFoam).
template <int Dim>
void referenceFromPositions(ParticleSet<Dim>& p, const BodyPoses<Dim>& poses) {
  p.referencePosition.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.referencePosition[i] = p.kind[i] == Kind::movingBoundary
                                 ? poses.of(p.body[i]).reference(p.position[i])
                                 : p.position[i];
  }
}

}  // namespace sph
