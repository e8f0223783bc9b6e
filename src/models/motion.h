#pragma once
// Prescribed motion of boundary bodies (constant/motionProperties), e.g. the lifting gate.
// A motion has an end (a time or a displacement) after which its particles stay put.
//
//   gate:                      # body name, as in system/preProcessDict
//     type: linear             # constant velocity
//     velocity: [0, 0, 1.5]    # m/s
//     startTime: 0             # s
//     endDisplacement: 0.25    # m (or endTime: s)
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/dictionary.h"
#include "core/dictionaryVector.h"
#include "core/log.h"

namespace sph {

template <int Dim>
struct LinearMotion {
  Vec<Dim> velocity = Vec<Dim>::Zero();
  double startTime = 0.0;
  double endTime = std::numeric_limits<double>::infinity();

  // Displacement since startTime, evaluated exactly at t (no accumulation of round-off).
  Vec<Dim> displacement(double t) const {
    return velocity * (std::clamp(t, startTime, endTime) - startTime);
  }
  Vec<Dim> velocityAt(double t) const {
    return (t >= startTime && t < endTime) ? velocity : Vec<Dim>::Zero();
  }
};

// Motions indexed by body id; std::nullopt for bodies that do not move.
template <int Dim>
using BodyMotions = std::vector<std::optional<LinearMotion<Dim>>>;

template <int Dim>
BodyMotions<Dim> readMotions(const Dictionary& dict, const std::vector<std::string>& bodyNames,
                             const std::vector<bool>& bodyMoves) {
  BodyMotions<Dim> motions(bodyNames.size());
  std::vector<std::string> movingNames;
  for (std::size_t b = 0; b < bodyNames.size(); ++b) {
    if (bodyMoves[b]) movingNames.push_back(bodyNames[b]);
  }
  dict.allowOnly(movingNames);
  for (std::size_t b = 0; b < bodyNames.size(); ++b) {
    if (!bodyMoves[b]) continue;
    if (!dict.found(bodyNames[b])) {
      log::warning("moving body '{}' has no entry in {}: it stays put", bodyNames[b],
                   dict.fileName());
      continue;
    }
    const Dictionary m = dict.subDict(bodyNames[b]);
    m.allowOnly({"type", "velocity", "startTime", "endTime", "endDisplacement"});
    m.word("type", {"linear"});
    LinearMotion<Dim> motion;
    motion.velocity = readVector<Dim>(m, "velocity");
    motion.startTime = m.scalar("startTime", 0.0, Bounds::nonNegative());
    if (m.found("endTime") && m.found("endDisplacement")) {
      m.fail("endDisplacement", "give either endTime or endDisplacement, not both");
    }
    if (m.found("endTime")) {
      motion.endTime = m.scalar("endTime", Bounds::nonNegative());
      if (motion.endTime < motion.startTime) {
        m.fail("endTime", fmt::format("must not be before startTime ({})", motion.startTime));
      }
    } else if (m.found("endDisplacement")) {
      const double d = m.scalar("endDisplacement", Bounds::nonNegative());
      const double speed = motion.velocity.norm();
      motion.endTime = speed > 0.0 ? motion.startTime + d / speed : motion.startTime;
    } else {
      m.fail("", "needs endTime or endDisplacement: a prescribed motion must end");
    }
    motions[b] = motion;
  }
  return motions;
}

}  // namespace sph

namespace sph {

// Kinematics of every boundary particle: fixed ones stay, moving ones follow their body's
// motion; boundary densities never drop below rho0 (dynamic boundary condition).
template <int Dim>
struct BoundaryKinematics {
  BodyMotions<Dim> motions;  // by body id
  double rho0 = 1000.0;

  const LinearMotion<Dim>* motionOf(std::int32_t body) const {
    return body >= 0 && static_cast<std::size_t>(body) < motions.size() && motions[body]
               ? &*motions[body]
               : nullptr;
  }

  // A boundary particle of `body` at x at time t0: its position and velocity at t1 (the
  // displacement is taken exactly from the motion, so no round-off accumulates).
  void prescribe(std::int32_t body, const Vec<Dim>& x, double t0, double t1, Vec<Dim>& xOut,
                 Vec<Dim>& vOut) const {
    if (const auto* motion = motionOf(body)) {
      xOut = x + (motion->displacement(t1) - motion->displacement(t0));
      vOut = motion->velocityAt(t1);
    } else {
      xOut = x;
      vOut.setZero();
    }
  }
};

}  // namespace sph
